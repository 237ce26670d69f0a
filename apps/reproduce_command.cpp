// punchkit reproduce: the paper's section 5 (kappa = 1.8, lambda/beta = 1001, eps = 0.25 and 8,
// mu = 600, 800, 1000): the parabolic-punch table side by side with punchkit's converged values,
// and the analogues of Fig. 2 (flat punch) and Fig. 3 (parabolic punch) as CSV, PNG and SVG.
#include <cmath>
#include <vector>
#include <cstdio>

#include "commands.hpp"
#include "files.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/unilateral_flat_punch.hpp"
#include "punchkit/version.hpp"

namespace punchkit::app {
namespace {

constexpr double kappa = 1.8;
constexpr double eps_values[2] = {0.25, 8.0};
constexpr double mu_values[3] = {600, 800, 1000};
struct Row {
    const char* name;
    double paper[2][3];  // [eps][mu], x 10^2
};
// The table of section 5 as printed.
constexpr Row table[4] = {
    {"a", {{41.31, 39.50, 38.85}, {90.94, 86.34, 83.98}}},
    {"gamma", {{19.93, 15.66, 12.74}, {131.27, 103.80, 85.42}}},
    {"e", {{-4.34, -3.32, -2.66}, {-16.89, -12.56, -9.98}}},
    {"g", {{40.95, 35.82, 32.43}, {424.45, 355.49, 310.37}}},
};

double field(const ParabolicPunchSolution& s, int row) {
    const double v[4] = {s.a, s.gamma, s.e, s.g};
    return 100 * v[row];
}

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

struct Profiles {
    std::vector<double> x;
    std::vector<std::vector<double>> y;  // one column per curve
    std::vector<std::string> names;
};

std::string csv_text(const Profiles& p) {
    std::string f = "x";
    for (const auto& n : p.names) f += "," + n;
    f += "\n";
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        f += format_number(p.x[i]);
        for (const auto& col : p.y) f.append(",").append(format_number(col[i]));
        f += "\n";
    }
    return f;
}

// The field's flagship curve: the normalized friction T/P sqrt(Theta_f R/P) = gamma - e of the parabolic
// punch against mu (log axis, 0.01 to 1e6) for eps = 0.25, 1, 8 and a thick layer (100), kl = 1000,
// n = 2 x --n (128 by default). Unresolved points (error estimate > 1e-6: slow motion, mu < 1) are plotted apart, as open
// symbols, and flagged in the CSV and JSON.
std::string friction_curve(OutputDir& dir, JsonWriter& j, bool& plotted, int n) {
    const double eps_list[4] = {0.25, 1, 8, 100};
    std::vector<double> mus{0.01, 0.0316227766016838, 0.1, 0.316227766016838};
    for (int k = 0; k <= 24; ++k) mus.push_back(std::pow(10.0, k / 4.0));
    std::string csv = "mu";
    for (double eps : eps_list) csv += ",friction_eps" + fmt("%g", eps) + ",unresolved_eps" + fmt("%g", eps);
    csv += "\n";
    int unresolved = 0;
    j.begin_array("friction");
    for (double mu : mus) {
        csv += format_number(mu);
        for (double eps : eps_list) {
            const ParabolicPunchSolution s =
                solve_parabolic_punch(KernelTable({kappa, eps, mu, 1000}), {.n = n, .indentation = false});
            const bool ok = s.resolved();
            unresolved += !ok;
            csv += "," + format_number(ok ? s.friction() : NAN) + "," + format_number(ok ? NAN : s.friction());
            j.begin_object().number("eps", eps).number("mu", mu).number("friction", s.friction())
                .number("error_estimate", s.error_estimate).boolean("resolved", ok).end_object();
        }
        csv += "\n";
    }
    j.end_array();
    dir.write("friction_vs_mu.csv", csv);
    PlotSpec spec;
    spec.title = "Rolling friction of the parabolic punch against speed ({/Symbol k} = 1.8, kl = 1000)";
    spec.xlabel = "{/Symbol m} = {/Symbol l} V / a  (relative wake length, proportional to the speed)";
    spec.ylabel = "T/P ({/Symbol Q}_f R/P)^{1/2} = {/Symbol g} - e";
    spec.data_file = "friction_vs_mu.csv";
    spec.logx = true;
    spec.extra = "set xrange [0.005:2e6]\nset logscale y\nset format y '10^{%T}'\nset yrange [1e-4:100]";
    for (int e = 0; e < 4; ++e) {
        const std::string name = eps_list[e] == 100 ? "thick layer, {/Symbol e} = 100" : "{/Symbol e} = " + fmt("%g", eps_list[e]);
        spec.curves.push_back({name, 2 + 2 * e, {}, 1, "linespoints lt " + std::to_string(e + 1) + " pt 7 ps 0.8 lw 2"});
        spec.curves.push_back({e ? "" : "unresolved (estimate > 10^{-6})", 3 + 2 * e, {}, 1,
                               "points lt " + std::to_string(e + 1) + " pt 6 ps 1.2"});
    }
    plotted = render_plot(spec, dir, "friction_vs_mu") && plotted;
    return "wrote " + dir.file("friction_vs_mu") + ".csv" + (plotted ? ", .png, .svg" : "") + " (friction against speed; " +
           std::to_string(unresolved) + " of " + std::to_string(4 * mus.size()) +
           " points unresolved at n = " + std::to_string(n) + ", drawn as open circles: slow motion, mu < 1)\n";
}

}  // namespace

