// punchkit solve: an engineer's case in SI units (flags or --config case.json). --V and --P take
// lists: one row per case (the friction-against-speed curve of a material), CSV with a header or a
// JSON array of cases, and --plot friction draws the friction coefficient against V.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "commands.hpp"
#include "material_file.hpp"
#include "files.hpp"
#include "json_writer.hpp"
#include "plot.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/physical_case.hpp"
#include "case_file.hpp"
#include "punchkit/version.hpp"

namespace punchkit::app {
namespace {

// On a terminal: the a search's steps on one overwritten stderr line.
PhysicalProgress progress_line() {
    if (!isatty(STDERR_FILENO)) return {};
    return [](const std::string& step) { std::fprintf(stderr, "\r\033[K%s", step.c_str()); };
}

struct Args {
    PhysicalCase c;
    double kl = -1;
    std::string material;  // --material FILE
    std::string config, variant = "spectral", nodes = "auto", contact = "full", format = "json", V, P, x, plot,
        out_dir = "solve";
    int points = 21;
    std::vector<std::pair<CLI::Option*, std::function<void()>>> overrides;
};

// The scalars of one solved case, in the order they are printed.
std::vector<std::pair<const char*, double>> case_fields(const PhysicalCase& c, const PhysicalSolution& s) {
    return {{"V", c.V},
            {"P", s.P},
            {"a", s.a},
            {"eps", s.eps},
            {"mu", s.mu},
            {"kl", s.kl},
            {"kappa", s.kappa},
            {"gamma", s.gamma},
            {"e", s.e},
            {"delta", s.delta},
            {"T", s.T},
            {"friction_coefficient", s.friction_coefficient},
            {"dissipation", s.dissipation},
            {"moment", s.moment},
            {"error_estimate", s.error_estimate}};
}

Output single_case(const PhysicalCase& c, const PhysicalSolution& s) {
    Output out;
    out.set("punch", s.punch);
    for (auto [k, v] : case_fields(c, s)) out.set(k, v);
    out.set("n", static_cast<long>(s.n));
    out.set("resolved", s.resolved() && s.tolerance_met);
    out.set("contact", s.contact);
    out.columns = {"x", "q"};
    for (std::size_t i = 0; i < s.x.size(); ++i) out.rows.push_back({s.x[i], s.q[i]});
    return out;
}

// Several cases: a CSV table with a header row, or a JSON array of case objects (no pressure profiles).
std::string case_table(const std::vector<PhysicalCase>& cases, const std::vector<std::optional<PhysicalSolution>>& sols,
                       const std::vector<std::string>& failures, Format f) {
    std::vector<std::string> names;
    for (auto [k, v] : case_fields(cases[0], PhysicalSolution{})) names.push_back(k);
    std::string text = f == Format::json ? "[" : "";
    if (f != Format::json) {
        for (const auto& n : names) text += n + (f == Format::csv ? "," : "\t");
        text += "n" + std::string(f == Format::csv ? "," : "\t") + "resolved\n";
    }
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const PhysicalSolution s = sols[i].value_or(PhysicalSolution{});
        std::vector<double> values;
        for (auto [k, v] : case_fields(cases[i], s)) values.push_back(sols[i] || std::string(k) == "V" ? v : std::nan(""));
        if (!sols[i]) values[1] = cases[i].punch == "parabolic" ? cases[i].P : std::nan("");
        const bool resolved = sols[i] && s.resolved() && s.tolerance_met;
        if (f == Format::json) {
            JsonWriter j;
            j.begin_object().string("version", version).string("punch", cases[i].punch);
            for (std::size_t k = 0; k < names.size(); ++k) j.number(names[k].c_str(), values[k]);
            j.integer("n", s.n).boolean("resolved", resolved);
            if (!failures[i].empty()) j.string("failure", printable_utf8(failures[i], 2000));
            j.end_object();
            text += (i ? "," : "") + j.str();
        } else {
            for (double v : values) text += format_number(v) + (f == Format::csv ? "," : "\t");
            text += std::to_string(s.n) + (f == Format::csv ? "," : "\t") + (resolved ? "true\n" : "false\n");
        }
    }
    return f == Format::json ? text + "]\n" : text;
}

// The friction coefficient against V (log axis), one curve (one data file) per P.
void plot_friction(OutputDir& dir, const std::vector<PhysicalCase>& cases, const std::vector<std::optional<PhysicalSolution>>& sols) {
    PlotSpec spec;
    spec.title = "Rolling friction of the parabolic punch against speed (R = " + format_number(cases[0].R) +
                 " m, h = " + format_number(cases[0].h) + " m)";
    spec.xlabel = "speed V [m/s]";
    spec.ylabel = "friction coefficient T/P  (punch moving toward -x)";
    spec.logx = true;
    std::vector<double> loads;
    for (const auto& c : cases)
        if (loads.empty() || loads.back() != c.P) loads.push_back(c.P);  // cases run P outer, V inner
    for (std::size_t k = 0; k < loads.size(); ++k) {
        std::string csv = "V,friction_coefficient,resolved\n";
        for (std::size_t i = 0; i < cases.size(); ++i)
            if (sols[i] && cases[i].P == loads[k])
                csv += format_number(cases[i].V) + "," + format_number(sols[i]->friction_coefficient) + "," +
                       (sols[i]->resolved() ? "1" : "0") + "\n";
        const std::string file = loads.size() == 1 ? "solve_friction.csv" : "solve_friction_P" + std::to_string(k + 1) + ".csv";
        dir.write(file, csv);
        spec.curves.push_back({"P = " + format_number(loads[k]) + " N/m", 2, file});
    }
    if (!render_plot(spec, dir, "solve_friction"))
        std::fprintf(stderr, "punchkit: gnuplot not found: data in %s (cd there and run 'gnuplot solve_friction.gp')\n",
                     printable_utf8(dir.path()).c_str());
}

// The case with flags applied over the config file (flags override the file).
PhysicalCase assemble_case(Args& a, bool kl_given, bool punch_given, bool n_given, bool variant_given) {
    PhysicalCase c = a.c;
    if (!a.config.empty()) {
        PhysicalCase from = physical_case_from_json(read_file_prefix(a.config, max_config_bytes, "config", a.config));
        if (punch_given) from.punch = c.punch;
        if (n_given) from.n = c.n;
        if (variant_given) from.variant = parse_variant(a.variant);
        c = from;
    } else {
        c.variant = parse_variant(a.variant);
    }
    PhysicalCase flags = c;  // flags are copied into a fresh case here, not into a.c
    std::swap(a.c, flags);
    for (auto& [opt, apply] : a.overrides)
        if (opt->count() > 0) apply();
    std::swap(a.c, flags);
    c = flags;
    if (kl_given) c.kl = a.kl;
    c.tol = a.c.tol, c.max_n = a.c.max_n;
    c.nodes = parse_nodes(a.nodes);
    if (a.contact != "full" && a.contact != "unilateral") throw InvalidParameter("contact", a.contact, "full or unilateral");
    c.unilateral = a.contact == "unilateral";
    if (!a.x.empty()) c.x_over_a = parse_number_list(a.x, "x");
    if (!a.material.empty()) c.material = material_from_text(read_file_prefix(a.material, max_config_bytes, "material", a.material), a.material);
    return c;
}

// One case per value of the --V and --P lists (P outer, V inner).
std::vector<PhysicalCase> expand(const PhysicalCase& c, const Args& a) {
    const std::vector<double> Vs = a.V.empty() ? std::vector<double>{c.V} : parse_number_list(a.V, "V");
    const std::vector<double> Ps = a.P.empty() ? std::vector<double>{c.P} : parse_number_list(a.P, "P");
    if (Vs.size() * Ps.size() > 10000) throw InvalidParameter("V", static_cast<double>(Vs.size() * Ps.size()), "at most 10000 cases (V x P values)");
    std::vector<PhysicalCase> cases;
    for (double P : Ps)
        for (double V : Vs) {
            PhysicalCase k = c;
            k.P = P, k.V = V;
            k.validate();
            cases.push_back(k);
        }
    return cases;
}

Output run_solve(Args& a, bool kl_given, bool punch_given, bool n_given, bool variant_given, bool dry_run) {
    const Format f = parse_format(a.format);
    const PhysicalCase c = assemble_case(a, kl_given, punch_given, n_given, variant_given);
    const std::vector<PhysicalCase> cases = expand(c, a);
    if (!a.plot.empty() && (a.plot != "friction" || c.punch != "parabolic"))
        throw InvalidParameter("plot", a.plot, "friction (the parabolic punch's friction coefficient against V)");
    if (dry_run) return Output{};
    std::optional<OutputDir> dir;  // checked before anything is solved
    if (!a.plot.empty()) dir.emplace(a.out_dir, "out");
    const bool tty = isatty(STDERR_FILENO);
    std::vector<std::optional<PhysicalSolution>> sols(cases.size());
    std::vector<std::string> failures(cases.size());
    int failed = 0;
    bool tol_met = true;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        std::string failure;  // a list goes on past a failed case; a single case reports it as it is
        try {
            sols[i] = solve_physical_case(cases[i], a.points, progress_line());
        } catch (const NumericalFailure& e) {
            if (cases.size() == 1) throw;
            failure = e.what();
        } catch (const InvalidParameter& e) {
            if (cases.size() == 1) throw;
            failure = e.what();
        }
        if (tty) std::fputs("\r\033[K", stderr);  // the progress line
        if (!failure.empty()) {
            std::fprintf(stderr, "punchkit: solve: V = %g, P = %g: %s\n", cases[i].V, cases[i].P, printable_utf8(failure, 2000).c_str());
            failures[i] = failure;
            ++failed;
            continue;
        }
        const PhysicalSolution& s = *sols[i];
        char what[96];
        std::snprintf(what, sizeof what, "solve (V = %g m/s, P = %g N/m)", cases[i].V, s.P);
        if (!s.tolerance_met) std::fprintf(stderr, "punchkit: warning: %s: --tol %g not reached (n = %d)%s\n", what, c.tol, s.n,
                                            // the doubling may return an earlier n than its last: only --max-n is sure
                                            2 * s.n > c.max_n ? tolerance_shortfall(s.n, c.max_n).c_str() : "");
        tol_met = tol_met && s.tolerance_met;
        warn_unresolved(what, s.error_estimate, s.n);
    }
    if (dir) plot_friction(*dir, cases, sols);
    Output out = cases.size() == 1 ? single_case(cases[0], *sols[0]) : Output{};
    if (cases.size() > 1) out.text = case_table(cases, sols, failures, f);
    if (failed) std::fprintf(stderr, "punchkit: solve: %d of %zu cases failed (null in their rows): exit code 3\n", failed, cases.size());
    out.exit_code = failed ? 3 : tol_met ? 0 : 4;
    return out;
}

}  // namespace

