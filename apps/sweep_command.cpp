// punchkit sweep: a grid of (kappa, eps, mu, kl) solved in parallel on all cores, kernel tables
// shared through the cache, only the requested outputs computed (no pressure profiles; no
// indentation unless asked), progress bar with ETA on a terminal. Rows are written in case order as
// soon as they are computed (an interrupted sweep keeps them); every row says whether it is resolved.
// Exit code 3 when any case failed (its row holds nulls), else 0; unresolved cases are counted on stderr.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <thread>
#include <utility>

#include "commands.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/version.hpp"

namespace punchkit::app {
namespace {

constexpr std::size_t max_cases = 100000;

const std::vector<std::string> flat_outputs{"P_per_g", "e_over_a", "sif_left", "sif_right", "min_Phi", "error_estimate",
                                            "error_P_per_g", "error_e_over_a"};
const std::vector<std::string> parabolic_outputs{"a", "gamma", "e", "g", "P_hat", "error_estimate", "friction"};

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

struct CaseResult {
    std::map<std::string, double> values;
    double error_estimate = std::nan("");
    std::string failure;
};

CaseResult solve_case(bool flat, const LayerParameters& p, int n, Variant v, Nodes nodes, bool estimate,
                      const std::vector<std::string>& want) {
    const KernelTable k(p);  // cached tables are shared between cases with the same kappa, mu/eps
    if (flat) {
        const FlatPunchSolution s = solve_flat_punch(k, {.n = n, .variant = v, .error_estimate = estimate, .nodes = nodes});
        return {{{"P_per_g", s.P_per_g}, {"e_over_a", s.e_over_a}, {"sif_left", s.sif_left},
                 {"sif_right", s.sif_right}, {"min_Phi", s.min_Phi}, {"error_estimate", s.error_estimate},
                 {"error_P_per_g", s.error_P}, {"error_e_over_a", s.error_e}},
                s.error_estimate, {}};
    }
    const bool indentation = std::count(want.begin(), want.end(), "g") > 0;
    const ParabolicPunchSolution s = solve_parabolic_punch(
        k, {.n = n, .variant = v, .error_estimate = estimate, .indentation = indentation, .nodes = nodes});
    return {{{"a", s.a}, {"gamma", s.gamma}, {"e", s.e}, {"g", s.g}, {"P_hat", s.P_hat}, {"friction", s.friction()},
             {"error_estimate", s.error_estimate}},
            s.error_estimate, {}};
}

void progress(std::size_t done, std::size_t total, double elapsed) {
    const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
    const double eta = done ? elapsed * (total - done) / done : 0.0;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu  elapsed %.1fs  ETA %.1fs ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total, elapsed, eta);
}

struct Args {
    std::string punch = "parabolic", kappa = "1.8", eps = "0.25,8", mu = "1,10,100,600,1000,10000", kl = "1000";
    std::string spectrum;  // KL:MU,...: then the mu axis scales every mu_i (mu_0 = the axis value), kl is not an axis
    std::string outputs, variant = "spectral", nodes = "auto", format = "csv", plot, out_dir = "sweep";
    int n = 64, threads = 0;
    bool no_estimate = false;
};

// The grid, validated: its size is checked from the list lengths before anything is built.
std::vector<LayerParameters> grid(const Args& a) {
    const auto ks = parse_number_list(a.kappa, "kappa"), es = parse_number_list(a.eps, "eps");
    const auto ms = parse_number_list(a.mu, "mu");
    const std::vector<ViscousTerm> spectrum = a.spectrum.empty() ? std::vector<ViscousTerm>{} : parse_spectrum(a.spectrum, "--spectrum");
    const auto ls = spectrum.empty() ? parse_number_list(a.kl, "kl") : std::vector<double>{0.0};
    const double count = static_cast<double>(ks.size()) * es.size() * ms.size() * ls.size();
    if (count > max_cases)
        throw InvalidParameter("grid", count, "at most " + std::to_string(max_cases) + " cases (kappa x eps x mu x kl values)");
    std::vector<LayerParameters> cases;
    for (double k : ks)
        for (double e : es)
            for (double m : ms)
                for (double l : ls) {
                    LayerParameters p{k, e, m, l};
                    if (!spectrum.empty()) {  // the speed axis: mu_i = mu_i (m / mu_0), term 0 exactly m
                        std::vector<ViscousTerm> t = spectrum;
                        for (ViscousTerm& x : t) x.mu *= m / spectrum[0].mu;
                        t[0].mu = m;
                        p = LayerParameters::with_spectrum(k, e, std::move(t));
                    }
                    p.validate();
                    cases.push_back(p);
                }
    return cases;
}

// Formats the header, the rows and the end of the output in one of the streaming formats.
class RowWriter {
public:
    RowWriter(Format f, const std::vector<std::string>& columns, const std::string& punch, const std::string& variant, int n)
        : f_(f), columns_(columns) {
        if (f_ == Format::csv) {
            text_ = "# punch=" + punch + "\n# variant=" + variant + "\n# n=" + std::to_string(n) + "\n";
            for (std::size_t c = 0; c < columns_.size(); ++c) text_ += (c ? "," : "") + columns_[c];
            text_ += ",resolved\n";
        } else if (f_ == Format::json) {  // the object's head; the points follow, then footer()
            JsonWriter j;
            j.begin_object().string("version", version).string("punch", punch).string("variant", variant).integer("n", n);
            text_ = j.begin_array("points").str();
        }
    }
    std::string header() { return std::exchange(text_, {}); }
    std::string row(std::size_t index, const std::vector<double>& values, bool resolved, const std::string& failure) {
        if (f_ == Format::csv) {
            std::string s;
            for (std::size_t c = 0; c < values.size(); ++c) s += (c ? "," : "") + format_number(values[c]);
            return s + (resolved ? ",true\n" : ",false\n");
        }
        JsonWriter j;
        j.begin_object();
        if (f_ == Format::jsonl) j.integer("index", static_cast<long>(index));
        for (std::size_t c = 0; c < values.size(); ++c) j.number(columns_[c].c_str(), values[c]);
        j.boolean("resolved", resolved);
        if (!failure.empty()) j.string("failure", failure);
        j.end_object();
        if (f_ == Format::jsonl) return j.str() + "\n";
        return (rows_++ ? "," : "") + j.str();
    }
    std::string footer() const { return f_ == Format::json ? "]}\n" : ""; }

private:
    Format f_;
    std::vector<std::string> columns_;
    std::string text_;
    std::size_t rows_ = 0;
};

// Writes DIR/sweep_OUTPUT.csv (one column per eps, first kappa and kl of the grid) and its plot.
void plot_output(const Args& a, OutputDir& dir, const Output& out, const std::vector<std::string>& want) {
    const std::string name = "sweep_" + a.plot;
    const auto eps_list = parse_number_list(a.eps, "eps"), mu_list = parse_number_list(a.mu, "mu");
    const std::size_t col = 4 + (std::find(want.begin(), want.end(), a.plot) - want.begin());
    std::string csv = "mu";
    for (double e : eps_list) csv += ",eps" + format_number(e);
    csv += "\n";
    for (double m : mu_list) {
        csv += format_number(m);
        for (double e : eps_list)
            for (const auto& r : out.rows)
                if (r[1] == e && r[2] == m && r[0] == out.rows[0][0] && r[3] == out.rows[0][3]) {
                    csv += "," + format_number(r[col]);
                    break;
                }
        csv += "\n";
    }
    dir.write(name + ".csv", csv);
    PlotSpec spec;
    spec.title = a.punch + " punch: " + a.plot + " against mu (kappa = " + format_number(out.rows[0][0]) +
                 ", kl = " + format_number(out.rows[0][3]) + ")";
    spec.xlabel = "{/Symbol m} = {/Symbol l} V / a";
    spec.ylabel = a.plot;
    spec.data_file = name + ".csv";
    spec.logx = true;
    for (std::size_t e = 0; e < eps_list.size(); ++e)
        spec.curves.push_back({"{/Symbol e} = " + format_number(eps_list[e]), static_cast<int>(e) + 2});
    if (!render_plot(spec, dir, name))
        std::fprintf(stderr, "punchkit: gnuplot not found: data in %s (cd there and run 'gnuplot %s.gp')\n",
                     printable_utf8(dir.path()).c_str(), name.c_str());
}

// Solves the cases on `workers` threads; the calling thread emits finished rows in case order.
void run_cases(const std::vector<LayerParameters>& cases, unsigned workers, const std::function<CaseResult(std::size_t)>& solve,
               const std::function<void(std::size_t, const CaseResult&)>& emit, std::vector<CaseResult>& results) {
    std::vector<std::atomic<bool>> ready(cases.size());
    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<bool> stop{false};
    auto work = [&] {
        omp_set_num_threads(1);  // parallel over cases, not inside them
        for (std::size_t i; !stop && (i = next++) < cases.size();) {
            try {
                results[i] = solve(i);
            } catch (const NumericalFailure& e) {
                results[i].failure = e.what();
            } catch (const InvalidParameter& e) {  // e.g. forced sine-mapped nodes, mu < 0.01 with kl > 0
                results[i].failure = e.what();
            } catch (const std::exception& e) {  // e.g. bad_alloc at a large n on many threads
                results[i].failure = std::string("error: ") + e.what();
            }
            ready[i] = true;
            ++done;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < workers; ++t) pool.emplace_back(work);
    const auto t0 = std::chrono::steady_clock::now();
    const bool tty = isatty(STDERR_FILENO);
    bool shown = false;
    try {
        for (std::size_t emitted = 0; emitted < cases.size();) {
            while (emitted < cases.size() && ready[emitted]) emit(emitted, results[emitted]), ++emitted;
            if (emitted == cases.size()) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (tty && el > 1.0) progress(done, cases.size(), el), shown = true;
        }
    } catch (...) {  // stdout failed: stop the workers before reporting
        stop = true;
        for (auto& t : pool) t.join();
        throw;
    }
    for (auto& t : pool) t.join();
    if (shown) std::fprintf(stderr, "\n");
}

Output run_sweep(const Args& a, const OutputSink& sink, bool dry_run) {
    if (a.punch != "parabolic" && a.punch != "rectangular") throw InvalidParameter("punch", a.punch, "parabolic or rectangular");
    const bool flat = a.punch == "rectangular";
    const Format format = parse_format(a.format, true);
    const Variant v = parse_variant(a.variant);
    const Nodes nodes = parse_nodes(a.nodes);
    const auto& known = flat ? flat_outputs : parabolic_outputs;
    const std::vector<std::string> want = a.outputs.empty() ? known : split_names(a.outputs);
    for (const auto& w : want)
        if (std::find(known.begin(), known.end(), w) == known.end()) throw InvalidParameter("outputs", w, "one of the " + a.punch + " outputs");
    if (!a.plot.empty() && std::find(want.begin(), want.end(), a.plot) == want.end())
        throw InvalidParameter("plot", a.plot, "one of the requested outputs");
    const bool estimate_wanted = std::any_of(want.begin(), want.end(), [](const std::string& w) { return w.rfind("error_", 0) == 0; });
    if (a.no_estimate && estimate_wanted) throw InvalidParameter("no-estimate", "given", "left out when an error output is requested");
    const std::vector<LayerParameters> cases = grid(a);
    if (dry_run) return Output{};
    std::optional<OutputDir> dir;
    if (!a.plot.empty()) dir.emplace(a.out_dir, "out");
    Output out;  // the table format is rendered from it at the end; the others are streamed
    out.set("punch", a.punch);
    out.set("variant", std::string(to_string(v)));
    out.set("n", static_cast<long>(a.n));
    out.columns = {"kappa", "eps", "mu", "kl"};
    for (const auto& w : want) out.columns.push_back(w);
    const bool streamed = format != Format::table;
    RowWriter writer(format, out.columns, a.punch, to_string(v), a.n);
    out.columns.push_back("resolved");  // the table format's last column: 1 or 0
    if (streamed) sink(writer.header());
    std::vector<CaseResult> results(cases.size());
    std::size_t failed = 0, unresolved = 0;
    std::string first_unresolved;
    auto solve = [&](std::size_t i) { return solve_case(flat, cases[i], a.n, v, nodes, !a.no_estimate, want); };
    auto emit = [&](std::size_t i, const CaseResult& r) {
        const bool ok = r.failure.empty(), resolved = ok && r.error_estimate <= resolved_threshold;
        if (!ok) std::fprintf(stderr, "punchkit: sweep: %s: %s\n", cases[i].describe().c_str(), r.failure.c_str());
        failed += !ok;
        if (ok && !resolved && ++unresolved <= 3) first_unresolved += "\n  " + cases[i].describe();
        const bool sp = !cases[i].spectrum.empty();  // a spectrum: mu = mu_0 (the axis), kl = sum kl_i
        std::vector<double> row{cases[i].kappa, cases[i].eps, sp ? cases[i].spectrum[0].mu : cases[i].mu,
                                sp ? cases[i].total_kl() : cases[i].kl};
        for (const auto& w : want) row.push_back(ok ? r.values.at(w) : std::nan(""));
        if (streamed) sink(writer.row(i, row, resolved, r.failure));
        row.push_back(resolved ? 1.0 : 0.0);
        out.rows.push_back(std::move(row));
    };
    const unsigned workers = a.threads ? a.threads : std::max(1u, std::thread::hardware_concurrency());
    run_cases(cases, workers, solve, emit, results);
    if (streamed) sink(writer.footer());
    if (a.no_estimate)
        std::fprintf(stderr, "punchkit: warning: sweep: --no-estimate: no error estimates, every row is unverified (resolved = false)\n");
    else if (unresolved)
        std::fprintf(stderr, "punchkit: warning: sweep: %zu of %zu cases unresolved (error estimate > %g; increase --n), e.g.%s\n",
                     unresolved, cases.size(), resolved_threshold, first_unresolved.c_str());
    if (dir) plot_output(a, *dir, out, want);
    out.streamed = streamed;
    out.exit_code = failed ? 3 : 0;
    if (failed) std::fprintf(stderr, "punchkit: sweep: %zu of %zu cases failed (null in their rows): exit code 3\n", failed, cases.size());
    return out;
}

}  // namespace

void add_sweep_command(CLI::App& app, Command& cmd) {
    auto args = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("sweep", "Solve a grid of (kappa, eps, mu, kl) in parallel");
    sub->add_option("--punch", args->punch, "parabolic or rectangular")->capture_default_str();
    sub->add_option("--kappa", args->kappa, "comma-separated kappa values")->capture_default_str();
    sub->add_option("--eps", args->eps, "comma-separated eps values")->capture_default_str();
    sub->add_option("--mu", args->mu, "comma-separated mu values")->capture_default_str();
    CLI::Option* kl = sub->add_option("--kl", args->kl, "comma-separated kl values")->capture_default_str();
    sub->add_option("--spectrum", args->spectrum,
                    "a retardation spectrum KL:MU[,KL:MU...] instead of --kl: the --mu values are then mu_0, the first term's, "
                    "and every mu_i is scaled with it (mu_i = lambda_i V/a: the mu axis is the speed); the kl column is sum kl_i")
        ->excludes(kl);
    add_integer(*sub, "--n", args->n, 2, largest_n, "modes / collocation points");
    sub->add_option("--variant", args->variant, "spectral or paper")->capture_default_str();
    sub->add_option("--nodes", args->nodes, "auto, chebyshev or sine-mapped (spectral variant)")->capture_default_str();
    sub->add_option("--outputs", args->outputs, "comma-separated outputs (default: all of the punch)");
    add_integer(*sub, "--threads", args->threads, 0, 256, "worker threads (0: all cores)");
    sub->add_flag("--no-estimate", args->no_estimate, "skip the error estimates (faster; every row is then resolved = false)");
    sub->add_option("--format", args->format,
                    "csv, json, jsonl (one object per case, with its index) or table; all but table are written row by row")
        ->capture_default_str();
    sub->add_option("--plot", args->plot, "plot this output against mu, one curve per eps (PNG/SVG in --out)");
    sub->add_option("--out", args->out_dir, "directory for the plot and its data")->capture_default_str();
    sub->callback([args, &cmd] {
        cmd.format = args->format;
        cmd.jsonl = true;
        cmd.action = [args, &cmd](bool dry_run) { return run_sweep(*args, cmd.sink, dry_run); };
    });
}

}  // namespace punchkit::app
