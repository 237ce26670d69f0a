#include "spectral/bases/mapped_window_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "spectral/bases/edge_map.hpp"
#include "spectral/bases/gauss_rules.hpp"
#include "spectral/bases/legendre.hpp"

namespace punchkit {

namespace {
// Calibrated at N = 128 on 12 audit cases (kl/mu 1e3 ... 1e5) against 4 points per node and 0.125 mu: a, gamma, e, g
// within 3.4e-13 (most within 1e-13, below the kl-sized rounding floor); 0.75 mu moved them by up to 6e-13, 0.5 mu with
// 32-point panels needed twice the points.
constexpr int panel_points = 64;           // Gauss–Legendre points per panel: its log weights are exact to degree 63
constexpr double panel_scales = 0.5;       // an acos panel is cut into ceil(x-length / (this mu)) equal parts in t
constexpr double points_per_node = 1.0;    // points per pi in acos(t), per node of the grid

// The panels' Gauss–Legendre rule (gauss_legendre takes a lock; fetched once).
const QuadratureRule& panel_rule() {
    static const QuadratureRule& rule = gauss_legendre(panel_points);
    return rule;
}

// (i + 1/2) P_i(tau_p) w_p for the panel rule's points p and i < panel_points (cached): the weights of ln|tau - zeta| on
// [-1, 1] from its moments mu_i = int P_i(tau) ln|tau - zeta| dtau are this matrix times mu (exact for degree < P).
const Eigen::MatrixXd& log_weight_transform() {
    static const Eigen::MatrixXd T = [] {
        const QuadratureRule& rule = panel_rule();
        Eigen::MatrixXd m(panel_points, panel_points);
        for (int p = 0; p < panel_points; ++p) {
            const double tau = rule.node[p];
            double p0 = 1.0, p1 = tau;
            m(p, 0) = 0.5 * rule.weight[p];
            if (panel_points > 1) m(p, 1) = 1.5 * tau * rule.weight[p];
            for (int i = 1; i + 1 < panel_points; ++i) {
                const double p2 = ((2.0 * i + 1.0) * tau * p1 - i * p0) / (i + 1.0);
                p0 = p1, p1 = p2;
                m(p, i + 1) = (i + 1.5) * p2 * rule.weight[p];
            }
        }
        return m;
    }();
    return T;
}

// Adds the weights of ln|tau - zeta| (moments mu) and of the constant log_half to omega.
void add_log_weights(const QuadratureRule& rule, const std::vector<double>& moment, double log_half, double* omega) {
    const Eigen::VectorXd w = log_weight_transform() * Eigen::Map<const Eigen::VectorXd>(moment.data(), panel_points);
    for (int p = 0; p < panel_points; ++p) omega[p] += w[p] + rule.weight[p] * log_half;
}

// The distance of x(t) to the edge on `side` (1 - x or 1 + x), to full relative accuracy: 2 sin^2(pi u/4), u = 1 -+ h.
double edge_gap(const EdgeMap& map, const MappedPoint& t, int side) {
    const double s = std::sin(0.25 * M_PI * (side > 0 ? map.one_minus_h(t) : map.one_plus_h(t)));
    return 2.0 * s * s;
}
double edge_gap(const EdgeMap& map, double t, int side) { return edge_gap(map, map.point(t), side); }

// The row at c: the points t and weights omega of int g(t) ln|x(t) - x(c)| dt over the panels added (add_panel),
// v = x(t) - x(c) and h'(t).
struct WindowRule {
    const EdgeMap& map;
    double c;
    MappedPoint at_c;
    int side;  // the edge the window meets (the nearer one)
    double gap_c;
    std::array<MappedPoint, 2> images;
    std::vector<double> split;  // the logarithms split off A (edge_map.hpp): c and its real images
    std::vector<double> t, v, omega, dh;

    WindowRule(const EdgeMap& m, double at)
        : map(m), c(at), at_c(m.point(at)), side(at >= 0 ? 1 : -1), gap_c(edge_gap(m, at_c, side)),
          images{m.point(m.image(at, 1)), m.point(m.image(at, -1))}, split{at} {
        for (const MappedPoint& star : images)
            if (!std::isnan(star.c)) split.push_back(star.c);
    }

