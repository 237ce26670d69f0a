// Example: the paper's eps = 8, mu = 600 case through the installed library.
#include <cstdio>
#include <punchkit/punchkit.hpp>  // the whole public API (no third-party headers)

int main() {
    punchkit::KernelTable kernel({.kappa = 1.8, .eps = 8, .mu = 600, .kl = 1001});  // plan once
    auto s = punchkit::solve_parabolic_punch(kernel, {.n = 64});                     // solve many
    auto f = punchkit::solve_flat_punch(kernel, {.n = 64});
    std::printf("a=%.4f gamma=%.4f e=%.4f (x100, paper: 90.94 131.27 -16.89) est=%.1e\n", 100 * s.a, 100 * s.gamma,
                100 * s.e, s.error_estimate);
    std::printf("flat: P/(Theta a g)=%.6f e/a=%.6f min_Phi=%.4f\n", f.P_per_g, f.e_over_a, f.min_Phi);
    return (s.a > 0.909 && s.a < 0.910) ? 0 : 1;
}
