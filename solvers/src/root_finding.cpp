#include "solvers/src/root_finding.hpp"

#include <algorithm>
#include <cmath>

#include "punchkit/errors.hpp"

namespace punchkit {

double brent_root(const std::function<double(double)>& f, double lo, double hi, double flo, double fhi,
                  double rel_tol, int max_iterations) {
    if ((flo < 0) == (fhi < 0) && flo != 0 && fhi != 0) throw NumericalFailure("brent_root: the interval brackets no sign change");
    double a = lo, b = hi, fa = flo, fb = fhi, c = a, fc = fa, d = b - a, e = d;
    for (int it = 0; it < max_iterations; ++it) {
        if ((fb < 0) == (fc < 0)) c = a, fc = fa, d = e = b - a;
        if (std::fabs(fc) < std::fabs(fb)) a = b, b = c, c = a, fa = fb, fb = fc, fc = fa;
        const double tol = rel_tol * std::max(std::fabs(b), 1e-300), m = 0.5 * (c - b);
        if (std::fabs(m) <= tol || fb == 0) break;
        if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {  // interpolation
            const double s = fb / fa;
            double p, q;
            if (a == c) {
                p = 2 * m * s, q = 1 - s;
            } else {
                const double qq = fa / fc, r = fb / fc;
                p = s * (2 * m * qq * (qq - r) - (b - a) * (r - 1)), q = (qq - 1) * (r - 1) * (s - 1);
            }
            if (p > 0) q = -q; else p = -p;
            if (2 * p < std::min(3 * m * q - std::fabs(tol * q), std::fabs(e * q))) e = d, d = p / q;
            else d = m, e = m;
        } else {  // bisection
            d = m, e = m;
        }
        a = b, fa = fb;
        b += std::fabs(d) > tol ? d : (m > 0 ? tol : -tol);
        fb = f(b);
    }
    return b;
}

}  // namespace punchkit
