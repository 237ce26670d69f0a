// punchkit bench-report: error against run time for both punches and both variants on the paper's
// cases, timing of assembly against the dense LU, fitted scaling exponents. Writes DIR/report.csv
// (punch,variant,eps,mu,n,error,seconds,...), DIR/report.md and DIR/error_vs_time.{png,svg}.
#include <Eigen/LU>
#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <fstream>
#include <iostream>

#include "solvers/src/dense_lu.hpp"  // private: the solvers' LU
#include "commands.hpp"
#include "files.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "punchkit/errors.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/parabolic_system.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"

namespace punchkit::app {
namespace {

using clock_type = std::chrono::steady_clock;

// Median wall time of `repeats` runs of f (seconds).
double median_seconds(const std::function<void()>& f, int repeats) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = clock_type::now();
        f();
        t.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

int repeats_for(int n) { return n <= 128 ? 7 : n <= 1024 ? 3 : 1; }

// The 1-minute load average (/proc/loadavg), or "unknown": the machine's load belongs next to its timings.
std::string load_average() {
    std::ifstream f("/proc/loadavg");
    std::string one;
    return f >> one ? one : std::string("unknown");
}

struct Sample {
    std::string punch, variant;
    double eps, mu;
    int n;
    double error, seconds;
};

// Outputs of one solve, as a vector (flat: P, e; parabolic: a, gamma, e, g).
std::vector<double> outputs(const std::string& punch, const LayerParameters& p, int n, Variant v) {
    const KernelTable k(p, {.w_max = 2.0, .use_cache = false});  // the table is part of the cost
    if (punch == "flat") {
        const FlatPunchSolution s = solve_flat_punch(k, {.n = n, .variant = v, .error_estimate = false});
        return {s.P_per_g, s.e_over_a};
    }
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n, .variant = v, .error_estimate = false, .indentation = true});
    return {s.a, s.gamma, s.e, s.g};
}

double max_relative(const std::vector<double>& a, const std::vector<double>& ref) {
    double e = 0;
    for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::fabs(a[i] - ref[i]) / std::max(std::fabs(ref[i]), 1e-300));
    return std::max(e, 1e-17);
}

double fitted_exponent(const std::vector<std::pair<double, double>>& nt) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (auto [n, t] : nt) {
        const double x = std::log(n), y = std::log(t);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double m = static_cast<double>(nt.size());
    return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

// "N | seconds" of the first N that reached 1e-10, or "not reached (best E at N = max) | -".
std::string target_cells(int n, double seconds, double best, int max_n) {
    if (n) return std::to_string(n) + " | " + fmt("%.2e", seconds);
    return "not reached (best " + fmt("%.1e", best) + " up to N = " + std::to_string(max_n) + ") | -";
}

}  // namespace

