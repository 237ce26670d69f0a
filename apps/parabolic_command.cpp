// punchkit parabolic: the parabolic punch of section 4 (orthogonal-polynomial method).
#include <cmath>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/parabolic_punch.hpp"

namespace punchkit::app {

void add_parabolic_command(CLI::App& app, Command& cmd) {
    struct Args {
        LayerParameters p;
        int n = 64;
        std::string variant = "spectral";
        std::string x = "-0.9,0,0.9";
        std::string format = "json";
    };
    auto args = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("parabolic", "Parabolic punch, section 4: contact width, rotation, eccentricity, indentation");
    add_layer_options(*sub, args->p);
    sub->add_option("--n", args->n, "number of modes N (2..4096)")->capture_default_str();
    sub->add_option("--variant", args->variant, "spectral (singular part exact) or paper (eq 4.14 as written)")
        ->capture_default_str();
    sub->add_option("--x", args->x, "comma-separated x in [-1, 1] for the pressure profile")->capture_default_str();
    sub->add_option("--format", args->format, "json, csv or table")->capture_default_str();
    sub->callback([args, &cmd] {
        cmd.format = args->format;
        cmd.action = [args](bool dry_run) {
            args->p.validate();
            const Variant variant = parse_variant(args->variant);
            const std::vector<double> xs = parse_number_list(args->x, "x");
            for (double x : xs) require_in_range("x", x, -1.0, 1.0);
            require_in_range("n", args->n, 2, 4096);
            if (dry_run) return Output{};
            const KernelTable kernel(args->p);
            const ParabolicPunchSolution s = solve_parabolic_punch(kernel, {args->n, variant, true, true});
            Output out;
            out.set("kappa", args->p.kappa);
            out.set("eps", args->p.eps);
            out.set("mu", args->p.mu);
            out.set("kl", args->p.kl);
            out.set("n", static_cast<long>(s.n));
            out.set("variant", std::string(to_string(variant)));
            out.set("a", s.a);
            out.set("gamma", s.gamma);
            out.set("e", s.e);
            out.set("g", s.g);
            out.set("P_hat", s.P_hat);
            out.set("error_estimate", s.error_estimate);
            out.set("scheme", std::string(singular_scheme(variant, args->p)));
            out.columns = {"x", "p"};
            for (double x : xs) out.rows.push_back({x, s.pressure(x)});
            return out;
        };
    });
}

}  // namespace punchkit::app
