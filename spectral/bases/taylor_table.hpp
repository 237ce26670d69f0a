#pragma once
/// \file taylor_table.hpp
/// A function of w tabulated on the symmetric grid w_j = j h (|j| <= J) by its Taylor polynomials at the nodes:
///   f(w_j + theta h) ~ sum_{k <= 7} a_jk theta^k,  |theta| <= 1/2 (j the nearest node),
/// a_jk the coefficients of the degree-10 interpolant through the 11 nodes around j (one-sided near the ends), and read
/// at +w and -w from one point (the nearest node of -w is -j, at -theta). Its error, for a function whose Taylor
/// coefficients are ~M/d^k: the interpolant's, up to 4790 M (h/d)^11 (|prod_{i=-5..5} (theta - i)| at theta = 1/2; 3.2e5
/// at the one-sided end stencils), and
/// the dropped a_8 ... a_10, ~M (h/2d)^8; plus the interpolant's response to the nodes' rounding, at most 1.62 of it
/// (the Lebesgue constant of the truncated interpolant on |theta| <= 1/2) at a centred stencil (`centred`) and up to 30
/// at the last node's; a_0 is the node's value and a_k (k >= 1) is
/// taken from the differences f_i - f_j, so the coefficients add no rounding of the size of f. For kernel parts
/// sampled at many more points than the table has nodes (the windowed rows' smooth part, collocation_matrix.cpp): a
/// read at both signs is two Horner chains, 5.8 ns, where a 10-point Lagrange stencil (UniformGrid, its weights and two
/// dot products) took 14 ns (one thread, 12288 points of a row, this machine).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace punchkit {

class TaylorTable {
public:
    static constexpr int degree = 7, taps = 11;
    /// w = (j + theta) h, j the nearest node.
    struct Point {
        long j;
        double theta;
    };
    TaylorTable() = default;
    /// Nodes j = 0..J at w_j = j h (the last at exactly `last`, which J h is up to rounding); fill(w, count, plus,
    /// minus) writes the values at +w_q into plus[q] and at -w_q into minus[q]. J >= taps.
    template <class Fill>
    TaylorTable(double h, long J, double last, const Fill& fill) : h_(h), inv_h_(1.0 / h), J_(J) {
        std::vector<double> w(J + 1), plus(J + 1), minus(J + 1);
        for (long j = 0; j <= J; ++j) w[j] = j == J ? last : static_cast<double>(j) * h;
        fill(w.data(), static_cast<int>(J + 1), plus.data(), minus.data());
        build(plus.data(), minus.data());
    }
    /// From the values at the nodes: plus[j] at +w_j, minus[j] at -w_j, j = 0..J (minus[0] unused).
    TaylorTable(double h, long J, const double* plus, const double* minus) : h_(h), inv_h_(1.0 / h), J_(J) {
        build(plus, minus);
    }
    bool empty() const noexcept { return a_.empty(); }
    double step() const noexcept { return h_; }
    long half_count() const noexcept { return J_; }
    Point point(double w) const {
        const double x = w * inv_h_;
        const long j = std::lround(x);
        return {j, x - static_cast<double>(j)};
    }
    /// Whether the point's node (and its mirror image) reads at a centred stencil, |j| <= J - 5: the one-sided ones of
    /// the last five nodes carry up to 30x their nodes' rounding (the truncated Lebesgue constants 29.9, 24.7, 5.9, 2.8,
    /// 1.9 from the last node in; 1.62 centred).
    bool centred(const Point& p) const noexcept { return std::labs(p.j) <= J_ - taps / 2; }
    /// f(w) at the point of w (|j| <= J).
    double at(const Point& p) const { return horner(a_.data() + (p.j + J_) * (degree + 1), p.theta); }
    /// f(-w) at the point of w.
    double mirrored(const Point& p) const { return horner(a_.data() + (J_ - p.j) * (degree + 1), -p.theta); }

private:
    static double horner(const double* a, double t) {
        double r = a[degree];
        for (int k = degree - 1; k >= 0; --k) r = r * t + a[k];
        return r;
    }
    // The power coefficients in theta (up to `degree`) of the cardinal polynomials of the nodes o, o + 1, ...,
    // o + taps - 1 (theta = 0 at the node whose coefficients they give).
    static std::array<std::array<double, degree + 1>, taps> cardinal(int o) {
        std::array<std::array<double, degree + 1>, taps> c{};
        for (int i = 0; i < taps; ++i) {
            std::array<long double, taps> p{};  // prod_{m != i} (theta - x_m) / (x_i - x_m)
            p[0] = 1.0L;
            long double scale = 1.0L;
            for (int m = 0; m < taps; ++m) {
                if (m == i) continue;
                const long double x = o + m;
                for (int k = taps - 1; k >= 1; --k) p[k] = p[k - 1] - x * p[k];
                p[0] = -x * p[0];
                scale *= static_cast<long double>(i - m);
            }
            for (int k = 0; k <= degree; ++k) c[i][k] = static_cast<double>(p[k] / scale);
        }
        return c;
    }
    void build(const double* plus, const double* minus) {
        if (J_ < taps) throw std::invalid_argument("TaylorTable: J must be at least 11 (one stencil)");
        std::vector<double> f(2 * J_ + 1);
        for (long j = 0; j <= J_; ++j) f[J_ + j] = plus[j], f[J_ - j] = j == 0 ? plus[0] : minus[j];
        const long n = static_cast<long>(f.size());  // 2 J + 1 nodes, index i = j + J
        // by the first node's offset o = first - i in [1 - taps, 0] (-5: centred), at o + taps - 1
        std::array<std::array<std::array<double, degree + 1>, taps>, taps> by_offset;
        for (int s = 0; s < taps; ++s) by_offset[s] = cardinal(s - (taps - 1));
        a_.assign(static_cast<std::size_t>(n) * (degree + 1), 0.0);
        for (long i = 0; i < n; ++i) {
            const long first = std::clamp(i - taps / 2, 0L, n - taps);
            const auto& c = by_offset[static_cast<std::size_t>(first - i + taps - 1)];
            double* a = a_.data() + i * (degree + 1);
            a[0] = f[i];
            for (int t = 0; t < taps; ++t) {
                const double d = f[first + t] - f[i];
                for (int k = 1; k <= degree; ++k) a[k] += c[t][k] * d;
            }
        }
    }
    double h_ = 1.0, inv_h_ = 1.0;
    long J_ = 0;
    std::vector<double> a_;  // node j's coefficients a_j0 ... a_j7 at (j + J) (degree + 1)
};

}  // namespace punchkit
