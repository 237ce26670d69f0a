#include "punchkit/physical_case.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/root_finding.hpp"

namespace punchkit {

void PhysicalCase::validate() const {
    if (punch != "parabolic" && punch != "rectangular") throw InvalidParameter("punch", punch, "parabolic or rectangular");
    if (punch == "parabolic") {
        require_positive("P", P);
        require_positive("R", R);
    } else {
        require_positive("a", a);
        require_positive("delta", delta);
    }
    require_positive("h", h);
    require_positive("V", V);
    require_positive("lambda", lambda);
    require_positive("G", G);
    require_in_range("nu", nu, 0.0, 0.5);
    if (kl) {
        require_nonnegative("kl", *kl);
    } else {
        require_positive("beta", beta);
        if (!(beta <= lambda)) throw InvalidParameter("beta", beta, "<= lambda (so that k lambda = lambda/beta - 1 >= 0)");
    }
    if (n < 2 || n > 4096) throw InvalidParameter("n", n, "an integer in [2, 4096]");
}

namespace {

LayerParameters layer(const PhysicalCase& c, double a) {
    return {3.0 - 4.0 * c.nu, c.h / a, c.lambda * c.V / a, c.kl ? *c.kl : c.lambda / c.beta - 1.0};
}

PhysicalSolution solve_rectangular(const PhysicalCase& c, int points) {
    const LayerParameters p = layer(c, c.a);
    const double theta = c.G / (1.0 - c.nu);
    const FlatPunchSolution s = solve_flat_punch(KernelTable(p), {c.n, c.variant, true});
    PhysicalSolution r{"rectangular", c.a, p.eps, p.mu, p.kl, p.kappa};
    r.delta = c.delta;
    r.P = s.P_per_g * theta * c.delta;  // P/(Theta_f a g), g = delta/a
    r.e = s.e_over_a * c.a;
    r.error_estimate = s.error_estimate;
    for (int i = 0; i < points; ++i) {
        const double x = -0.99 + 1.98 * i / (points - 1);  // q is singular at the edges
        r.x.push_back(x * c.a);
        r.q.push_back(s.pressure(x) * r.P / c.a);
    }
    return r;
}

// a^2 P_hat(a) - P R / Theta_f, with the parabolic solution at that a.
struct Residual {
    const PhysicalCase& c;
    double target;
    double operator()(double a, ParabolicPunchSolution* out = nullptr) const {
        const ParabolicPunchSolution s =
            solve_parabolic_punch(KernelTable(layer(c, a)), {c.n, c.variant, out != nullptr, out != nullptr});
        if (out) *out = s;
        return a * a * s.P_hat - target;
    }
};

double safe(const Residual& f, double a) {
    try {
        return f(a);
    } catch (const NumericalFailure&) {
        return std::nan("");
    }
}

PhysicalSolution solve_parabolic(const PhysicalCase& c, int points) {
    const double theta = c.G / (1.0 - c.nu);
    const Residual f{c, c.P * c.R / theta};
    const double hertz = std::sqrt(2.0 * c.P * c.R / (M_PI * theta));
    // bracket: scan a geometrically around the Hertz width
    double lo = 0, hi = 0, flo = 0, fhi = 0;
    bool found = false;
    double prev_a = hertz * 1e-6, prev_f = safe(f, prev_a);
    for (int i = 1; i <= 48 && !found; ++i) {
        const double a = hertz * 1e-6 * std::pow(10.0, 12.0 * i / 48);
        const double fa = safe(f, a);
        if (std::isfinite(prev_f) && std::isfinite(fa) && (prev_f < 0) != (fa < 0))
            lo = prev_a, hi = a, flo = prev_f, fhi = fa, found = true;
        prev_a = a, prev_f = fa;
    }
    if (!found)
        throw NumericalFailure("no contact half-width a in [1e-6, 1e6] x the Hertz value " + std::to_string(hertz) +
                               " m satisfies P = Theta_f a^2 P_hat(h/a, lambda V/a)/R");
    const double b = brent_root([&f](double x) { return f(x); }, lo, hi, flo, fhi);
    ParabolicPunchSolution s;
    f(b, &s);
    const LayerParameters p = layer(c, b);
    PhysicalSolution r{"parabolic", b, p.eps, p.mu, p.kl, p.kappa};
    const double rho = c.R / b;
    r.gamma = s.gamma1 / rho;
    r.e = s.e1 * b;
    r.delta = s.g1 / rho * b;
    r.P = theta * b * s.P_hat / rho;
    r.error_estimate = s.error_estimate;
    for (int i = 0; i < points; ++i) {
        const double x = -1.0 + 2.0 * i / (points - 1);
        r.x.push_back(x * b);
        r.q.push_back(s.pressure(x) * r.P / b);  // p = q a / P
    }
    return r;
}

}  // namespace

PhysicalSolution solve_physical_case(const PhysicalCase& c, int points) {
    c.validate();
    if (points < 2) throw InvalidParameter("points", points, ">= 2");
    return c.punch == "rectangular" ? solve_rectangular(c, points) : solve_parabolic(c, points);
}

PhysicalCase physical_case_from_json(const std::string& text) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InvalidParameter("config", std::string("(unparsable)"), std::string("valid JSON: ") + e.what());
    }
    if (!j.is_object()) throw InvalidParameter("config", j.dump().substr(0, 40), "a JSON object");
    PhysicalCase c;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& k = it.key();
        const auto& v = it.value();
        auto number = [&]() {
            if (!v.is_number()) throw InvalidParameter(k, v.dump().substr(0, 40), "a number");
            return v.get<double>();
        };
        if (k == "punch" || k == "variant") {
            if (!v.is_string()) throw InvalidParameter(k, v.dump().substr(0, 40), "a string");
            if (k == "punch") c.punch = v.get<std::string>();
            else c.variant = parse_variant(v.get<std::string>());
        } else if (k == "P") c.P = number();
        else if (k == "R") c.R = number();
        else if (k == "a") c.a = number();
        else if (k == "delta") c.delta = number();
        else if (k == "h") c.h = number();
        else if (k == "V") c.V = number();
        else if (k == "lambda") c.lambda = number();
        else if (k == "beta") c.beta = number();
        else if (k == "kl") c.kl = number();
        else if (k == "G") c.G = number();
        else if (k == "nu") c.nu = number();
        else if (k == "n") {
            if (!v.is_number_integer()) throw InvalidParameter("n", v.dump().substr(0, 40), "an integer");
            c.n = v.get<int>();
        } else {
            throw InvalidParameter(k, v.dump().substr(0, 40), "a known field (punch, P, R, a, delta, h, V, lambda, beta, kl, G, nu, n, variant)");
        }
    }
    return c;
}

}  // namespace punchkit
