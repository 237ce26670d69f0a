#include "spectral/bases/edge_map.hpp"

#include <algorithm>
#include <cmath>

namespace punchkit {

namespace {

double sinhc(double z) { return z == 0.0 ? 1.0 : std::sinh(z) / z; }
double sinc(double u) { return u == 0.0 ? 1.0 : std::sin(u) / u; }

}  // namespace

double EdgeMap::h(double c) const { return beta == 0.0 ? c : std::tanh(beta * c) / tanh_beta_; }

double EdgeMap::dh(double c) const { return beta == 0.0 ? 1.0 : dh_of(std::cosh(beta * c)); }
double EdgeMap::dh_of(double ch) const { return beta / (tanh_beta_ * ch * ch); }

double EdgeMap::one_minus_h(double c) const { return beta == 0.0 ? 1.0 - c : one_minus_h_of(c, std::cosh(beta * c)); }
double EdgeMap::one_minus_h_of(double c, double ch) const {  // (tanh b - tanh bc)/tanh b = sinh(b(1-c))/(sinh b cosh bc)
    return std::sinh(beta * (1.0 - c)) / (sinh_beta_ * ch);
}

double EdgeMap::one_plus_h(double c) const { return one_minus_h(-c); }  // h is odd

double EdgeMap::c_of_h(double y) const {
    y = std::clamp(y, -1.0, 1.0);
    return beta == 0.0 ? y : std::clamp(std::atanh(y * tanh_beta_) / beta, -1.0, 1.0);
}
double EdgeMap::one_minus_c(double u) const {
    if (beta == 0.0) return u;
    // atanh(T) - atanh((1 - u) T) = atanh(u T/(1 - (1 - u) T^2)), 1 - (1 - u) T^2 = sech^2 beta + u T^2
    const double T = tanh_beta_, sech = 1.0 / cosh_beta_;
    return std::atanh(u * T / (sech * sech + u * T * T)) / beta;
}
double EdgeMap::c_of_x(double x) const { return c_of_h(std::asin(x) * M_2_PI); }

double EdgeMap::image(double c, int side) const {
    // h(c*) = side (1 + (1 - side h(c))): beyond the edge by as much as c is inside it, in h.
    const double beyond = 1.0 + (side > 0 ? one_minus_h(c) : one_plus_h(c));
    if (beta == 0.0) return side * beyond;
    if (beyond == 1.0) return side;  // the edge node is its own image (exactly: atanh(tanh b)/b may miss 1 by an ulp)
    const double y = beyond * tanh_beta_;
    if (!(y < std::tanh(3.0 * beta))) return std::nan("");
    return side * std::max(1.0, std::atanh(y) / beta);
}

double EdgeMap::log_divided_difference(double a, double b) const {
    return beta == 0.0 ? 0.0 : log_divided_difference_of(a, b, std::cosh(beta * a), std::cosh(beta * b));
}
double EdgeMap::log_divided_difference_of(double a, double b, double ca, double cb) const {
    // (tanh ba - tanh bb) = sinh(b(a - b))/(cosh ba cosh bb)
    return std::log(beta * sinhc(beta * (b - a)) / (tanh_beta_ * ca * cb));
}

double sine_map_log_remainder(const EdgeMap& map, const MappedPoint& c, const MappedPoint& cp,
                              const std::array<MappedPoint, 2>& images) {
    // ln|x' - x| = ln 2 + ln|cos(pi s/4)| + ln|sin(pi d/4)|, s = h + h', d = h' - h, with
    //   ln|sin(pi d/4)| = ln(pi/4) + ln sinc(pi d/4) + ln|c' - c| + ln|D(c, c')|,
    //   ln|cos(pi s/4)| = ln(pi/4) + ln sinc(pi (2 - |s|)/4) - ln(2 + |s|) + ln(u + u') + ln(v + v'),
    // u = 1 - h, v = 1 + h, and u + u' = h(c+*) - h(c') = (c+* - c') D(c', c+*) when the image exists.
    const double h = c.h, hp = cp.h, d = hp - h, s = h + hp;
    double r = std::log(2.0 * (0.25 * M_PI) * (0.25 * M_PI) * sinc(0.25 * M_PI * d) *
                        sinc(0.25 * M_PI * (2.0 - std::fabs(s))) / (2.0 + std::fabs(s)));
    r += map.log_divided_difference(c, cp);
    for (int side : {1, -1}) {
        const MappedPoint& star = images[side > 0 ? 0 : 1];
        if (std::isnan(star.c))
            r += std::log(side > 0 ? map.one_minus_h(c) + map.one_minus_h(cp) : map.one_plus_h(c) + map.one_plus_h(cp));
        else
            r += map.log_divided_difference(cp, star);
    }
    return r;
}

double sine_map_log_remainder(const EdgeMap& map, double c, double cp) {
    return sine_map_log_remainder(map, map.point(c), map.point(cp), {map.point(map.image(c, 1)), map.point(map.image(c, -1))});
}

}  // namespace punchkit
