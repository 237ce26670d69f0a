// punchkit rectangular: the flat punch of section 3 (Multhopp–Kalandiya collocation).
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"

namespace punchkit::app {

void add_rectangular_command(CLI::App& app, Command& cmd) {
    struct Args {
        LayerParameters p;
        int n = 64;
        std::string variant = "spectral";
        std::string x = "-0.9,-0.5,0,0.5,0.9";
        std::string format = "json";
    };
    auto args = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("rectangular", "Flat (rectangular) punch, section 3: force, eccentricity, pressure");
    add_layer_options(*sub, args->p);
    sub->add_option("--n", args->n, "collocation points N (2..4096)")->capture_default_str();
    sub->add_option("--variant", args->variant, "spectral (singular part exact) or paper (eq 3.7 as written)")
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
            const FlatPunchSolution s = solve_flat_punch(kernel, {args->n, variant, true});
            if (s.min_Phi < 0)
                std::cerr << "punchkit: warning: min_Phi = " << s.min_Phi
                          << " < 0: the linear solution has tension; the punch would lift off there\n";
            Output out;
            out.set("kappa", args->p.kappa);
            out.set("eps", args->p.eps);
            out.set("mu", args->p.mu);
            out.set("kl", args->p.kl);
            out.set("n", static_cast<long>(s.n));
            out.set("variant", std::string(to_string(variant)));
            out.set("P_per_g", s.P_per_g);
            out.set("e_over_a", s.e_over_a);
            out.set("sif_left", s.sif_left);
            out.set("sif_right", s.sif_right);
            out.set("min_Phi", s.min_Phi);
            out.set("error_estimate", s.error_estimate);
            out.set("error_P_per_g", s.error_P);
            out.set("error_e_over_a", s.error_e);
            out.set("error_Phi", s.error_Phi);
            out.set("scheme", std::string(singular_scheme(variant, args->p)));
            out.set("condition_estimate", s.condition_estimate);
            out.columns = {"x", "Phi", "p"};
            for (double x : xs) {
                const double phi = s.Phi(x);
                out.rows.push_back({x, phi, std::fabs(x) < 1 ? s.pressure(x) : std::nan("")});
            }
            return out;
        };
    });
}

}  // namespace punchkit::app
