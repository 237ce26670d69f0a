#pragma once
/// \file viscous_table.hpp
/// The viscous part of the kernel on the elastic grid: B = K2 - F4 + gamma (eq 2.3 as an exponential moving
/// average of K1 along the wake; derivation: punchkit/kernel.hpp).
#include <mutex>
#include <vector>

#include "spectral/kernel/elastic_table.hpp"

namespace punchkit {

/// B(t) = K2 - F4(t/c) + gamma = F1 + F2 + F3 - ln c + gamma for one (kappa, c = mu/eps) on
/// |t| <= t_max, on the elastic grid. B is analytic, and small where K2 is small (large c), so that
/// K2 = B + (F4 - gamma) keeps its absolute accuracy without the O(ln c) cancellation of eq 2.4.
/// From |t| = wake_table_direct_t on, K2 is interpolated from its own node values (K2_nodes) instead of B + (F4 - gamma):
/// there K2 decays while B and F4 - gamma are O(ln(|t|/c)) and cancel, so kl K2 carried kl times their rounding (the
/// flat rows' samples of F scattered by 2 ... 6 x 2^-53 kl at kl = 1e4, eps = 0.25, mu = 0.1, measured). At |t| >= 1, 81
/// grid steps from K2's nearest singularity (the logarithm at t = 0; F1's are at Im t = +-2), the 10-point Lagrange
/// error of a -ln|t| is 6.8e-18 (computed at 50 digits), below 0.1 x 2^-53 of kl K2's scale. The array doubles the
/// table's memory (8 bytes a node: 1.3 GB more at its largest, w_max/eps = 1e6, far outside the box).
inline constexpr double wake_table_direct_t = 1.0;

class ViscousTable {
public:
    ViscousTable(const ElasticTable& elastic, double c, double t_max);
    double c() const noexcept { return c_; }
    const UniformGrid& grid() const noexcept { return grid_; }
    double B(const UniformGrid::Stencil& s) const { return grid_.apply(b_, s); }
    /// B at -t from the stencil of t (the grid is symmetric about 0): mirrored nodes, reversed weights.
    double B_mirrored(const UniformGrid::Stencil& s) const { return mirrored(b_, s); }
    /// Any node array v on this grid at -t from the stencil of t.
    double mirrored_apply(const std::vector<double>& v, const UniformGrid::Stencil& s) const { return mirrored(v, s); }
    /// v at t or, for negative, at -t, from the stencil of t >= 0 (grid().apply or mirrored_apply).
    double signed_apply(const std::vector<double>& v, const UniformGrid::Stencil& s, bool negative) const {
        return negative ? mirrored(v, s) : grid_.apply(v, s);
    }
    /// Tables of E4(t/c) - gamma and expm1(t/c) for the spectral remainders; present when |t/c| <= 3
    /// over the table (mu >= w_max/3), else the closed forms are evaluated directly.
    bool has_exponential_tables() const noexcept { return !e4_.empty(); }
    /// Node values (index k - grid().first()), for tables built on top of this one.
    const std::vector<double>& B_nodes() const noexcept { return b_; }
    /// K2 at the nodes, the recursion's own values (empty for c <= 0.05, whose B is a Gauss–Laguerre average of F1).
    const std::vector<double>& K2_nodes() const noexcept { return k2_; }
    const std::vector<double>& e4_nodes() const noexcept { return e4_; }
    const std::vector<double>& expm1_nodes() const noexcept { return em1_; }
    /// D(t) = int_0^inf e^{-y} F1'(t + c y) dy = (F2 + F3)(t)/c, the wake average of F1' (node values as B_nodes), built
    /// on first use from e (this table's elastic table; thread-safe). dK2/dw = D(t)/eps + F4'(w/mu)/mu, without the
    /// cancellation of (K2 - K1)/mu (K2 and K1 agree to O(mu/|w|) where |w| >> mu).
    const std::vector<double>& D_nodes(const ElasticTable& e) const;
    static long builds() noexcept;  ///< tables built so far (process-wide)
    bool covers(double t) const noexcept { return grid_.covers(t) && grid_.covers(-t); }

private:
    void build_by_laguerre(const ElasticTable& e);
    void build_by_recursion(const ElasticTable& e);
    void build_wake_derivative(const ElasticTable& e) const;
    double mirrored(const std::vector<double>& v, const UniformGrid::Stencil& s) const {
        const double* p = v.data() + (-s.first - grid_.first());
        double acc = 0.0;
        for (int j = 0; j < UniformGrid::points; ++j) acc += s.weight[j] * p[-j];
        return acc;
    }
    double c_;
    UniformGrid grid_;
    std::vector<double> b_, e4_, em1_, k2_;
    mutable std::vector<double> d_;
    mutable std::once_flag d_built_;
};

}  // namespace punchkit