void add_reproduce_command(CLI::App& app, Command& cmd) {
    auto out_dir = std::make_shared<std::string>("reproduce");
    auto n_modes = std::make_shared<int>(64);
    CLI::App* sub = app.add_subcommand("reproduce", "Reproduce the paper's table and Figs. 2-3 (section 5)");
    sub->add_option("--out", *out_dir, "output directory")->capture_default_str();
    add_integer(*sub, "--n", *n_modes, 8, 1024, "modes/collocation points (the table converges by n = 32)");
    sub->callback([out_dir, n_modes, &cmd] {
        cmd.report = true;
        cmd.action = [out_dir, n_modes](bool dry_run) {
            require_in_range("n", *n_modes, 8, 1024);
            if (dry_run) return Output{};
            OutputDir dir(*out_dir, "out");  // checked before anything is computed
            const int n = *n_modes;
            std::string text;
            text += "punchkit reproduce: section 5 of the paper (kappa = 1.8, lambda/beta = 1001)\n\n";
            // ---- the mu reading
            const ParabolicPunchSolution other =
                solve_parabolic_punch(KernelTable({kappa, 0.25, 0.06, 1000}), {512, Variant::paper, true, false});
            text += "Header \"mu x 10^-2 = 6, 8, 10\" read as mu = 600, 800, 1000: with it the eps = 8 column of\n"
                    "a, gamma, e matches every printed digit (kl = 1001). The other reading, mu = 0.06, gives\n"
                    "a x 10^2 = " + fmt("%.1f", 100 * other.a) +
                    " at eps = 0.25 (the fully relaxed layer), against the printed 41.31.\n";
            text += "k lambda: the paper's k = (1/beta)(1 - beta/lambda) gives kl = lambda/beta - 1 = 1000;\n"
                    "kl = lambda/beta = 1001 is what the printed eps = 8 values of a, gamma, e fit.\n\n";
            // ---- the table
            JsonWriter j;
            j.begin_object().string("version", version).number("kappa", kappa).string("mu_reading", "600, 800, 1000");
            j.begin_array("table");
            char line[256];
            std::snprintf(line, sizeof line, "%-6s %-8s %6s %9s %14s %7s %14s %7s %9s\n", "eps", "quantity", "mu",
                          "paper", "kl=1000", "d/ulp", "kl=1001", "d/ulp", "est.err");
            text += line;
            ParabolicPunchSolution sol[2][3][2];
            for (int ie = 0; ie < 2; ++ie)
                for (int im = 0; im < 3; ++im)
                    for (int ik = 0; ik < 2; ++ik)
                        sol[ie][im][ik] = solve_parabolic_punch(
                            KernelTable({kappa, eps_values[ie], mu_values[im], ik ? 1001.0 : 1000.0}),
                            {n, Variant::spectral, true, true});
            int matched = 0;
            for (int ie = 0; ie < 2; ++ie)
                for (int r = 0; r < 4; ++r)
                    for (int im = 0; im < 3; ++im) {
                        const double paper = table[r].paper[ie][im];
                        const double v0 = field(sol[ie][im][0], r), v1 = field(sol[ie][im][1], r);
                        const double d0 = (v0 - paper) / 0.01, d1 = (v1 - paper) / 0.01;
                        const double est = std::max(sol[ie][im][0].error_estimate, sol[ie][im][1].error_estimate);
                        if (std::fabs(d1) <= 1.0) ++matched;
                        std::snprintf(line, sizeof line, "%-6g %-8s %6g %9.2f %14.8f %7.1f %14.8f %7.1f %9.1e\n",
                                      eps_values[ie], table[r].name, mu_values[im], paper, v0, d0, v1, d1, est);
                        text += line;
                        j.begin_object()
                            .number("eps", eps_values[ie])
                            .string("quantity", std::string(table[r].name) + " x 100")
                            .number("mu", mu_values[im])
                            .number("paper", paper)
                            .number("kl1000", v0)
                            .number("kl1001", v1)
                            .number("error_estimate", est)
                            .end_object();
                    }
            j.end_array();
            text += "\n" + std::to_string(matched) +
                    " of 24 cells match the printed digits (+-1 in the last) with kl = 1001; see docs/paper-table.md\n"
                    "for the others (the g row and the eps = 0.25 column).\n\n";
            // ---- figures
            bool plotted = true;
            j.begin_array("figures");
            for (int fig = 2; fig <= 3; ++fig)
                for (int ie = 0; ie < 2; ++ie) {
                    const double eps = eps_values[ie];
                    Profiles pr;
                    const int points = 393;
                    const double xmax = fig == 2 ? 0.98 : 1.0;
                    for (int i = 0; i < points; ++i) pr.x.push_back(-xmax + 2 * xmax * i / (points - 1));
                    std::vector<LayerParameters> cases;
                    for (double mu : mu_values) cases.push_back({kappa, eps, mu, 1000});
                    cases.push_back({kappa, eps, 1.0, 0.0});
                    for (const LayerParameters& p : cases) {
                        const KernelTable k(p);
                        std::vector<double> y;
                        j.begin_object().number("figure", fig).number("eps", eps).number("mu", p.mu).number("kl", p.kl);
                        if (fig == 2) {
                            const FlatPunchSolution s = solve_flat_punch(k, {.n = 2 * n, .variant = Variant::spectral, .error_estimate = true});
                            for (double x : pr.x) y.push_back(s.pressure(x));
                            j.number("P_per_g", s.P_per_g).number("e_over_a", s.e_over_a).number("min_Phi", s.min_Phi)
                                .number("error_estimate", s.error_estimate);
                        } else {
                            const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
                            for (double x : pr.x) y.push_back(s.pressure(x));
                            j.number("a", s.a).number("gamma", s.gamma).number("e", s.e).number("g", s.g)
                                .number("error_estimate", s.error_estimate);
                        }
                        j.end_object();
                        pr.y.push_back(y);
                        pr.names.push_back(p.kl == 0 ? "elastic_kl0" : "mu" + fmt("%g", p.mu));
                    }
                    const std::string base = "fig" + std::to_string(fig) + "_eps" + fmt("%g", eps);
                    dir.write(base + ".csv", csv_text(pr));
                    PlotSpec spec;
                    spec.title = std::string(fig == 2 ? "Fig. 2 analogue: flat punch" : "Fig. 3 analogue: parabolic punch") +
                                 ", {/Symbol e} = " + fmt("%g", eps) + " ({/Symbol k} = 1.8, kl = 1000)";
                    spec.zero_line = spec.motion_arrow = true;
                    spec.xlabel = "x = X/a (moving frame)";
                    spec.ylabel = "pressure q(x) a / P";
                    spec.data_file = base + ".csv";
                    for (int c = 0; c < 3; ++c) spec.curves.push_back({"{/Symbol m} = " + fmt("%g", mu_values[c]), c + 2});
                    spec.curves.push_back({"elastic layer (kl = 0)", 5});
                    if (fig == 2) spec.extra = "set xrange [-1:1]";
                    plotted = render_plot(spec, dir, base) && plotted;
                    text += "wrote " + dir.file(base) + ".csv" + (plotted ? ", .png, .svg" : "") + "\n";
                }
            j.end_array();
            // ---- Fig. 2, eps where the linear pressure has tension: linear against unilateral contact
            j.begin_array("unilateral");
            for (double eps : eps_values) {
                Profiles pr;
                for (int i = 0; i < 393; ++i) pr.x.push_back(-0.98 + 1.96 * i / 392);
                bool any = false;
                std::vector<std::vector<double>> lin, uni;
                for (double mu : mu_values) {
                    const KernelTable k({kappa, eps, mu, 1000});
                    const FlatPunchSolution s = solve_flat_punch(k, {.n = 2 * n, .variant = Variant::spectral, .error_estimate = false});
                    const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(k, {.n = 2 * n, .variant = Variant::spectral, .error_estimate = true});
                    any = any || !u.full_contact;
                    std::vector<double> a, b;
                    for (double x : pr.x) {
                        a.push_back(s.pressure(x));
                        b.push_back(x == u.c2 || x == u.c1 ? 0.0 : u.pressure(x));
                    }
                    lin.push_back(a), uni.push_back(b);
                    text += "flat punch eps = " + fmt("%g", eps) + ", mu = " + fmt("%g", mu) + ": contact zone [" +
                            fmt("%.10f", u.c1) + ", " + fmt("%.10f", u.c2) + "], P/(Theta_f a g) = " + fmt("%.10f", u.P_per_g) +
                            " (linear, full contact: " + fmt("%.10f", s.P_per_g) + ")\n";
                    j.begin_object().number("eps", eps).number("mu", mu).numbers("contact", {u.c1, u.c2})
                        .number("P_per_g", u.P_per_g).number("e_over_a", u.e_over_a).number("error_estimate", u.error_estimate)
                        .end_object();
                }
                if (!any) continue;
                for (int c = 0; c < 3; ++c) pr.y.push_back(lin[c]), pr.names.push_back("linear_mu" + fmt("%g", mu_values[c]));
                for (int c = 0; c < 3; ++c) pr.y.push_back(uni[c]), pr.names.push_back("unilateral_mu" + fmt("%g", mu_values[c]));
                const std::string base = "fig2_unilateral_eps" + fmt("%g", eps);
                dir.write(base + ".csv", csv_text(pr));
                PlotSpec spec;
                spec.title = "Flat punch, {/Symbol e} = " + fmt("%g", eps) + ": linear (full contact) against unilateral contact";
                spec.zero_line = spec.motion_arrow = true;
                spec.xlabel = "x = X/a (moving frame)";
                spec.ylabel = "pressure q(x) a / P";
                spec.data_file = base + ".csv";
                for (int c = 0; c < 3; ++c) spec.curves.push_back({"linear, {/Symbol m} = " + fmt("%g", mu_values[c]), c + 2});
                for (int c = 0; c < 3; ++c) spec.curves.push_back({"unilateral, {/Symbol m} = " + fmt("%g", mu_values[c]), c + 5});
                spec.extra = "set xrange [-1:1]\nset yrange [-1:6]";
                plotted = render_plot(spec, dir, base) && plotted;
                text += "wrote " + dir.file(base) + ".csv" + (plotted ? ", .png, .svg" : "") + "\n";
            }
            j.end_array();
            // ---- the friction-against-speed curve
            text += friction_curve(dir, j, plotted, 2 * n);
            j.end_object();
            dir.write("results.json", j.str() + "\n");
            text += "wrote " + dir.file("results.json") + "\n" + dir.replaced_note();
            if (!plotted)
                text += "gnuplot was not found or failed: the CSV data and the .gp scripts are written; install\n"
                        "gnuplot (apt-get install gnuplot-nox), change to the output directory and run 'gnuplot FILE.gp'.\n";
            Output out;
            out.text = text;
            return out;
        };
    });
}

}  // namespace punchkit::app
