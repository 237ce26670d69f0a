#pragma once
/// \file extended_viscous_table.hpp
/// The viscous part of the kernel of one (kappa, c = mu/eps) in long double, for the thin-layer assemblies whose
/// kernel cancels (extended_flat_matrix.hpp): W(t) = K2(t) - expm1(t/c) ln|t| on t_k = k pi/256 (extended_grid.hpp),
/// where K2 (eq 2.3) is the wake average (1/c) int_0^inf e^{-y/c} K1(t + y) dy of K1 = F1 - ln|t| (viscous_table.hpp).
/// W is analytic: K2's singular part at t = 0 is expm1(t/c) ln|t| (the wake average of -ln|t| is F4(t/c) - ln c,
/// eq 2.5, and F4(s) - expm1(s) ln|s| is entire). The regular part of a one-term kernel is then
/// R(w) = ln eps + F1(t) + kl [W(t) - expm1(s) ln eps], t = w/eps, s = w/mu (KernelTable::regular_pair).
/// On a thin layer the double table's W, amplified like F1's rounding, held the flat punch at ~5e-10 (kappa = 1,
/// eps = 0.0101, mu = 10, kl = 100, with F1 already in long double).
#include <memory>
#include <vector>

#include "spectral/kernel/extended_grid.hpp"

namespace punchkit {

class ExtendedElasticTable;

class ExtendedViscousTable {
public:
    /// The table on |t| <= t_max; c = mu/eps in long double (the assembly's wake exponent w/mu must be this table's t/c
    /// to long double's rounding: with c rounded to double, the log parts kl expm1(s) ln|t| of the table and of the log
    /// rows differ by ~1e-16 kl, which moved the flat punch's P by 1e-10 between neighbouring eps, kappa = 1, eps =
    /// 0.0101, mu = 10, kl = 100). Throws InvalidParameter for c < 1.
    ExtendedViscousTable(const ExtendedElasticTable& elastic, double kappa, long double c, double t_max);
    long double c() const noexcept { return c_; }
    /// W at the node t_k = k extended_grid_step, |t_k| <= t_max.
    long double W_node(long k) const;
    /// W(t) from the stencil of t (|t| <= t_max).
    long double W(const ExtendedStencil& s) const;
    /// The table of (kappa, c = mu/eps) covering t_max, shared (thread-safe).
    static std::shared_ptr<const ExtendedViscousTable> shared(double kappa, double eps, double mu, double t_max);
    static void clear_cache();

private:
    long double c_;
    long K_;  // nodes k = -K_ .. K_
    std::vector<long double> w_;  // W(t_k) at index k + K_
};

}  // namespace punchkit
