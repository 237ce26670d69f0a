#pragma once
/// \file edge_map.hpp
/// Edge-clustered collocation for densities with edge layers: x = sin(pi c/2), c in [-1, 1]
/// (optionally after a tanh stretching, EdgeMap).
///
/// With xi = sin(pi c'/2), dxi/sqrt(1 - xi^2) = (pi/2) dc': the density Phi(xi)/sqrt(1 - xi^2) of
/// eq (3.1) becomes the smooth, unweighted Phi(sin(pi c'/2)) in c', and a feature of width d at an
/// edge in x has width ~sqrt(d) in c. The log kernel splits as
///   ln|xi - x| = ln|c' - c| + ln|c' - (2 - c)| + ln|c' - (-2 - c)| + A(c, c'),
///   A = ln|2 sin(pi (c' - c)/4)/(c' - c)| + ln|cos(pi (c + c')/4)/((2 - c - c')(2 + c + c'))|,
/// A analytic on [-1, 1]^2 (sin a - sin b = 2 cos((a+b)/2) sin((a-b)/2)). The three logarithms are
/// integrated exactly against Legendre series (product integration), A by Gauss–Lobatto.
#include <array>
#include <cmath>

namespace punchkit {

/// A point c of an EdgeMap with what the map's functions there share: h(c) and cosh(beta c) (EdgeMap::point).
struct MappedPoint {
    double c = 0, h = 0, cosh_bc = 1;
};

/// The stretching h(c) = tanh(beta c)/tanh(beta) (the identity at beta = 0) before the sine map,
/// x = sin(pi h(c)/2): beta > 0 clusters the nodes further toward both edges (h'(+-1) = 2 beta/sinh 2 beta)
/// for edge layers thinner than the sine map alone resolves. With h, the log kernel splits as
///   ln|xi - x| = ln|c' - c| + ln|c' - c+*| + ln|c' - c-*| + A(c, c'),
/// where c+* > 1 solves h(c+*) = 2 - h(c) and c-* < -1 solves h(c-*) = -2 - h(c) (beta = 0: 2 - c and
/// -2 - c). When c+* is complex or beyond 3 (beta > 0, c away from the edge) that image is at least
/// pi/(2 beta) off the real axis or 2 off the interval, and stays in the analytic A.
struct EdgeMap {
    EdgeMap() = default;
    /// beta >= 0; tanh(beta), sinh(beta) and cosh(beta) are kept (every map function takes some of them).
    explicit EdgeMap(double b) : beta(b), tanh_beta_(std::tanh(b)), sinh_beta_(std::sinh(b)), cosh_beta_(std::cosh(b)) {}
    double beta = 0;  ///< set by the constructors only: the kept tanh, sinh, cosh of beta follow it
    double h(double c) const;
    double dh(double c) const;           ///< h'(c)
    double one_minus_h(double c) const;  ///< 1 - h(c), to full relative accuracy near c = 1
    double one_plus_h(double c) const;   ///< 1 + h(c), likewise near c = -1
    double x(double c) const { return std::sin(0.5 * M_PI * h(c)); }
    double c_of_x(double x) const;       ///< the inverse map, |x| <= 1
    double one_minus_c(double u) const;  ///< 1 - c where 1 - h(c) = u in [0, 2], to full relative accuracy near c = 1
    double c_of_h(double y) const;       ///< the inverse of h, |y| <= 1 (x = cos theta: y = 1 - 2 theta/pi, exact at the edges)
    /// The real image of c (side +1: c+*, side -1: c-*), or NaN when it is not within |c*| < 3.
    double image(double c, int side) const;
    /// ln|(h(b) - h(a))/(b - a)| (ln h'(a) at b = a): analytic, the divided difference never vanishes.
    double log_divided_difference(double a, double b) const;
    /// The point c (NaN: a NaN point, as an absent image), and the functions above from it: the same values, with
    /// one tanh and one cosh for all of them (the exact edge rows evaluate several at each of their points).
    MappedPoint point(double c) const { return {c, h(c), beta == 0.0 ? 1.0 : std::cosh(beta * c)}; }
    double dh(const MappedPoint& p) const { return beta == 0.0 ? 1.0 : dh_of(p.cosh_bc); }
    double one_minus_h(const MappedPoint& p) const { return beta == 0.0 ? 1.0 - p.c : one_minus_h_of(p.c, p.cosh_bc); }
    double one_plus_h(const MappedPoint& p) const { return beta == 0.0 ? 1.0 + p.c : one_minus_h_of(-p.c, p.cosh_bc); }
    double log_divided_difference(const MappedPoint& a, const MappedPoint& b) const {
        return beta == 0.0 ? 0.0 : log_divided_difference_of(a.c, b.c, a.cosh_bc, b.cosh_bc);
    }

private:
    // beta > 0, from cosh(beta c) (ch) and cosh(beta a), cosh(beta b) (ca, cb)
    double dh_of(double ch) const;
    double one_minus_h_of(double c, double ch) const;
    double log_divided_difference_of(double a, double b, double ca, double cb) const;
    double tanh_beta_ = 0, sinh_beta_ = 0, cosh_beta_ = 1;
};

/// A(c, c') of the split above (the analytic part of ln|x(c') - x(c)|).
double sine_map_log_remainder(const EdgeMap& map, double c, double cp);
inline double sine_map_log_remainder(double c, double cp) { return sine_map_log_remainder(EdgeMap{}, c, cp); }
/// The same from the points (EdgeMap::point) with the row's real images {point(image(c, 1)), point(image(c, -1))}
/// given (they depend on c only; NaN where absent): the same value.
double sine_map_log_remainder(const EdgeMap& map, const MappedPoint& c, const MappedPoint& cp,
                              const std::array<MappedPoint, 2>& images);

}  // namespace punchkit
