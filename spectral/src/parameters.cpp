#include "punchkit/parameters.hpp"

#include <cstdio>

#include "punchkit/errors.hpp"

namespace punchkit {

void LayerParameters::validate() const {
    require_in_range("kappa", kappa, 1.0, 3.0);
    require_positive("eps", eps);
    require_positive("mu", mu);
    require_nonnegative("kl", kl);
}

std::string LayerParameters::describe() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "kappa=%.6g eps=%.6g mu=%.6g kl=%.6g", kappa, eps, mu, kl);
    return buf;
}

}  // namespace punchkit
