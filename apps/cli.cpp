// The punchkit command line as a function (the program's main and the fuzz target call it).
// Exit codes: 0 success, 1 input/output or other error, 2 invalid input (message on stderr, nothing
// on stdout), 3 numerical failure (a sweep: some cases failed, the others printed), 4 a --tol not
// reached (results printed).
#include "cli.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "commands.hpp"
#include "files.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/supported_range.hpp"
#include "punchkit/version.hpp"

namespace punchkit::app {

namespace {

std::string invalid_text(const std::string& text, const std::string& allowed) {
    return "invalid value '" + printable_utf8(text, 60) + "': must be " + allowed;
}

// Every floating-point option: the whole text is one finite number (CLI11 alone turns '' into 0).
const CLI::Validator finite_number_text(
    [](std::string& text) {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v) || errno == ERANGE) return invalid_text(text, "a finite number");
        return std::string();
    },
    "");

}  // namespace

CLI::Option* add_integer(CLI::App& sub, const std::string& name, int& target, int lo, int hi, const std::string& help) {
    const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const CLI::Validator check(
        [lo, hi, allowed](std::string& text) {
            char* end = nullptr;
            errno = 0;
            const long v = std::strtol(text.c_str(), &end, 10);
            if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi) return invalid_text(text, allowed);
            return std::string();
        },
        "");
    return sub.add_option(name, target, help + " (" + allowed + ")")->check(check)->capture_default_str();
}

std::vector<ViscousTerm> parse_spectrum(const std::string& text, const char* option) {
    std::vector<ViscousTerm> out;
    std::size_t pos = 0;
    const std::string allowed = "KL:MU[,KL:MU...] with finite KL >= 0 and MU > 0, at most " +
                                std::to_string(max_spectrum_terms) + " terms (e.g. 300:20,700:2000)";
    while (pos <= text.size()) {
        const std::size_t comma = text.find(',', pos);
        const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        const std::string name = std::string(option) + "[" + std::to_string(out.size()) + "]";  // 0-based, as spectrum[i]
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos) throw InvalidParameter(name, item, allowed);
        const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
        char *ea = nullptr, *eb = nullptr;
        const double kl = std::strtod(a.c_str(), &ea), mu = std::strtod(b.c_str(), &eb);
        if (a.empty() || b.empty() || *ea != '\0' || *eb != '\0' || !std::isfinite(kl) || !std::isfinite(mu))
            throw InvalidParameter(name, item, allowed);
        if (!(kl >= 0)) throw InvalidParameter(name + " KL", item, allowed);
        if (!(mu > 0)) throw InvalidParameter(name + " MU", item, allowed);
        out.push_back({kl, mu});
        if (out.size() > static_cast<std::size_t>(max_spectrum_terms)) throw InvalidParameter(option, "(" + std::to_string(out.size()) + "+ terms)", allowed);
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return out;
}

void add_layer_options(CLI::App& sub, LayerParameters& p) {
    sub.add_option("--kappa", p.kappa, "kappa = 3 - 4 nu, in [1, 3]")->capture_default_str();
    sub.add_option("--eps", p.eps, "eps = h/a > 0 (relative layer thickness)")->capture_default_str();
    CLI::Option* mu = sub.add_option("--mu", p.mu, "mu = lambda V / a > 0 (relative wake length)")->capture_default_str();
    CLI::Option* kl = sub.add_option("--kl", p.kl, "kl = k lambda >= 0 (viscous weight)")->capture_default_str();
    sub.add_option_function<std::string>(
           "--spectrum",
           [&p](const std::string& text) {
               try {
                   p.spectrum = parse_spectrum(text, "--spectrum");
               } catch (const InvalidParameter& e) {
                   throw CLI::ValidationError("--spectrum", e.what());
               }
           },
           "a retardation spectrum KL:MU[,KL:MU...] (kl_i, mu_i = lambda_i V/a; at most " +
               std::to_string(max_spectrum_terms) + " terms) instead of --kl/--mu, e.g. 300:20,700:2000")
        ->excludes(mu)
        ->excludes(kl);
}

std::string spectrum_text(const LayerParameters& p) {
    std::string s;
    char b[64];
    for (const ViscousTerm& t : p.spectrum) {
        std::snprintf(b, sizeof b, "%s%.17g:%.17g", s.empty() ? "" : ",", t.kl, t.mu);
        s += b;
    }
    return s;
}

std::vector<double> parse_number_list(const std::string& text, const char* option) {
    std::vector<double> out;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        const std::size_t comma = text.find(',', pos);
        const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v))
            throw InvalidParameter(option, item, "a comma-separated list of finite numbers");
        out.push_back(v);
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return out;
}

