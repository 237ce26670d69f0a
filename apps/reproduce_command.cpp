// punchkit reproduce: the paper's example (kappa = 1.8, kl = 1000, eps = 0.25 and 8, mu = 600, 800, 1000).
#include <cstdio>

#include "commands.hpp"
#include "punchkit/kernel_table.hpp"

namespace punchkit::app {

void add_reproduce_command(CLI::App& app, Command& cmd) {
    auto out_dir = std::make_shared<std::string>("reproduce");
    CLI::App* sub = app.add_subcommand("reproduce", "Reproduce the paper's example (section 5)");
    sub->add_option("--out", *out_dir, "output directory")->capture_default_str();
    sub->callback([&cmd] {
        cmd.format = "table";
        cmd.action = [] {
            Output out;
            out.set("case", std::string("paper section 5: kappa=1.8, kl=1000, mu=600"));
            out.columns = {"eps", "w", "F", "G"};
            for (double eps : {0.25, 8.0}) {
                const KernelTable k({1.8, eps, 600, 1000});
                for (double w : {-2.0, -1.0, -0.5, 0.01, 0.5, 1.0, 2.0}) out.rows.push_back({eps, w, k.F(w), k.G(w)});
            }
            return out;
        };
    });
}

}  // namespace punchkit::app
