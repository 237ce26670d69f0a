// punchkit parabolic: the parabolic punch of section 4 (orthogonal-polynomial method).
#include <cmath>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/parabolic_punch.hpp"

namespace punchkit::app {

void add_parabolic_command(CLI::App& app, Command& cmd) {
    auto args = std::make_shared<PunchArgs>();
    CLI::App* sub = app.add_subcommand("parabolic", "Parabolic punch, section 4: contact width, rotation, eccentricity, indentation");
    add_punch_options(*sub, *args, "-0.9,0,0.9");
    sub->callback([args, &cmd] {
        cmd.format = args->format;
        cmd.action = [args](bool dry_run) {
            args->check();
            if (dry_run) return Output{};
            const Variant variant = args->v;
            const KernelTable kernel(args->p);
            const ParabolicPunchOptions o{.n = args->n, .variant = variant, .nodes = args->nd, .progress = args->progress()};
            const ParabolicPunchSolution s =
                args->tol > 0 ? solve_parabolic_punch_to_tolerance(kernel, args->tol, o, args->max_n) : solve_parabolic_punch(kernel, o);
            Output out;
            const bool resolved = args->report(out, s.n, s.error_estimate, s.error_estimate);
            args->describe(out);
            out.set("a", s.a);
            out.set("gamma", s.gamma);
            out.set("e", s.e);
            out.set("g", s.g);
            out.set("P_hat", s.P_hat);
            out.set("friction", s.friction());  // T/P sqrt(Theta_f R/P) = gamma - e (docs/physics.md)
            out.set("error_estimate", s.error_estimate);
            out.set("resolved", resolved);
            out.set("scheme", std::string(s.scheme));
            out.columns = {"x", "p"};
            for (double x : args->xs) out.rows.push_back({x, s.pressure(x)});
            return out;
        };
    });
}

}  // namespace punchkit::app