namespace {

std::vector<double> parse_range(const std::string& text, const char* option) {
    const std::size_t c1 = text.find(':'), c2 = text.find(':', c1 + 1);
    const std::string allowed = "FIRST:LAST:COUNT with finite numbers and an integer COUNT in [1, 10000000]";
    if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos) throw InvalidParameter(option, text, allowed);
    if (text.substr(0, c2).find(',') != std::string::npos) throw InvalidParameter(option, text, allowed);
    const std::vector<double> ends = parse_number_list(text.substr(0, c1) + "," + text.substr(c1 + 1, c2 - c1 - 1), option);
    char* end = nullptr;
    const std::string count_text = text.substr(c2 + 1);
    const long count = std::strtol(count_text.c_str(), &end, 10);
    if (count_text.empty() || *end != '\0' || count < 1 || count > 10000000) throw InvalidParameter(option, text, allowed);
    std::vector<double> out(count);
    for (long i = 0; i < count; ++i)
        out[i] = count == 1 ? ends[0] : i == count - 1 ? ends[1] : ends[0] * (1 - double(i) / (count - 1)) + ends[1] * (double(i) / (count - 1));
    return out;
}

std::vector<double> read_points(const std::string& path, const char* option) {
    constexpr std::size_t limit = 64u << 20;
    std::string text = read_file_prefix(path, limit, option, "@" + path);
    if (text.size() > limit) throw InvalidParameter(option, "@" + path, "a file of at most 64 MiB");
    for (char& c : text)
        if (c == ' ' || c == '\n' || c == '\t' || c == '\r') c = ',';
    std::string joined;  // runs of separators count as one
    for (char c : text)
        if (!(c == ',' && (joined.empty() || joined.back() == ','))) joined += c;
    if (!joined.empty() && joined.back() == ',') joined.pop_back();
    return parse_number_list(joined, option);
}

}  // namespace

std::vector<double> parse_points(const std::string& text, const char* option) {
    if (!text.empty() && text[0] == '@') return read_points(text.substr(1), option);
    if (text.find(':') != std::string::npos) return parse_range(text, option);
    return parse_number_list(text, option);
}

void add_punch_options(CLI::App& sub, PunchArgs& a, const std::string& x_default) {
    a.x = x_default;
    add_layer_options(sub, a.p);
    add_integer(sub, "--n", a.n, 2, largest_n, "collocation points / modes N");
    sub.add_option("--tol", a.tol, "target relative error: double N from --n until the estimate is below it (N <= --max-n); "
                                   "exit code 4 when it is not reached");
    add_integer(sub, "--max-n", a.max_n, 4, largest_n, "the largest N that --tol may use");
    sub.add_option("--variant", a.variant, "spectral (singular part exact) or paper (as written)")->capture_default_str();
    sub.add_option("--nodes", a.nodes,
                   "spectral variant: auto, chebyshev or sine-mapped (x = sin(pi c/2), edge-clustered); auto chooses per "
                   "case (sine-mapped for the edge layer of large kl/mu and, for the parabolic punch, for mu < 1); the "
                   "output's scheme field names the choice")
        ->capture_default_str();
    sub.add_option("--x", a.x, "comma-separated x in [-1, 1] for the pressure profile")->capture_default_str();
    sub.add_option("--format", a.format, "json, csv or table")->capture_default_str();
}

void warn_unresolved(const std::string& what, double error_estimate, int n) {
    if (std::isnan(error_estimate)) {
        std::fprintf(stderr, "punchkit: warning: %s: no error estimate at n = %d (it needs n >= 4): the result is unverified\n",
                     what.c_str(), n);
        return;
    }
    if (std::isinf(error_estimate)) {  // the scheme itself cannot vouch for any digit (e.g. forced nodes)
        std::fprintf(stderr,
                     "punchkit: warning: %s: no error bound at n = %d: the scheme does not resolve this case (e.g. "
                     "forced Chebyshev nodes with mu < 1/32 below n ~ 64/mu); the result is unverified (try --nodes auto "
                     "or a larger --n)\n",
                     what.c_str(), n);
        return;
    }
    if (!(error_estimate <= resolved_threshold))
        std::fprintf(stderr,
                     "punchkit: warning: %s: error estimate %.2g at n = %d (about %.0f correct digits): the case is not "
                     "resolved; increase --n (kernel structure on the scale mu or eps, or the edge layer of width ~mu/kl)\n",
                     what.c_str(), error_estimate, n, std::max(0.0, -std::log10(error_estimate)));
}

std::string tolerance_shortfall(int last_n_tried, int max_n) {
    if (2 * last_n_tried > max_n) return " (--max-n " + std::to_string(max_n) + " reached)";
    return " (the estimate reached its rounding floor or stopped falling with n: more n does not help)";
}