    // The panel [lo, hi]: the logarithms within a panel length of it by product weights (closed form at a panel end),
    // the rest with the Gauss weights: A and the far logarithms where one is near, else ln|x(t) - x(c)| from the edge
    // gaps (no cancellation away from c).
    void add_panel(double lo, double hi) {
        if (!(hi > lo)) return;  // nothing to integrate (and ln(half) would be -inf)
        const QuadratureRule& rule = panel_rule();
        const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo), length = hi - lo;
        std::vector<double> w(panel_points, 0.0);
        std::array<char, 3> near{};
        bool any = false;
        for (std::size_t i = 0; i < split.size(); ++i) {
            const double z = split[i];
            near[i] = z > lo - length && z < hi + length;
            if (!near[i]) continue;
            any = true;
            // at a panel end (c, or the image of an edge node c = +-1, which is c) zeta is +-1 exactly: closed form there
            const double zeta = z == hi ? 1.0 : z == lo ? -1.0 : (z - mid) / half;
            add_log_weights(rule, legendre_log_moments(zeta, panel_points), std::log(half), w.data());
        }
        for (int p = 0; p < panel_points; ++p) {
            const double tp = mid + half * rule.node[p];
            const MappedPoint at_t = map.point(tp);
            const double gap = edge_gap(map, at_t, side), vp = side > 0 ? gap_c - gap : gap - gap_c;
            double smooth = 0.0;
            if (any) {
                smooth = sine_map_log_remainder(map, at_c, at_t, images);
                for (std::size_t i = 0; i < split.size(); ++i)
                    if (!near[i]) smooth += std::log(std::fabs(tp - split[i]));
            } else {
                smooth = std::log(std::fabs(vp));
            }
            omega.push_back(half * (w[p] + rule.weight[p] * smooth));
            t.push_back(tp), v.push_back(vp), dh.push_back(map.dh(at_t));
        }
    }

    // [from_t, to_t] (from_t > to_t) in panels uniform in acos(t) at `points` per pi, each cut into ceil(its x-length /
    // dx) equal parts in t (the parts' x-lengths differ: near an edge x is flat in t).
    void add_side(double from_t, double to_t, int points, double dx) {
        const double from = std::acos(from_t), to = std::acos(to_t);
        const int panels = static_cast<int>(std::ceil((to - from) / M_PI * points / panel_points));
        double upper = from_t;
        for (int k = 1; k <= panels; ++k) {
            const double lower = k == panels ? to_t : std::cos(from + k * (to - from) / panels);
            // the x-length from the edge gaps (x(upper) - x(lower) can round to 0 next to an edge)
            const double length = std::fabs(edge_gap(map, lower, side) - edge_gap(map, upper, side));
            const int parts = std::max(1, static_cast<int>(std::ceil(length / dx)));
            for (int i = 1; i <= parts; ++i) {
                const double end = i == parts ? lower : upper - (upper - lower) / (parts - i + 1);
                add_panel(end, upper);
                upper = end;
            }
        }
    }
};

// b_m = sum_q f_q P_m(t_q), m < n, and for r not null the mirrored row's, (-1)^m sum_q r_q P_m(t_q) (P_m(-t) =
// (-1)^m P_m(t)): the three-term recurrence over all points at once (vectorized; Eigen's sums are).
void legendre_sums(const std::vector<double>& t, const std::vector<double>& f, const std::vector<double>* r, int n, double* b,
                   double* rb) {
    const Eigen::Index count = static_cast<Eigen::Index>(t.size());
    const Eigen::Map<const Eigen::ArrayXd> tt(t.data(), count), ff(f.data(), count);
    const Eigen::Map<const Eigen::ArrayXd> rr(r ? r->data() : f.data(), count);
    Eigen::ArrayXd p0 = Eigen::ArrayXd::Ones(count), p1 = tt, p2(count);
    b[0] = ff.sum();
    if (rb) rb[0] = rr.sum();
    if (n > 1) b[1] = (ff * p1).sum();
    if (rb && n > 1) rb[1] = -(rr * p1).sum();
    for (int m = 1; m + 1 < n; ++m) {
        const double up = (2.0 * m + 1.0) / (m + 1.0), down = m / (m + 1.0);
        p2 = up * tt * p1 - down * p0;
        b[m + 1] = (ff * p2).sum();
        if (rb) rb[m + 1] = ((m + 1) % 2 ? -1.0 : 1.0) * (rr * p2).sum();
        std::swap(p0, p1), std::swap(p1, p2);
    }
}
}  // namespace

void exact_window_log_moments(const SineMappedGrid& g, double c, double reach, double scale, const WindowCoefficient& H,
                               double* moments, double* mirror) {
    const EdgeMap& map = g.map;
    const int n = static_cast<int>(g.c.size()), points = static_cast<int>(points_per_node * n);
    const double x = map.x(c);
    const double a = std::max(-1.0, map.c_of_x(std::max(-1.0, x - reach))), b = std::min(1.0, map.c_of_x(std::min(1.0, x + reach)));
    // [a, c] and [c, b] (c a panel end, where ln|t - c| has closed-form moments) in panels uniform in acos(t) (the
    // Lobatto basis has the density of Chebyshev points), cut by their x-length in units of panel_scales * scale (the
    // window's structure)
    WindowRule rule(map, c);
    if (b > c) rule.add_side(b, c, points, panel_scales * scale);
    if (c > a) rule.add_side(c, a, points, panel_scales * scale);
    std::vector<double> h, hr;
    H(rule.v, h, mirror ? &hr : nullptr);
    const int count = static_cast<int>(rule.t.size());
    std::vector<double> f(count), fr(mirror ? count : 0);
    for (int q = 0; q < count; ++q) {
        const double weight = 0.5 * rule.omega[q] * rule.dh[q];
        f[q] = weight * h[q];
        if (mirror) fr[q] = weight * hr[q];
    }
    legendre_sums(rule.t, f, mirror ? &fr : nullptr, n, moments, mirror);
}

}  // namespace punchkit
