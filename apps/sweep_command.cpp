// punchkit sweep: a grid of (kappa, eps, mu, kl) solved in parallel on all cores, kernel tables
// shared through the cache, only the requested outputs computed (no pressure profiles; no
// indentation or error estimate unless asked), progress bar with ETA on a terminal.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"

namespace punchkit::app {
namespace {

const std::vector<std::string> flat_outputs{"P_per_g", "e_over_a", "sif_left", "sif_right", "min_Phi", "error_estimate",
                                            "error_P_per_g", "error_e_over_a"};
const std::vector<std::string> parabolic_outputs{"a", "gamma", "e", "g", "P_hat", "error_estimate"};

std::vector<std::string> split_names(const std::string& s) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos <= s.size()) {
        const std::size_t c = s.find(',', pos);
        out.push_back(s.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
        if (c == std::string::npos) break;
        pos = c + 1;
    }
    return out;
}

std::map<std::string, double> solve_case(bool flat, const LayerParameters& p, int n, Variant v, Nodes nodes,
                                         const std::vector<std::string>& want) {
    const bool estimate = std::any_of(want.begin(), want.end(), [](const std::string& w) { return w.rfind("error_", 0) == 0; });
    const KernelTable k(p);  // cached tables are shared between cases with the same kappa, mu/eps
    if (flat) {
        FlatPunchOptions o{n, v, estimate};
        o.nodes = nodes;
        const FlatPunchSolution s = solve_flat_punch(k, o);
        return {{"P_per_g", s.P_per_g}, {"e_over_a", s.e_over_a}, {"sif_left", s.sif_left},
                {"sif_right", s.sif_right}, {"min_Phi", s.min_Phi}, {"error_estimate", s.error_estimate},
                {"error_P_per_g", s.error_P}, {"error_e_over_a", s.error_e}};
    }
    const bool indentation = std::count(want.begin(), want.end(), "g") > 0;
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {n, v, estimate, indentation, nodes});
    return {{"a", s.a}, {"gamma", s.gamma}, {"e", s.e}, {"g", s.g}, {"P_hat", s.P_hat}, {"error_estimate", s.error_estimate}};
}

void progress(std::size_t done, std::size_t total, double elapsed) {
    const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
    const double eta = done ? elapsed * (total - done) / done : 0.0;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu  elapsed %.1fs  ETA %.1fs ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total, elapsed, eta);
}

}  // namespace

