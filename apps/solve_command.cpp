// punchkit solve: an engineer's case in SI units (flags or --config case.json).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/physical_case.hpp"

namespace punchkit::app {
namespace {

// The case file's text, at most max_config_bytes (+1, so that a larger file is reported as such).
std::string read_config(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InvalidParameter("config", path, std::string("a readable file (") + std::strerror(errno) + ")");
    std::string text(max_config_bytes + 1, '\0');
    const std::size_t got = std::fread(text.data(), 1, text.size(), f);
    const bool bad = std::ferror(f);
    std::fclose(f);
    if (bad) throw InvalidParameter("config", path, "a readable file (reading failed; a directory?)");
    text.resize(got);
    return text;
}

// On a terminal: the a search's steps on one overwritten stderr line.
PhysicalProgress progress_line() {
    if (!isatty(STDERR_FILENO)) return {};
    return [](const std::string& step) { std::fprintf(stderr, "\r\033[K%s", step.c_str()); };
}

}  // namespace

void add_solve_command(CLI::App& app, Command& cmd) {
    struct Args {
        PhysicalCase c;
        double kl = -1;
        std::string config, variant = "spectral", format = "json";
        int points = 21;
        std::vector<std::pair<CLI::Option*, std::function<void()>>> overrides;
    };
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
    sub->add_option("--punch", c.punch, "parabolic or rectangular")->capture_default_str();
    number("--P", c.P, "force per unit length [N/m] (parabolic)");
    number("--R", c.R, "radius of curvature [m] (parabolic)");
    number("--a", c.a, "half-width of the base [m] (rectangular)");
    number("--delta", c.delta, "indentation [m] (rectangular)");
    number("--h", c.h, "layer thickness [m]");
    number("--V", c.V, "speed [m/s]");
    number("--lambda", c.lambda, "relaxation constant lambda [s]");
    number("--beta", c.beta, "relaxation constant beta [s]");
    sub->add_option("--kl", args->kl, "k lambda directly (default lambda/beta - 1)");
    number("--G", c.G, "instantaneous shear modulus G_f [Pa]");
    number("--nu", c.nu, "Poisson's ratio in [0, 0.5]");
    add_integer(*sub, "--n", c.n, 2, 4096, "modes / collocation points");
    sub->add_option("--variant", args->variant, "spectral or paper")->capture_default_str();
    add_integer(*sub, "--points", args->points, 2, 100000, "pressure samples");
    sub->add_option("--format", args->format, "json, csv or table")->capture_default_str();
    sub->callback([args, sub, &cmd] {
        cmd.format = args->format;
        const bool kl_given = sub->count("--kl") > 0, punch_given = sub->count("--punch") > 0;
        const bool n_given = sub->count("--n") > 0, variant_given = sub->count("--variant") > 0;
        cmd.action = [args, kl_given, punch_given, n_given, variant_given](bool dry_run) {
            PhysicalCase c = args->c;
            parse_format(args->format);
            if (!args->config.empty()) {
                PhysicalCase from = physical_case_from_json(read_config(args->config));
                if (punch_given) from.punch = c.punch;
                if (n_given) from.n = c.n;
                if (variant_given) from.variant = parse_variant(args->variant);
                c = from;
            } else {
                c.variant = parse_variant(args->variant);
            }
            // flags override the file (they are copied into a fresh case here, not into args->c)
            PhysicalCase flags = c;
            std::swap(args->c, flags);
            for (auto& [opt, apply] : args->overrides)
                if (opt->count() > 0) apply();
            std::swap(args->c, flags);
            c = flags;
            if (kl_given) c.kl = args->kl;
            c.validate();
            if (dry_run) return Output{};
            const PhysicalSolution s = solve_physical_case(c, args->points, progress_line());
            if (isatty(STDERR_FILENO)) std::fputs("\r\033[K", stderr);
            warn_unresolved("solve", s.error_estimate, c.n);
            Output out;
            out.set("punch", s.punch);
            for (auto [k, v] : {std::pair<const char*, double>{"a", s.a}, {"eps", s.eps}, {"mu", s.mu}, {"kl", s.kl},
                                {"kappa", s.kappa}, {"gamma", s.gamma}, {"e", s.e}, {"delta", s.delta}, {"P", s.P},
                                {"error_estimate", s.error_estimate}})
                out.set(k, v);
            out.set("resolved", s.error_estimate <= resolved_threshold);
            out.columns = {"x", "q"};
            for (std::size_t i = 0; i < s.x.size(); ++i) out.rows.push_back({s.x[i], s.q[i]});
            return out;
        };
    });
}

}  // namespace punchkit::app
