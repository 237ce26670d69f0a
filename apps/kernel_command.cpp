// punchkit kernel: the layer kernel's functions at given w, by the fast or the reference path.
#include <algorithm>
#include <iterator>
#include <memory>

#include "commands.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/reference_kernel.hpp"

namespace punchkit::app {

void add_kernel_command(CLI::App& app, Command& cmd) {
    struct Args {
        LayerParameters p;
        std::string w = "-2,-0.5,0.01,1";
        std::string method = "fast";
        std::string format = "json";
    };
    auto args = std::make_shared<Args>();
    CLI::App* sub = app.add_subcommand("kernel", "Evaluate F1..F4, K2, F, dF/dw, G (eqs 2.2-2.5, section 4)");
    add_layer_options(*sub, args->p);
    sub->add_option("--w", args->w,
                    "w = xi - x in [-2, 2]: a comma-separated list, a range FIRST:LAST:COUNT (e.g. -2:2:100001), or @FILE "
                    "(numbers separated by commas or white space; @/dev/stdin reads standard input)")
        ->capture_default_str();
    sub->add_option("--method", args->method, "fast (FFT tables) or reference (GSL quadrature)")->capture_default_str();
    sub->add_option("--format", args->format, "json, csv or table")->capture_default_str();
    sub->callback([args, &cmd] {
        cmd.format = args->format;
        cmd.action = [args](bool dry_run) {
            const LayerParameters& p = args->p;
            p.validate();
            parse_format(args->format);
            if (args->method != "fast" && args->method != "reference")
                throw InvalidParameter("method", args->method, "fast or reference");
            const std::vector<double> ws = parse_points(args->w, "w");
            for (double w : ws) require_in_range("w", w, -2.0, 2.0);
            if (dry_run) return Output{};
            Output out;
            out.set("kappa", p.kappa);
            out.set("eps", p.eps);
            const LayerParameters q = p.spectrum.empty() ? p : p.normalized_fields();
            out.set("mu", q.mu);  // with a spectrum: the dominant term's; F2, F3, F4, K2 are kl-weighted means
            out.set("kl", q.kl);
            if (!p.spectrum.empty()) out.set("spectrum", spectrum_text(p));
            out.set("method", args->method);
            out.columns = {"w", "F1", "F2", "F3", "F4", "K2", "F", "dFdw", "G"};
            auto fill = [](const KernelValues& v, double* row) {
                const double values[] = {v.w, v.F1, v.F2, v.F3, v.F4, v.K2, v.F, v.dFdw, v.G};
                std::copy(std::begin(values), std::end(values), row);
            };
            if (args->method == "fast") {  // evaluated as the rows are printed (w is checked: nothing throws)
                auto table = std::make_shared<const KernelTable>(p);
                out.generated_rows = ws.size();
                out.row = [table, ws, fill](std::size_t i, double* row) { fill(table->all(ws[i]), row); };
            } else {  // all evaluated here: a quadrature failure prints nothing
                const ReferenceKernel ref(p);
                for (double w : ws) fill(ref.values(w), out.rows.emplace_back(out.columns.size()).data());
            }
            return out;
        };
    });
}

}  // namespace punchkit::app
