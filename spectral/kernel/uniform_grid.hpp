#pragma once
/// \file uniform_grid.hpp
/// Equispaced grid t_k = k * step (k = first..last) with 10-point Lagrange interpolation.
/// For a function analytic in the strip |Im t| < d and bounded by M there, the interpolation
/// error is about 4 M (step/d)^10; the kernel tables use step = pi/256 with d = 2, i.e. ~1e-18 M.
#include <array>
#include <vector>

namespace punchkit {

class UniformGrid {
public:
    static constexpr int points = 10;  ///< stencil size

    struct Stencil {
        long first = 0;                         ///< index of the first stencil node
        std::array<double, points> weight{};    ///< Lagrange weights
    };

    UniformGrid() = default;
    UniformGrid(double step, long first, long last) : step_(step), inv_step_(1.0 / step), first_(first), last_(last) {}

    double step() const noexcept { return step_; }
    long first() const noexcept { return first_; }
    long last() const noexcept { return last_; }
    long size() const noexcept { return last_ - first_ + 1; }
    double node(long k) const noexcept { return static_cast<double>(k) * step_; }
    /// Interpolation is valid for t in [lower(), upper()] (the stencil stays on the grid).
    double lower() const noexcept { return node(first_ + points / 2 - 1); }
    double upper() const noexcept { return node(last_ - points / 2); }
    bool covers(double t) const noexcept { return t >= lower() && t <= upper(); }

    /// Weights for t (requires covers(t)); reuse one stencil for all tables on this grid.
    Stencil stencil(double t) const;
    /// sum_j weight_j * values[first + j - first()]
    double apply(const std::vector<double>& values, const Stencil& s) const {
        const double* v = values.data() + (s.first - first_);
        double even = 0.0, odd = 0.0;  // two chains: half the dependent additions
        for (int j = 0; j < points; j += 2) even += s.weight[j] * v[j], odd += s.weight[j + 1] * v[j + 1];
        return even + odd;
    }

private:
    double step_ = 1.0, inv_step_ = 1.0;  // 1/step: stencil() multiplies (a division is on the lookup's critical path)
    long first_ = 0, last_ = -1;
};

}  // namespace punchkit