void PunchArgs::check() {
    require_solvable(p);
    parse_format(format);
    v = parse_variant(variant);
    nd = parse_nodes(nodes);
    if (nd == Nodes::sine_mapped && v != Variant::spectral) throw InvalidParameter("nodes", nodes, "auto or chebyshev with --variant paper");
    xs = parse_number_list(x, "x");
    for (double xv : xs) require_in_range("x", xv, -1.0, 1.0);
    require_in_range("n", n, 2, largest_n);
    if (tol != 0) require_in_range("tol", tol, 1e-15, 1.0);
    if (max_n < n) throw InvalidParameter("max-n", max_n, ">= --n (" + std::to_string(n) + ")");
}

std::function<void(int, double)> PunchArgs::progress() const {
    if (!(tol > 0)) return {};
    last_n_tried = 0;
    return [this, tty = isatty(STDERR_FILENO) != 0](int n_now, double estimate) {
        last_n_tried = std::max(last_n_tried, n_now);
        if (!tty) return;
        if (std::isnan(estimate)) std::fprintf(stderr, "punchkit: --tol: n = %d, no solution\n", n_now);
        else std::fprintf(stderr, "punchkit: --tol: n = %d, error estimate %.2g\n", n_now, estimate);
    };
}

bool PunchArgs::report(Output& out, int n_used, double tol_error, double error_estimate) {
    n = n_used;
    const bool tol_met = !(tol > 0) || tol_error <= tol;
    if (!tol_met) {
        std::fprintf(stderr, "punchkit: warning: --tol %g not reached (estimate %.2g at n = %d)%s\n", tol, tol_error, n,
                     tolerance_shortfall(std::max(n, last_n_tried), max_n).c_str());
        out.exit_code = 4;
    }
    warn_unresolved(p.describe(), error_estimate, n);
    return tol_met && error_estimate <= resolved_threshold;
}

void PunchArgs::describe(Output& out) const {
    const LayerParameters q = p.spectrum.empty() ? p : p.normalized_fields();
    out.set("kappa", p.kappa);
    out.set("eps", p.eps);
    out.set("mu", q.mu);  // with a spectrum: the dominant term's (largest kl_i/mu_i)
    out.set("kl", q.kl);
    if (!p.spectrum.empty()) out.set("spectrum", spectrum_text(p));
    out.set("n", static_cast<long>(n));  // the commands overwrite it with the n actually used
    out.set("variant", std::string(to_string(v)));
}

int run_cli(int argc, const char* const* argv, const OutputSink& sink, std::string& err, bool dry_run) {
    CLI::App app{"punchkit: rigid punches moving over a viscoelastic layer (spectral methods)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("punchkit ") + version);
    Command cmd;
    cmd.sink = sink;
    add_kernel_command(app, cmd);
    add_reproduce_command(app, cmd);
    add_rectangular_command(app, cmd);
    add_parabolic_command(app, cmd);
    add_bench_report_command(app, cmd);
    add_solve_command(app, cmd);
    add_sweep_command(app, cmd);
    for (CLI::App* sub : app.get_subcommands({}))
        for (CLI::Option* o : sub->get_options())
            if (o->get_type_name() == "FLOAT") o->check(finite_number_text);
    std::string early;  // --help or --version text, written outside the handlers below
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        early = app.help();
    } catch (const CLI::CallForVersion& e) {
        early = std::string(e.what()) + "\n";
    } catch (const CLI::CallForAllHelp&) {
        early = app.help("", CLI::AppFormatMode::All);
    } catch (const CLI::ParseError& e) {
        err = printable_utf8(std::string("punchkit: ") + e.what(), 1000) + "\n";
        return 2;
    }
    if (!early.empty()) {
        try {
            sink(early);
            return 0;
        } catch (const IoError& e) {
            err = std::string("punchkit: ") + e.what() + "\n";
            return 1;
        }
    }
    try {
        if (!cmd.action) throw InvalidParameter("command", "(none)", "one of the subcommands");
        Output result = cmd.action(dry_run);
        const Format f = cmd.report ? Format::json : parse_format(cmd.format, cmd.jsonl);  // reports: text
        if (f == Format::json) result.scalars.insert(result.scalars.begin(), {"version", std::string(version)});
        if (!dry_run) write_output(result, f, sink);
        return result.exit_code;
    } catch (const InvalidParameter& e) {
        err = printable_utf8(std::string("punchkit: ") + e.what(), 2000) + "\n";
        return 2;
    } catch (const NumericalFailure& e) {
        err = printable_utf8(std::string("punchkit: numerical failure: ") + e.what(), 2000) + "\n";
        return 3;
    } catch (const IoError& e) {
        err = printable_utf8(std::string("punchkit: ") + e.what(), 2000) + "\n";
        return 1;
    } catch (const std::exception& e) {
        err = printable_utf8(std::string("punchkit: error: ") + e.what(), 2000) + "\n";
        return 1;
    }
}

int run_cli(int argc, const char* const* argv, std::string& out, std::string& err, bool dry_run) {
    return run_cli(argc, argv, [&out](std::string_view s) { out.append(s); }, err, dry_run);
}

}  // namespace punchkit::app
