// The punchkit command line as a function (the program's main and the fuzz target call it).
// Exit codes: 0 success, 2 invalid input (message on stderr, nothing on stdout), 3 numerical
// failure, 1 any other error.
#include "cli.hpp"

#include <cmath>
#include <cstdio>

#include "commands.hpp"
#include "punchkit/errors.hpp"

namespace punchkit::app {

void add_layer_options(CLI::App& sub, LayerParameters& p) {
    sub.add_option("--kappa", p.kappa, "kappa = 3 - 4 nu, in [1, 3]")->capture_default_str();
    sub.add_option("--eps", p.eps, "eps = h/a > 0 (relative layer thickness)")->capture_default_str();
    sub.add_option("--mu", p.mu, "mu = lambda V / a > 0 (relative wake length)")->capture_default_str();
    sub.add_option("--kl", p.kl, "kl = k lambda >= 0 (viscous weight)")->capture_default_str();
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

void add_punch_options(CLI::App& sub, PunchArgs& a, const std::string& x_default) {
    a.x = x_default;
    add_layer_options(sub, a.p);
    sub.add_option("--n", a.n, "collocation points / modes N (2..4096)")->capture_default_str();
    sub.add_option("--tol", a.tol, "target relative error: double N from --n until the estimate is below it (N <= 4096)");
    sub.add_option("--variant", a.variant, "spectral (singular part exact) or paper (as written)")->capture_default_str();
    sub.add_option("--nodes", a.nodes,
                   "spectral variant: auto, chebyshev or sine-mapped (x = sin(pi c/2), edge-clustered; auto uses it for "
                   "the flat punch from kl/mu >= 150)")
        ->capture_default_str();
    sub.add_option("--x", a.x, "comma-separated x in [-1, 1] for the pressure profile")->capture_default_str();
    sub.add_option("--format", a.format, "json, csv or table")->capture_default_str();
}

namespace {

// Warns on stderr when the error estimate says the requested N does not resolve the case.
void warn_if_unresolved(double error_estimate, int n) {
    if (std::isnan(error_estimate)) {
        std::fprintf(stderr, "punchkit: warning: no error estimate at n = %d (it needs n >= 4)\n", n);
        return;
    }
    if (!(error_estimate <= 1e-6))
        std::fprintf(stderr,
                     "punchkit: warning: error estimate %.2g at n = %d (about %.0f correct digits): the case is not "
                     "resolved; increase --n (kernel structure on the scale mu, or the edge layer of width ~mu/kl)\n",
                     error_estimate, n, std::max(0.0, -std::log10(error_estimate)));
}

}  // namespace

void PunchArgs::check() {
    p.validate();
    v = parse_variant(variant);
    nd = parse_nodes(nodes);
    if (nd == Nodes::sine_mapped && v != Variant::spectral) throw InvalidParameter("nodes", nodes, "auto or chebyshev with --variant paper");
    xs = parse_number_list(x, "x");
    for (double xv : xs) require_in_range("x", xv, -1.0, 1.0);
    require_in_range("n", n, 2, 4096);
    if (tol != 0) require_in_range("tol", tol, 1e-15, 1.0);
}

void PunchArgs::report_n(int n_used, double tol_error, double error_estimate) {
    n = n_used;
    if (tol > 0 && tol_error > tol) std::fprintf(stderr, "punchkit: warning: --tol %g not reached at n = %d\n", tol, n);
    warn_if_unresolved(error_estimate, n);
}

void PunchArgs::describe(Output& out) const {
    out.set("kappa", p.kappa);
    out.set("eps", p.eps);
    out.set("mu", p.mu);
    out.set("kl", p.kl);
    out.set("n", static_cast<long>(n));  // the commands overwrite it with the n actually used
    out.set("variant", std::string(to_string(v)));
}

}  // namespace punchkit::app

namespace punchkit::app {

int run_cli(int argc, const char* const* argv, std::string& out, std::string& err, bool dry_run) {
    CLI::App app{"punchkit: rigid punches moving over a viscoelastic layer (spectral methods)"};
    app.require_subcommand(1);
    Command cmd;
    add_kernel_command(app, cmd);
    add_reproduce_command(app, cmd);
    add_rectangular_command(app, cmd);
    add_parabolic_command(app, cmd);
    add_bench_report_command(app, cmd);
    add_solve_command(app, cmd);
    add_sweep_command(app, cmd);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        out = app.help();
        return 0;
    } catch (const CLI::CallForAllHelp&) {
        out = app.help("", CLI::AppFormatMode::All);
        return 0;
    } catch (const CLI::ParseError& e) {
        err = std::string("punchkit: ") + e.what() + "\n";
        return 2;
    }
    try {
        const Format f = parse_format(cmd.format);
        if (!cmd.action) throw InvalidParameter("command", "(none)", "one of the subcommands");
        const Output result = cmd.action(dry_run);
        if (!dry_run) out = render(result, f);
        return 0;
    } catch (const InvalidParameter& e) {
        err = std::string("punchkit: ") + e.what() + "\n";
        return 2;
    } catch (const NumericalFailure& e) {
        err = std::string("punchkit: numerical failure: ") + e.what() + "\n";
        return 3;
    } catch (const std::exception& e) {
        err = std::string("punchkit: error: ") + e.what() + "\n";
        return 1;
    }
}

}  // namespace punchkit::app
