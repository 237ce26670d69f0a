// punchkit rectangular: the flat punch of section 3 (Multhopp–Kalandiya collocation).
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"

namespace punchkit::app {

void add_rectangular_command(CLI::App& app, Command& cmd) {
    auto args = std::make_shared<PunchArgs>();
    CLI::App* sub = app.add_subcommand("rectangular", "Flat (rectangular) punch, section 3: force, eccentricity, pressure");
    add_punch_options(*sub, *args, "-0.9,-0.5,0,0.5,0.9");
    sub->callback([args, &cmd] {
        cmd.format = args->format;
        cmd.action = [args](bool dry_run) {
            args->check();
            if (dry_run) return Output{};
            const Variant variant = args->v;
            const std::vector<double>& xs = args->xs;
            const KernelTable kernel(args->p);
            const FlatPunchSolution s = solve_flat_punch(kernel, {args->n, variant, true});
            if (s.min_Phi < 0)
                std::cerr << "punchkit: warning: min_Phi = " << s.min_Phi
                          << " < 0: the linear solution has tension; the punch would lift off there\n";
            Output out;
            args->describe(out);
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