void add_sweep_command(CLI::App& app, Command& cmd) {
    struct Args {
        std::string punch = "parabolic", kappa = "1.8", eps = "0.25,8", mu = "1,10,100,600,1000,10000", kl = "1000";
        std::string outputs, variant = "spectral", nodes = "auto", format = "csv", plot, out_dir = "sweep";
        int n = 64, threads = 0;
    };
    auto args = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("sweep", "Solve a grid of (kappa, eps, mu, kl) in parallel");
    sub->add_option("--punch", args->punch, "parabolic or rectangular")->capture_default_str();
    sub->add_option("--kappa", args->kappa, "comma-separated kappa values")->capture_default_str();
    sub->add_option("--eps", args->eps, "comma-separated eps values")->capture_default_str();
    sub->add_option("--mu", args->mu, "comma-separated mu values")->capture_default_str();
    sub->add_option("--kl", args->kl, "comma-separated kl values")->capture_default_str();
    sub->add_option("--n", args->n, "modes / collocation points")->capture_default_str();
    sub->add_option("--variant", args->variant, "spectral or paper")->capture_default_str();
    sub->add_option("--nodes", args->nodes, "auto, chebyshev or sine-mapped (spectral variant)")->capture_default_str();
    sub->add_option("--outputs", args->outputs, "comma-separated outputs (default: all of the punch)");
    sub->add_option("--threads", args->threads, "worker threads (default: all cores)");
    sub->add_option("--format", args->format, "csv, json or table")->capture_default_str();
    sub->add_option("--plot", args->plot, "plot this output against mu, one curve per eps (PNG/SVG in --out)");
    sub->add_option("--out", args->out_dir, "directory for the plot and its data")->capture_default_str();
    sub->callback([args, &cmd] {
        cmd.format = args->format;
        cmd.action = [args](bool dry_run) {
            if (args->punch != "parabolic" && args->punch != "rectangular")
                throw InvalidParameter("punch", args->punch, "parabolic or rectangular");
            const bool flat = args->punch == "rectangular";
            const Variant v = parse_variant(args->variant);
            const Nodes nodes = parse_nodes(args->nodes);
            const auto& known = flat ? flat_outputs : parabolic_outputs;
            const std::vector<std::string> want = args->outputs.empty() ? known : split_names(args->outputs);
            for (const auto& w : want)
                if (std::find(known.begin(), known.end(), w) == known.end())
                    throw InvalidParameter("outputs", w, "one of the " + args->punch + " outputs");
            if (!args->plot.empty() && std::find(want.begin(), want.end(), args->plot) == want.end())
                throw InvalidParameter("plot", args->plot, "one of the requested outputs");
            std::vector<LayerParameters> cases;
            for (double k : parse_number_list(args->kappa, "kappa"))
                for (double e : parse_number_list(args->eps, "eps"))
                    for (double m : parse_number_list(args->mu, "mu"))
                        for (double l : parse_number_list(args->kl, "kl")) {
                            const LayerParameters p{k, e, m, l};
                            p.validate();
                            cases.push_back(p);
                        }
            if (cases.size() > 100000) throw InvalidParameter("grid", static_cast<double>(cases.size()), "<= 100000 cases");
            if (args->n < 2 || args->n > 4096) throw InvalidParameter("n", args->n, "an integer in [2, 4096]");
            if (args->threads < 0 || args->threads > 256) throw InvalidParameter("threads", args->threads, "in [0, 256]");
            if (dry_run) return Output{};
            std::vector<std::map<std::string, double>> results(cases.size());
            std::vector<std::string> failures(cases.size());
            std::atomic<std::size_t> next{0}, done{0};
            const auto t0 = std::chrono::steady_clock::now();
            const unsigned workers = args->threads ? args->threads : std::max(1u, std::thread::hardware_concurrency());
            auto work = [&] {
                omp_set_num_threads(1);  // parallel over cases, not inside them
                for (std::size_t i; (i = next++) < cases.size();) {
                    try {
                        results[i] = solve_case(flat, cases[i], args->n, v, nodes, want);
                    } catch (const NumericalFailure& e) {
                        failures[i] = e.what();
                    } catch (const InvalidParameter& e) {  // e.g. forced sine-mapped nodes at mu < 1
                        failures[i] = e.what();
                    }
                    ++done;
                }
            };
            std::vector<std::thread> pool;
            for (unsigned t = 0; t < workers; ++t) pool.emplace_back(work);
            const bool tty = isatty(STDERR_FILENO);
            bool shown = false;
            while (done < cases.size()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
                const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                if (tty && el > 1.0) progress(done, cases.size(), el), shown = true;
            }
            for (auto& t : pool) t.join();
            if (shown) std::fprintf(stderr, "\n");
            Output out;
            out.set("punch", args->punch);
            out.set("variant", std::string(to_string(v)));
            out.set("n", static_cast<long>(args->n));
            out.columns = {"kappa", "eps", "mu", "kl"};
            for (const auto& w : want) out.columns.push_back(w);
            for (std::size_t i = 0; i < cases.size(); ++i) {
                if (!failures[i].empty()) std::cerr << "punchkit: sweep: " << cases[i].describe() << ": " << failures[i] << "\n";
                std::vector<double> row{cases[i].kappa, cases[i].eps, cases[i].mu, cases[i].kl};
                for (const auto& w : want) row.push_back(failures[i].empty() ? results[i][w] : std::nan(""));
                out.rows.push_back(row);
            }
            if (!args->plot.empty()) {
                std::filesystem::create_directories(args->out_dir);
                const std::string base = args->out_dir + "/sweep_" + args->plot;
                const auto eps_list = parse_number_list(args->eps, "eps"), mu_list = parse_number_list(args->mu, "mu");
                const std::size_t col = 4 + (std::find(want.begin(), want.end(), args->plot) - want.begin());
                std::ofstream f(base + ".csv");
                f << "mu";
                for (double e : eps_list) f << ",eps" << e;
                f << "\n";
                for (double m : mu_list) {
                    f << format_number(m);
                    for (double e : eps_list)
                        for (const auto& r : out.rows)  // first kappa and kl of the grid
                            if (r[1] == e && r[2] == m && r[0] == out.rows[0][0] && r[3] == out.rows[0][3]) {
                                f << "," << format_number(r[col]);
                                break;
                            }
                    f << "\n";
                }
                f.close();
                PlotSpec spec;
                spec.title = args->punch + " punch: " + args->plot + " against mu (kappa = " + format_number(out.rows[0][0]) +
                             ", kl = " + format_number(out.rows[0][3]) + ")";
                spec.xlabel = "mu = lambda V / a";
                spec.ylabel = args->plot;
                spec.data_file = base + ".csv";
                spec.logx = true;
                for (std::size_t e = 0; e < eps_list.size(); ++e)
                    spec.curves.push_back({"eps = " + format_number(eps_list[e]), static_cast<int>(e) + 2});
                if (!render_plot(spec, base))
                    std::cerr << "punchkit: gnuplot missing or failed: data in " << base << ".csv, script " << base << ".gp\n";
            }
            return out;
        };
    });
}

}  // namespace punchkit::app
