#include "punchkit/parameters.hpp"

#include <cstdio>

#include "punchkit/errors.hpp"

namespace punchkit {

void LayerParameters::validate() const {
    require_in_range("kappa", kappa, 1.0, 3.0);
    require_positive("eps", eps);
    require_positive("mu", mu);
    require_nonnegative("kl", kl);
    // Beyond these the kernel's magnitudes (kl K2, kl/mu) leave the range where the solvers' sums
    // stay finite; physical layers have kl = lambda/beta - 1 of order 1e3-1e6.
    require_in_range("kl", kl, 0.0, 1e12);
    require_in_range("eps", eps, 1e-300, 1e12);
    require_in_range("mu", mu, 1e-300, 1e15);
}

std::string LayerParameters::describe() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "kappa=%.6g eps=%.6g mu=%.6g kl=%.6g", kappa, eps, mu, kl);
    return buf;
}

}  // namespace punchkit
