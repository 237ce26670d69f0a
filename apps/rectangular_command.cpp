// punchkit rectangular: the flat punch of section 3 (Multhopp–Kalandiya collocation).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/unilateral_flat_punch.hpp"

namespace punchkit::app {

namespace {

Output unilateral_output(PunchArgs& args) {
    if (args.tol > 0) throw InvalidParameter("tol", args.tol, "not given with --contact unilateral (choose --n)");
    const KernelTable kernel(args.p);
    const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(kernel, {.n = args.n, .variant = args.v, .error_estimate = true});
    Output out;
    args.describe(out);
    const bool resolved = args.report(out, args.n, u.error_estimate, u.error_estimate);
    out.set("P_per_g", u.P_per_g);
    out.set("e_over_a", u.e_over_a);
    out.set("sif_left", u.c1 == -1.0 ? u.zone.sif_left : 0.0);
    out.set("sif_right", u.c2 == 1.0 ? u.zone.sif_right : 0.0);
    out.set("min_Phi", u.zone.min_Phi);
    out.set("error_estimate", u.error_estimate);
    out.set("resolved", resolved);
    out.set("contact", std::vector<double>{u.c1, u.c2});
    out.columns = {"x", "Phi", "p"};
    for (double x : args.xs) {
        const bool corner = (x == u.c1 && u.c1 == -1.0) || (x == u.c2 && u.c2 == 1.0);
        out.rows.push_back({x, u.Phi(x), corner ? std::nan("") : u.pressure(x)});
    }
    return out;
}

}  // namespace

void add_rectangular_command(CLI::App& app, Command& cmd) {
    auto args = std::make_shared<PunchArgs>();
    auto contact = std::make_shared<std::string>("full");
    CLI::App* sub = app.add_subcommand("rectangular", "Flat (rectangular) punch, section 3: force, eccentricity, pressure");
    add_punch_options(*sub, *args, "-0.9,-0.5,0,0.5,0.9");
    sub->add_option("--contact", *contact, "full (the paper's linear solution) or unilateral (unknown contact zone)")
        ->capture_default_str();
    sub->callback([args, contact, &cmd] {
        cmd.format = args->format;
        cmd.action = [args, contact](bool dry_run) {
            args->check();
            if (*contact != "full" && *contact != "unilateral") throw InvalidParameter("contact", *contact, "full or unilateral");
            if (dry_run) return Output{};
            if (*contact == "unilateral") return unilateral_output(*args);
            const Variant variant = args->v;
            const std::vector<double>& xs = args->xs;
            const KernelTable kernel(args->p);
            const FlatPunchOptions o{.n = args->n, .variant = variant, .nodes = args->nd, .progress = args->progress()};
            const FlatPunchSolution s =
                args->tol > 0 ? solve_flat_punch_to_tolerance(kernel, args->tol, o, args->max_n) : solve_flat_punch(kernel, o);
            if (s.min_Phi < 0)
                std::cerr << "punchkit: warning: min_Phi = " << s.min_Phi
                          << " < 0: the linear solution has tension; the punch would lift off there\n";
            Output out;
            const bool resolved = args->report(out, s.n, std::max(s.error_P, s.error_e), s.error_estimate);
            if (!resolved && std::max(s.error_P, s.error_e) <= resolved_threshold && s.error_Phi > resolved_threshold)
                std::fprintf(stderr, "punchkit: note: P_per_g and e_over_a are resolved (estimate %.2g); the pressure profile "
                             "is not (error_Phi %.2g, largest at the edges)\n", std::max(s.error_P, s.error_e), s.error_Phi);
            args->describe(out);
            out.set("P_per_g", s.P_per_g);
            out.set("e_over_a", s.e_over_a);
            out.set("sif_left", s.sif_left);
            out.set("sif_right", s.sif_right);
            out.set("min_Phi", s.min_Phi);
            out.set("error_estimate", s.error_estimate);
            out.set("resolved", resolved);
            out.set("error_P_per_g", s.error_P);
            out.set("error_e_over_a", s.error_e);
            out.set("error_Phi", s.error_Phi);
            out.set("scheme", std::string(s.scheme));
            out.set("condition_estimate", s.condition_estimate);
            out.set("contact", std::vector<double>{-1.0, 1.0});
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
