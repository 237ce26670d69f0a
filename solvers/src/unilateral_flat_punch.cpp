#include "punchkit/unilateral_flat_punch.hpp"

#include <cmath>

#include "punchkit/errors.hpp"
#include "solvers/src/root_finding.hpp"

namespace punchkit {

double UnilateralFlatPunchSolution::Phi(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    if (x < c1 || x > c2) return 0.0;
    const double m = 0.5 * (c1 + c2), l = 0.5 * (c2 - c1);
    return zone.Phi(std::clamp((x - m) / l, -1.0, 1.0));
}

double UnilateralFlatPunchSolution::pressure(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    if (x < c1 || x > c2) return 0.0;
    const double d = (x - c1) * (c2 - x);
    if (!(d > 0)) throw InvalidParameter("x", x, "inside the contact zone (p is singular at a contact corner)");
    return Phi(x) / std::sqrt(d);
}

namespace {

// Zone [-1, c] (right end separates) or [c, 1] (left end separates), solved as a full-contact zone.
FlatPunchSolution zone_solution(const KernelTable& k, const FlatPunchOptions& o, double c, bool right, bool estimate) {
    FlatPunchOptions z = o;
    z.half_length = right ? 0.5 * (c + 1.0) : 0.5 * (1.0 - c);
    z.error_estimate = estimate;
    return solve_flat_punch(k, z);
}

}  // namespace

UnilateralFlatPunchSolution solve_unilateral_flat_punch(const KernelTable& kernel, const FlatPunchOptions& opt) {
    UnilateralFlatPunchSolution u;
    u.zone = solve_flat_punch(kernel, opt);
    u.P_per_g = u.zone.P_per_g;
    u.e_over_a = u.zone.e_over_a;
    u.error_estimate = u.zone.error_estimate;
    if (u.zone.min_Phi >= 0) return u;  // the linear solution is admissible
    const bool right = u.zone.sif_right < 0 && u.zone.sif_left > 0;
    const bool left = u.zone.sif_left < 0 && u.zone.sif_right > 0;
    if (!right && !left)
        throw NumericalFailure("unilateral flat punch: the tension is not at one end only (both ends or an interior "
                               "part would lift off); not supported");
    // f(c) = Phi at the separating end of the zone; f < 0 for full contact, > 0 for a short zone.
    auto f = [&](double c) {
        const FlatPunchSolution s = zone_solution(kernel, opt, c, right, false);
        return right ? s.sif_right : s.sif_left;
    };
    double prev = right ? 1.0 : -1.0, fprev = right ? u.zone.sif_right : u.zone.sif_left;
    double lo = 0, hi = 0, flo = 0, fhi = 0;
    bool found = false;
    for (int i = 1; i < 40 && !found; ++i) {
        const double c = right ? 1.0 - 0.05 * i : -1.0 + 0.05 * i;
        const double fc = f(c);
        if ((fc > 0) != (fprev > 0)) lo = c, hi = prev, flo = fc, fhi = fprev, found = true;
        prev = c, fprev = fc;
    }
    if (!found) throw NumericalFailure("unilateral flat punch: no separation point found with a zone longer than 0.05 a");
    const double c = brent_root(f, lo, hi, flo, fhi, 1e-14);
    u.full_contact = false;
    u.zone = zone_solution(kernel, opt, c, right, opt.error_estimate);
    u.c1 = right ? -1.0 : c;
    u.c2 = right ? c : 1.0;
    const double m = 0.5 * (u.c1 + u.c2), l = 0.5 * (u.c2 - u.c1);
    u.P_per_g = u.zone.P_per_g;
    u.e_over_a = m + l * u.zone.e_over_a;
    u.error_estimate = u.zone.error_estimate;
    return u;
}

}  // namespace punchkit
