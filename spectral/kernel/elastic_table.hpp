#pragma once
/// \file elastic_table.hpp
/// The elastic part of the kernel on a uniform grid: F1 (eq 2.2) and F1' from one DCT-I and one DST-I of
/// the symbol remainder r(u) = (L(u) - tanh u)/u (derivation: punchkit/kernel.hpp).
#include <vector>

#include "spectral/kernel/uniform_grid.hpp"

namespace punchkit {

/// F1 and F1' of one kappa on t_k = k pi/256, |t| <= 100 (beyond |t| = 90: F1 = ln|t| to rounding).
class ElasticTable {
public:
    explicit ElasticTable(double kappa);
    double kappa() const noexcept { return kappa_; }
    const UniformGrid& grid() const noexcept { return grid_; }
    double F1(double t) const;      ///< F1(t), any real t
    double dF1dt(double t) const;   ///< F1'(t), any real t
    /// K1(t) - (-ln|t|) evaluated at a grid stencil (requires |t| <= asymptotic_limit()).
    double F1(const UniformGrid::Stencil& s) const { return grid_.apply(f1_, s); }
    double dF1dt(const UniformGrid::Stencil& s) const { return grid_.apply(df1_, s); }
    const std::vector<double>& F1_nodes() const noexcept { return f1_; }  ///< index k - grid().first()
    static constexpr double asymptotic_limit = 90.0;
    static long builds() noexcept;  ///< tables built so far (process-wide)

private:
    double kappa_;
    UniformGrid grid_;
    std::vector<double> f1_, df1_;
};

}  // namespace punchkit
