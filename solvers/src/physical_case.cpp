#include "punchkit/physical_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "solvers/src/root_finding.hpp"
#include "punchkit/supported_range.hpp"
#include "punchkit/unilateral_flat_punch.hpp"

namespace punchkit {

void PhysicalCase::validate() const {
    if (punch != "parabolic" && punch != "rectangular") throw InvalidParameter("punch", punch, "parabolic or rectangular");
    if (punch == "parabolic") {
        require_positive("P", P);
        require_positive("R", R);
    } else {
        require_positive("a", a);
        require_positive("delta", delta);
        // linear (small-strain) contact: the indentation is small against the width
        if (!(delta <= a)) throw InvalidParameter("delta", delta, "<= a (the linear theory assumes delta << a)");
    }
    require_positive("h", h);
    require_positive("V", V);
    if (material) {
        material->validate();
    } else {
    require_positive("lambda", lambda);
    require_in_range("G", G, 1e-300, max_modulus);
    require_in_range("nu", nu, 0.0, 0.5);
    if (kl) {
        require_nonnegative("kl", *kl);
    } else {
        require_positive("beta", beta);
        if (!(beta <= lambda)) throw InvalidParameter("beta", beta, "<= lambda (so that k lambda = lambda/beta - 1 >= 0)");
    }
    }
    if (n < 2 || n > largest_n) throw InvalidParameter("n", n, "an integer in [2, " + std::to_string(largest_n) + "]");
    if (tol != 0) require_in_range("tol", tol, 1e-15, 1.0);
    if (max_n < n || max_n > largest_n)
        throw InvalidParameter("max-n", max_n, "an integer in [n, " + std::to_string(largest_n) + "]");
    if (unilateral && punch != "rectangular") throw InvalidParameter("contact", "unilateral", "full for the parabolic punch");
    if (unilateral && tol > 0) throw InvalidParameter("tol", tol, "not given with unilateral contact (choose n)");
    if (nodes == Nodes::sine_mapped && variant != Variant::spectral)
        throw InvalidParameter("nodes", "sine-mapped", "auto or chebyshev with the paper variant");
    for (double x : x_over_a) require_in_range("x", x, -1.0, 1.0);
}

namespace {

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

LayerParameters layer(const PhysicalCase& c, double a) {
    if (c.material) return c.material->layer(c.h, a, c.V);
    return {3.0 - 4.0 * c.nu, c.h / a, c.lambda * c.V / a, c.kl ? *c.kl : c.lambda / c.beta - 1.0};
}

// The layer parameters at half-width a, validated; an out-of-range derived value is reported under the
// inputs it comes from (the user typed h, V, lambda, a, not eps or mu).
LayerParameters checked_layer(const PhysicalCase& c, double a, const char* a_name) {
    const LayerParameters p = layer(c, a);
    try {
        p.validate();
    } catch (const InvalidParameter& e) {
        const std::string& d = e.parameter();
        const std::string inputs = d == "eps"  ? std::string("h = ") + num(c.h) + " m, " + a_name + " = " + num(a) + " m"
                                   : d == "mu" ? "lambda = " + num(c.lambda) + " s, V = " + num(c.V) + " m/s, " + a_name +
                                                     " = " + num(a) + " m"
                                               : "lambda, beta";
        throw InvalidParameter(d == "eps" ? "h" : d == "mu" ? "V" : d, inputs,
                               "such that the derived " + std::string(e.what()).substr(std::string(e.what()).find('\'')));
    }
    return p;
}

void require_finite_result(const char* name, double v, const std::string& why) {
    if (!std::isfinite(v)) throw NumericalFailure(std::string(name) + " is not finite (" + why + ")");
}

// x/a of the pressure samples: the user's, or `points` uniform ones on [-lim, lim].
std::vector<double> sample_points(const PhysicalCase& c, int points, double lim) {
    if (!c.x_over_a.empty()) return c.x_over_a;
    std::vector<double> xs;
    for (int i = 0; i < points; ++i) xs.push_back(-lim + 2 * lim * i / (points - 1));
    return xs;
}

// The flat punch: P from the indentation; its face is level, so the pressure has no horizontal
// resultant (T = 0) and the resultant's offset needs the moment P e.
PhysicalSolution solve_rectangular(const PhysicalCase& c, int points) {
    const LayerParameters p = checked_layer(c, c.a, "a");
    const double theta = c.G / (1.0 - c.nu);
    const KernelTable kernel(p);
    const FlatPunchOptions o{.n = c.n, .variant = c.variant, .nodes = c.nodes};
    PhysicalSolution r{"rectangular", c.a, p.eps, p.mu, p.kl, p.kappa};
    std::function<double(double)> pressure;
    double P_per_g = 0, e_over_a = 0, c1 = -1, c2 = 1;
    if (c.unilateral) {
        const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(kernel, o);
        P_per_g = u.P_per_g, e_over_a = u.e_over_a, c1 = u.c1, c2 = u.c2;
        r.error_estimate = u.error_estimate, r.n = c.n;
        pressure = [u](double x) { return u.pressure(x); };
    } else {
        const FlatPunchSolution s = c.tol > 0 ? solve_flat_punch_to_tolerance(kernel, c.tol, o, c.max_n) : solve_flat_punch(kernel, o);
        P_per_g = s.P_per_g, e_over_a = s.e_over_a;
        r.error_estimate = s.error_estimate, r.n = s.n;
        r.tolerance_met = !(c.tol > 0) || std::max(s.error_P, s.error_e) <= c.tol;
        pressure = [s](double x) { return s.pressure(x); };
    }
    r.delta = c.delta;
    r.P = P_per_g * theta * c.delta;  // P/(Theta_f a g), g = delta/a
    require_finite_result("P", r.P, "Theta_f delta P/(Theta_f a g) overflows: reduce G or delta");
    r.e = e_over_a * c.a;
    r.moment = r.P * r.e;
    r.contact = {c1 * c.a, c2 * c.a};
    for (double x : sample_points(c, points, 0.99)) {  // q is singular at sharp edges in contact
        r.x.push_back(x * c.a);
        r.q.push_back(std::fabs(x) < 1 ? pressure(x) * r.P / c.a : std::nan(""));
    }
    return r;
}

// a^2 P_hat(a) - P R / Theta_f, with the parabolic solution at that a and n modes.
struct Residual {
    const PhysicalCase& c;
    double target;
    const PhysicalProgress& progress;
    double operator()(double a, int n, ParabolicPunchSolution* out = nullptr) const {
        if (progress) progress("solve: a = " + num(a) + " m (eps = " + num(c.h / a) + ", n = " + std::to_string(n) + ")");
        const ParabolicPunchSolution s = solve_parabolic_punch(
            KernelTable(layer(c, a)),
            {.n = n, .variant = c.variant, .error_estimate = out != nullptr, .indentation = out != nullptr, .nodes = c.nodes});
        if (out) *out = s;
        return a * a * s.P_hat - target;
    }
};

// f(a, n), or NaN where there is no solution (or a rounding step outside the supported range).
double safe(const Residual& f, double a, int n) {
    try {
        return f(a, n);
    } catch (const NumericalFailure&) {
        return std::nan("");
    } catch (const InvalidParameter&) {
        return std::nan("");
    }
}

struct Bracket {
    double lo, hi, flo, fhi;
};

// Scans [a_lo, a_hi] geometrically (48 steps per 12 decades) for a sign change of f at n modes.
std::optional<Bracket> scan(const Residual& f, double a_lo, double a_hi, int n) {
    const int steps = std::max(2, static_cast<int>(std::ceil(4 * std::log10(a_hi / a_lo))));
    double prev_a = a_lo, prev_f = safe(f, a_lo, n);
    for (int i = 1; i <= steps; ++i) {
        const double a = a_lo * std::pow(a_hi / a_lo, static_cast<double>(i) / steps), fa = safe(f, a, n);
        if (std::isfinite(prev_f) && std::isfinite(fa) && (prev_f < 0) != (fa < 0)) return Bracket{prev_a, a, prev_f, fa};
        prev_a = a, prev_f = fa;
    }
    return std::nullopt;
}

// Around a root a0 of a coarser solve: a bracket at n modes, widened geometrically up to the admissible
// range, else a scan of the whole range at n.
std::optional<Bracket> bracket_near(const Residual& f, double a0, double a_lo, double a_hi, int n) {
    const double f0 = safe(f, a0, n);
    if (!std::isfinite(f0)) return scan(f, a_lo, a_hi, n);
    for (double d = 1e-4;; d *= 8) {
        const double a1 = std::clamp(f0 < 0 ? a0 * (1 + d) : a0 / (1 + d), a_lo, a_hi), f1 = safe(f, a1, n);
        if (std::isfinite(f1) && (f1 < 0) != (f0 < 0)) return f0 < 0 ? Bracket{a0, a1, f0, f1} : Bracket{a1, a0, f1, f0};
        if (a1 == a_lo || a1 == a_hi) break;
    }
    return scan(f, a_lo, a_hi, n);
}

// The half-widths a whose eps = h/a and mu = lambda V/a are in the supported range (physical_eps_*,
// min_viscous_mu), within [1e-6, 1e6] x the Hertz width; the load is refused at once, naming P, when the
// root cannot be in it.
Bracket admissible_range(const PhysicalCase& c, const Residual& f, double hertz, int n) {
    const double kl = layer(c, 1.0).kl;
    const double a_lo = std::max({hertz * 1e-6, c.h / physical_eps_max, c.lambda * c.V / 1e15}) * (1 + 1e-12);
    // (1 - 1e-12): h/a_eps and lambda V/a_mu must not round below the limits they stand for
    const double a_eps = c.h / physical_eps_min * (1 - 1e-12);
    const double a_mu = kl > 0 ? c.lambda * c.V / min_viscous_mu * (1 - 1e-12) : a_eps;
    const double a_hi = std::min({hertz * 1e6, a_eps, a_mu});
    const std::string inputs = " (with R = " + num(c.R) + " m, h = " + num(c.h) + " m, G = " + num(c.G) + " Pa, V = " + num(c.V) +
                               " m/s, lambda = " + num(c.lambda) + " s)";
    const std::string bound = a_mu < a_eps ? "mu = lambda V/a >= " + num(min_viscous_mu) + ", the supported range with kl > 0"
                                           : "eps = h/a >= " + num(physical_eps_min) + ", the thinnest layer relative to the "
                                             "contact that punchkit resolves";
    if (!(a_lo < a_hi)) throw InvalidParameter(a_mu < a_eps ? "V" : "h", a_mu < a_eps ? c.V : c.h, "such that " + bound + " allows a contact" + inputs);
    const double fhi = safe(f, a_hi, n);
    if (std::isfinite(fhi) && fhi < 0)
        throw InvalidParameter("P", c.P, "small enough that the contact half-width a stays below " + num(a_hi) + " m, where " + bound + inputs);
    const double flo = safe(f, a_lo, n);
    if (std::isfinite(flo) && flo > 0)
        throw InvalidParameter("P", c.P, "large enough that the contact half-width a exceeds " + num(a_lo) + " m" + inputs);
    return {a_lo, a_hi, flo, fhi};
}

PhysicalSolution solve_parabolic(const PhysicalCase& c, int points, const PhysicalProgress& progress) {
    const double theta = c.G / (1.0 - c.nu);
    const Residual f{c, c.P * c.R / theta, progress};
    const double hertz = std::sqrt(2.0 * c.P * c.R / (M_PI * theta));
    require_finite_result("the Hertz half-width", hertz, "P R / G overflows");
    // bracket and root with few modes (cheap), then refine the root at n modes near it
    const int n0 = std::min(c.n, 64);
    const Bracket range = admissible_range(c, f, hertz, n0);
    std::optional<Bracket> b = scan(f, range.lo, range.hi, n0);
    if (!b)
        throw NumericalFailure("no contact half-width a in [" + num(range.lo) + ", " + num(range.hi) +
                               "] m satisfies P = Theta_f a^2 P_hat(h/a, lambda V/a)/R (Hertz value " + num(hertz) + " m)");
    double root = brent_root([&](double x) { return f(x, n0); }, b->lo, b->hi, b->flo, b->fhi);
    // the n to use: c.n, or with tol the n that tol needs at the root (then the root again with it)
    int n = c.n;
    if (c.tol > 0) {
        const ParabolicPunchOptions o{.n = c.n, .variant = c.variant, .nodes = c.nodes};
        n = std::max(n, solve_parabolic_punch_to_tolerance(KernelTable(layer(c, root)), c.tol, o, c.max_n).n);
    }
    if (n > n0) {
        b = bracket_near(f, root, range.lo, range.hi, n);
        if (!b) throw NumericalFailure("the contact half-width found with " + std::to_string(n0) + " modes (" + num(root) +
                                       " m) could not be refined with n = " + std::to_string(n));
        root = brent_root([&](double x) { return f(x, n); }, b->lo, b->hi, b->flo, b->fhi);
    }
    ParabolicPunchSolution s;
    f(root, n, &s);
    const LayerParameters p = layer(c, root);
    PhysicalSolution r{"parabolic", root, p.eps, p.mu, p.kl, p.kappa};
    const double rho = c.R / root;
    r.gamma = s.rho_gamma / rho;
    r.e = s.e_over_a * root;
    r.delta = s.rho_g0 / rho * root;
    r.P = theta * root * s.P_hat / rho;
    r.T = r.P * (r.gamma - r.e / c.R);  // the pressure acts through the cylinder's axis (docs/physics.md)
    r.friction_coefficient = r.T / r.P;
    r.dissipation = r.T * c.V;
    r.moment = 0;  // about the axis: every normal force passes through it
    r.error_estimate = s.error_estimate;
    r.n = n;
    r.tolerance_met = !(c.tol > 0) || s.error_estimate <= c.tol;
    r.contact = {-root, root};
    for (double v : {r.gamma, r.e, r.delta, r.P, r.T, r.dissipation}) require_finite_result("a result", v, "overflow");
    for (double x : sample_points(c, points, 1.0)) {
        r.x.push_back(x * root);
        r.q.push_back(s.pressure(x) * r.P / root);  // p = q a / P
    }
    return r;
}

}  // namespace

PhysicalSolution solve_physical_case(const PhysicalCase& c0, int points, const PhysicalProgress& progress) {
    c0.validate();
    PhysicalCase c = c0;
    if (c.material) {  // the moduli from the material; lambda = the shortest retardation time (the a-range bound
        // mu_j >= min_viscous_mu is the tightest for it), kl = sum kl_j
        c.G = c.material->creep.G_f;
        c.nu = c.material->nu;
        c.lambda = c.material->creep.terms.front().lambda;
        double kl = 0;
        for (const CreepTerm& t : c.material->creep.terms) c.lambda = std::min(c.lambda, t.lambda), kl += t.kl;
        c.kl = kl;
    }
    if (points < 2) throw InvalidParameter("points", points, ">= 2");
    return c.punch == "rectangular" ? solve_rectangular(c, points) : solve_parabolic(c, points, progress);
}

}  // namespace punchkit