void add_solve_command(CLI::App& app, Command& cmd) {
    auto args = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("solve", "A case in physical units (SI): solves for a (parabolic) or P (rectangular)");
    PhysicalCase& c = args->c;
    sub->add_option("--config", args->config, "JSON file with the case (flags given too override it)");
    // Each flag is applied after the config file, so that it overrides it.
    auto number = [&](const char* name, double& field, const char* help) {
        auto value = std::make_shared<double>(0.0);
        CLI::Option* o = sub->add_option(name, *value, help);
        args->overrides.push_back({o, [value, &field] { field = *value; }});
    };
    // --V and --P: a value or a comma-separated list (one case per value)
    auto list = [&](const char* name, std::string& text, double& field, const char* help) {
        CLI::Option* o = sub->add_option(name, text, help);
        args->overrides.push_back({o, [&text, &field, name] { field = parse_number_list(text, name + 2).front(); }});
    };
    sub->add_option("--punch", c.punch, "parabolic or rectangular")->capture_default_str();
    list("--P", args->P, c.P, "force per unit length [N/m] (parabolic), or a comma-separated list");
    number("--R", c.R, "radius of curvature [m] (parabolic)");
    number("--a", c.a, "half-width of the base [m] (rectangular)");
    number("--delta", c.delta, "indentation [m] (rectangular)");
    number("--h", c.h, "layer thickness [m]");
    list("--V", args->V, c.V, "speed [m/s], or a comma-separated list (one row per speed)");
    number("--lambda", c.lambda, "relaxation constant lambda [s]");
    number("--beta", c.beta, "relaxation constant beta [s]");
    CLI::Option* kl = sub->add_option("--kl", args->kl, "k lambda directly (default lambda/beta - 1)");
    number("--G", c.G, "instantaneous shear modulus G_f [Pa]");
    number("--nu", c.nu, "Poisson's ratio in [0, 0.5]");
    CLI::Option* material =
        sub->add_option("--material", args->material,
                        "a material with a retardation spectrum, JSON ({\"nu\", \"G_f\", \"creep\": [{\"kl\", \"lambda\"}]} or "
                        "{\"nu\", \"relaxation\": {\"G_inf\", \"terms\": [{\"G\", \"tau\"}]}}) or CSV; replaces "
                        "--lambda, --beta, --kl, --G, --nu (at most " + std::to_string(max_spectrum_terms) + " terms)");
    material->excludes(kl);
    for (const char* o : {"--lambda", "--beta", "--G", "--nu"}) material->excludes(sub->get_option(o));
    add_integer(*sub, "--n", c.n, 2, largest_n, "modes / collocation points");
    sub->add_option("--tol", c.tol, "target relative error: double n until the estimate is below it; exit code 4 if not");
    add_integer(*sub, "--max-n", c.max_n, 4, largest_n, "the largest n that --tol may use");
    sub->add_option("--variant", args->variant, "spectral or paper")->capture_default_str();
    sub->add_option("--nodes", args->nodes, "auto, chebyshev or sine-mapped (spectral variant)")->capture_default_str();
    sub->add_option("--contact", args->contact, "rectangular: full (linear) or unilateral (unknown contact zone)")
        ->capture_default_str();
    sub->add_option("--x", args->x, "comma-separated x/a in [-1, 1] for the pressure profile (default: --points uniform)");
    add_integer(*sub, "--points", args->points, 2, 100000, "pressure samples");
    sub->add_option("--plot", args->plot, "friction: draw the friction coefficient against V (a --V list) into --out");
    sub->add_option("--out", args->out_dir, "directory for --plot")->capture_default_str();
    sub->add_option("--format", args->format, "json, csv or table")->capture_default_str();
    sub->callback([args, sub, &cmd] {
        cmd.format = args->format;
        const bool kl_given = sub->count("--kl") > 0, punch_given = sub->count("--punch") > 0;
        const bool n_given = sub->count("--n") > 0, variant_given = sub->count("--variant") > 0;
        cmd.action = [args, kl_given, punch_given, n_given, variant_given](bool dry_run) {
            return run_solve(*args, kl_given, punch_given, n_given, variant_given, dry_run);
        };
    });
}

}  // namespace punchkit::app
