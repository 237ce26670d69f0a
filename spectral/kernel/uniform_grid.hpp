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

    /// No default member initializers: the lookups' stencil arrays are always filled before use, and zeroing
    /// them cost 5% of a lookup; write Stencil{} for a zero one.
    struct Stencil {
        long first;                         ///< index of the first stencil node
        std::array<double, points> weight;  ///< Lagrange weights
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
    Stencil stencil(double t) const {
        Stencil s;
        stencils<1>(&t, &s);
        return s;
    }
    /// The stencils of B points at once, each the same as stencil(t[l]): B independent chains of
    /// multiplications side by side (a lookup is mostly this chain; the assembly makes ~q^2/2 of them).
    template <int B>
    void stencils(const double* t, Stencil* out) const {
        // Lagrange weights l_j(theta) = c_j prod_{i != j} (theta - i) from prefix and suffix products:
        // no divisions, exact at the nodes.
        double theta[B], prefix[points][B], suffix[points][B];
        for (int l = 0; l < B; ++l) {
            const double x = t[l] * inv_step_;
            long k = static_cast<long>(x);  // floor(x) without a libm call
            if (static_cast<double>(k) > x) --k;
            long first = k - (points / 2 - 1);
            if (first < first_) first = first_;
            if (first + points - 1 > last_) first = last_ - points + 1;
            out[l].first = first;
            theta[l] = x - static_cast<double>(first);
            prefix[0][l] = 1.0;
            suffix[points - 1][l] = 1.0;
        }
        for (int j = 1; j < points; ++j)
            for (int l = 0; l < B; ++l) prefix[j][l] = prefix[j - 1][l] * (theta[l] - (j - 1));
        for (int j = points - 2; j >= 0; --j)
            for (int l = 0; l < B; ++l) suffix[j][l] = suffix[j + 1][l] * (theta[l] - (j + 1));
        for (int j = 0; j < points; ++j)
            for (int l = 0; l < B; ++l) out[l].weight[j] = cardinal[j] * prefix[j][l] * suffix[j][l];
    }
    /// sum_j weight_j * values[first + j - first()]
    double apply(const std::vector<double>& values, const Stencil& s) const {
        const double* v = values.data() + (s.first - first_);
        double even = 0.0, odd = 0.0;  // two chains: half the dependent additions
        for (int j = 0; j < points; j += 2) even += s.weight[j] * v[j], odd += s.weight[j + 1] * v[j + 1];
        return even + odd;
    }

private:
    // c_j = 1 / prod_{i != j} (j - i) for the nodes 0..P-1.
    static constexpr std::array<double, points> cardinal = [] {
        std::array<double, points> c{};
        for (int j = 0; j < points; ++j) {
            double d = 1.0;
            for (int i = 0; i < points; ++i)
                if (i != j) d *= (j - i);
            c[j] = 1.0 / d;
        }
        return c;
    }();
    double step_ = 1.0, inv_step_ = 1.0;  // 1/step: stencil() multiplies (a division is on the lookup's critical path)
    long first_ = 0, last_ = -1;
};

}  // namespace punchkit
