#pragma once
// Subcommands of the punchkit program. Each registers its options on the CLI11 app and sets
// `action` to a function that computes an Output (rendered and printed by main only on success,
// so that nothing reaches stdout when an input is rejected).
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "output.hpp"
#include "punchkit/schemes.hpp"
#include "punchkit/parameters.hpp"

namespace punchkit::app {

struct Command {
    /// Validates the inputs, then (unless dry_run) computes.
    std::function<Output(bool dry_run)> action;
    std::string format = "json";  ///< set by the chosen subcommand's callback (validated by parse_format)
    bool jsonl = false;           ///< the subcommand also accepts --format jsonl (sweep)
    bool report = false;          ///< the subcommand prints a text report (reproduce, bench-report): no --format
    OutputSink sink;              ///< standard output, for commands that stream their rows (sweep)
};

/// --kappa --eps --mu --kl on a subcommand (defaults: the paper's example, eps = 0.25, mu = 600).
void add_layer_options(CLI::App& sub, LayerParameters& p);  // --kappa --eps --mu --kl --spectrum
/// "KL:MU[,KL:MU...]" (option names the option in errors: "--spectrum term 2"). Throws InvalidParameter.
std::vector<ViscousTerm> parse_spectrum(const std::string& text, const char* option);
/// The spectrum as KL:MU,... (empty without one).
std::string spectrum_text(const LayerParameters& p);
/// Adds an int option whose text must be an integer in [lo, hi] (the error quotes the text and the range).
CLI::Option* add_integer(CLI::App& sub, const std::string& name, int& target, int lo, int hi, const std::string& help);
/// Warns on stderr (naming `what`) when an error estimate is missing or above resolved_threshold.
void warn_unresolved(const std::string& what, double error_estimate, int n);
/// Why --tol stopped short of its tolerance, from the last n it tried: --max-n, or an estimate that reached its floor or
/// stopped falling (more n does not help).
std::string tolerance_shortfall(int last_n_tried, int max_n);
/// Parses "a,b,c" into finite doubles; the error names the option.
std::vector<double> parse_number_list(const std::string& text, const char* option);
/// A list of points: "a,b,c", a range "first:last:count" (count in [1, 1e7], evenly spaced, both ends
/// included), or "@FILE" (numbers separated by commas or white space, at most 64 MiB).
std::vector<double> parse_points(const std::string& text, const char* option);

/// The options shared by the punch commands (rectangular, parabolic).
struct PunchArgs {
    LayerParameters p;
    int n = 64;
    double tol = 0;  ///< > 0: double n from --n until the estimate is below tol (at most max_n)
    int max_n = largest_n;
    std::string variant = "spectral";
    std::string nodes = "auto";
    std::string x;
    std::string format = "json";
    // after check():
    Variant v = Variant::spectral;
    Nodes nd = Nodes::automatic;
    std::vector<double> xs;
    /// Validates every input (names the parameter on error) and parses variant and x.
    void check();
    /// The scalars every punch command prints first: kappa, eps, mu, kl, n, variant.
    void describe(Output& out) const;
    /// Records the n a solve used, returns whether the result is resolved, warns on stderr when --tol was not reached
    /// (tol_error: the error --tol is judged by; then out.exit_code = 4) or the estimate is above
    /// resolved_threshold.
    bool report(Output& out, int n_used, double tol_error, double error_estimate);
    /// With --tol: records each n tried (last_n_tried, for the warning's reason) and, on a terminal, prints a line.
    std::function<void(int, double)> progress() const;
    mutable int last_n_tried = 0;
};
void add_punch_options(CLI::App& sub, PunchArgs& a, const std::string& x_default);

void add_kernel_command(CLI::App& app, Command& cmd);
void add_reproduce_command(CLI::App& app, Command& cmd);
void add_rectangular_command(CLI::App& app, Command& cmd);
void add_parabolic_command(CLI::App& app, Command& cmd);
void add_bench_report_command(CLI::App& app, Command& cmd);
void add_solve_command(CLI::App& app, Command& cmd);
void add_sweep_command(CLI::App& app, Command& cmd);

}  // namespace punchkit::app
