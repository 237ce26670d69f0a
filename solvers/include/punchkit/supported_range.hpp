#pragma once
/// \file supported_range.hpp
/// Where the solvers are supported. Below min_viscous_mu (with kl > 0) the wake is shorter than 1% of
/// the contact: the windowed split needs fine grids of size ~1/mu (7 s per solve at mu = 1e-4, n = 64,
/// measured) and converges algebraically, while the layer responds within O(mu) like the relaxed elastic
/// layer (modulus Theta_f/(1 + kl), paper section 2): the solvers refuse rather than run for minutes.
#include "punchkit/errors.hpp"
#include "punchkit/parameters.hpp"

#include <string>

namespace punchkit {

inline constexpr double min_viscous_mu = 0.01;

/// Throws InvalidParameter naming mu when kl > 0 and mu < min_viscous_mu (p itself validated first).
inline void require_solvable(const LayerParameters& p) {
    p.validate();
    if (p.spectrum.size() > 1) {  // every term of a retardation spectrum
        for (std::size_t i = 0; i < p.spectrum.size(); ++i)
            if (p.spectrum[i].kl > 0 && p.spectrum[i].mu < min_viscous_mu)
                throw InvalidParameter("spectrum[" + std::to_string(i) + "].mu", p.spectrum[i].mu,
                                       ">= 0.01 when kl_i > 0 (below, that term is within O(mu_i) of its relaxed limit)");
        return;
    }
    const LayerParameters q = p.normalized();
    if (q.kl > 0 && q.mu < min_viscous_mu)
        throw InvalidParameter("mu", q.mu,
                               ">= 0.01 when kl > 0 (below, the layer is within O(mu) of the relaxed elastic layer: solve "
                               "kl = 0 and divide the force by 1 + kl)");
}

}  // namespace punchkit