void add_bench_report_command(CLI::App& app, Command& cmd) {
    auto out_dir = std::make_shared<std::string>("bench-report");
    auto max_n = std::make_shared<int>(2048);
    CLI::App* sub = app.add_subcommand("bench-report", "Error against run time, assembly against LU, scaling exponents");
    sub->add_option("--out", *out_dir, "output directory")->capture_default_str();
    add_integer(*sub, "--max-n", *max_n, 16, largest_n, "largest N (powers of two from 8)");
    sub->callback([out_dir, max_n, &cmd] {
        cmd.report = true;
        cmd.action = [out_dir, max_n](bool dry_run) {
            require_in_range("max-n", *max_n, 16, largest_n);
            if (dry_run) return Output{};
            OutputDir dir(*out_dir, "out");  // checked before anything is computed
            const std::string load_at_start = load_average();
            std::vector<Sample> samples;
            std::string md = "# punchkit bench-report\n\nMedian wall time of a full solve (kernel table included, no cache) "
                             "against the relative error of its outputs (flat: P, e; parabolic: a, gamma, e, g) with "
                             "respect to the spectral solution at N = 256. kappa = 1.8, kl = 1000, mu = 600.\n\n";
            std::string summary;
            for (const std::string punch : {"flat", "parabolic"})
                for (double eps : {0.25, 8.0}) {
                    const LayerParameters p{1.8, eps, 600, 1000};
                    const std::vector<double> ref = outputs(punch, p, 256, Variant::spectral);
                    double t_target[2] = {NAN, NAN};
                    int n_target[2] = {0, 0};
                    double best[2] = {1, 1};
                    for (Variant v : {Variant::spectral, Variant::paper}) {
                        const int vi = v == Variant::paper;
                        for (int n = 8; n <= *max_n; n *= 2) {
                            if (v == Variant::spectral && n > 128) break;  // converged to rounding by n = 128
                            std::vector<double> o;
                            const double sec = median_seconds([&] { o = outputs(punch, p, n, v); }, repeats_for(n));
                            const double err = max_relative(o, ref);
                            samples.push_back({punch, to_string(v), eps, 600, n, err, sec});
                            best[vi] = std::min(best[vi], err);
                            if (err <= 1e-10 && n_target[vi] == 0) n_target[vi] = n, t_target[vi] = sec;
                            std::cerr << "bench-report: " << punch << " " << to_string(v) << " eps=" << eps << " n=" << n
                                      << " error=" << err << " seconds=" << sec << "\n";
                        }
                    }
                    summary += "| " + punch + " | " + fmt("%g", eps) + " | " + target_cells(n_target[0], t_target[0], best[0], *max_n) +
                               " | " + target_cells(n_target[1], t_target[1], best[1], *max_n) + " | " +
                               (n_target[0] && n_target[1] ? fmt("%.0fx", t_target[1] / t_target[0]) : std::string("-")) + " |\n";
                }
            md += "## Time to relative error 1e-10\n\n| punch | eps | spectral N | spectral s | paper N | paper s | "
                  "speed-up |\n|---|---|---|---|---|---|---|\n" + summary;
            // ---- assembly against LU, and scaling
            md += "\n## Assembly against dense LU (eps = 0.25, mu = 600, kl = 1000, spectral)\n\n"
                  "| N | flat assembly s | flat LU s | parabolic assembly s | parabolic LU s |\n|---|---|---|---|---|\n";
            std::vector<std::pair<double, double>> fa, fl, pa, pl;
            const KernelTable k({1.8, 0.25, 600, 1000});
            for (int n = 64; n <= *max_n; n *= 2) {
                Eigen::MatrixXd A, M;
                const int r = repeats_for(n);
                const double tfa = median_seconds([&] { A = flat_punch_matrix(k, n, Variant::spectral); }, r);
                const double tfl = median_seconds([&] { detail::DenseLU lu(A); }, r);  // the solvers' LU
                const double tpa = median_seconds([&] { M = parabolic_system_matrix(k, n, Variant::spectral); }, r);
                const double tpl = median_seconds([&] { detail::DenseLU lu(M.bottomRows(n)); }, r);
                md += "| " + std::to_string(n) + " | " + fmt("%.3e", tfa) + " | " + fmt("%.3e", tfl) + " | " +
                      fmt("%.3e", tpa) + " | " + fmt("%.3e", tpl) + " |\n";
                if (n >= 256) fa.push_back({n, tfa}), fl.push_back({n, tfl}), pa.push_back({n, tpa}), pl.push_back({n, tpl});
            }
            if (*max_n < 64) md += "| - | (--max-n below 64: no sizes measured) | | | |\n";
            if (fa.size() >= 2) {
                const std::string exps = "fitted exponents (N >= 256): flat assembly " + fmt("%.2f", fitted_exponent(fa)) +
                                         ", flat LU " + fmt("%.2f", fitted_exponent(fl)) + ", parabolic assembly " +
                                         fmt("%.2f", fitted_exponent(pa)) + ", parabolic LU " + fmt("%.2f", fitted_exponent(pl));
                md += "\n" + exps + " (N^2 log N fits about 2.1-2.2 over this range; LU is N^3)\n";
            } else {
                md += "\nno scaling exponents: they need two sizes N >= 256 (--max-n >= 512)\n";
            }
            md += "\nMeasured with " + std::to_string(omp_get_max_threads()) + " OpenMP thread(s); load average (1 min) " +
                  load_at_start + " at the start, " + load_average() + " at the end.\n";
            // ---- files
            std::string csv = "punch,variant,eps,mu,n,error,seconds\n";
            for (const Sample& x : samples)
                csv += x.punch + "," + x.variant + "," + format_number(x.eps) + "," + format_number(x.mu) + "," +
                       std::to_string(x.n) + "," + format_number(x.error) + "," + format_number(x.seconds) + "\n";
            dir.write("report.csv", csv);
            dir.write("report.md", md);
            PlotSpec spec;  // one data file per curve (columns seconds, error)
            spec.title = "punchkit: relative error against solve time ({/Symbol k} = 1.8, kl = 1000, {/Symbol m} = 600)";
            spec.xlabel = "solve time [s] (median, kernel table included)";
            spec.ylabel = "max relative error of the outputs";
            spec.logx = spec.logy = true;
            spec.style = "linespoints lw 2";
            int curve = 0;
            for (const std::string punch : {"flat", "parabolic"})
                for (const std::string variant : {"spectral", "paper"})
                    for (double eps : {0.25, 8.0}) {
                        const std::string f = "curve" + std::to_string(curve++) + ".csv";
                        std::string c = "seconds,error\n";
                        for (const Sample& x : samples)
                            if (x.punch == punch && x.variant == variant && x.eps == eps)
                                c += format_number(x.seconds) + "," + format_number(x.error) + "\n";
                        dir.write(f, c);
                        spec.curves.push_back({punch + " " + variant + " {/Symbol e} = " + fmt("%g", eps), 2, f});
                    }
            const bool plotted = render_plot(spec, dir, "error_vs_time");
            std::string text = md + "\nwrote " + dir.file("report.csv") + ", " + dir.file("report.md") +
                               (plotted ? ", " + dir.file("error_vs_time") + ".png/.svg" : " (gnuplot missing: no plot)") + "\n" +
                               dir.replaced_note();
            Output out;
            out.text = text;
            return out;
        };
    });
}

}  // namespace punchkit::app
