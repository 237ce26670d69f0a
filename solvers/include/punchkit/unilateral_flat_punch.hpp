#pragma once
/// \file unilateral_flat_punch.hpp
/// The flat punch with partial separation: the base [-1, 1] (indentation g, no rotation, eps and mu
/// still defined with the base half-width a) touches the layer only on [c1, c2], where the pressure
/// is non-negative; at a sharp corner that stays in contact it has the inverse square-root
/// singularity, at a separation point inside the base it vanishes like a square root.
///
/// Method: on a zone [c1, c2] = [m - l, m + l] the equation is the full-contact one with the kernel
/// K(l v) (collocation_matrix.hpp, half_length = l) and phi = Phi/sqrt(1 - s^2); a separation end is
/// the condition Phi(end) = 0 (then phi ~ sqrt(distance), Phi = (1 -+ s) omega with omega smooth, so
/// the collocation stays spectrally convergent). That boundedness condition fixes the separation
/// point; it is found by a scan and Brent's method. When the full-contact pressure is non-negative
/// that solution is returned unchanged.
#include "punchkit/flat_punch.hpp"

namespace punchkit {

struct UnilateralFlatPunchSolution {
    FlatPunchSolution zone;  ///< the solution on the zone mapped to [-1, 1] (normalized by P)
    double c1 = -1, c2 = 1;  ///< contact zone in units of a
    bool full_contact = true;
    double P_per_g = 0;      ///< P/(Theta_f a g)
    double e_over_a = 0;     ///< eccentricity of the resultant about the base centre
    double error_estimate = 0;
    /// True when the error estimate is at most `tolerance` (default: punchkit's threshold for a resolved
    /// result, 1e-6); false when it is larger or was not computed (NaN).
    bool resolved(double tolerance = resolved_threshold) const { return error_estimate <= tolerance; }
    double pressure(double x) const;  ///< q a/P on the base (0 off the zone), x in [-1, 1]
    double Phi(double x) const;       ///< p(x) sqrt((x - c1)(c2 - x))
};

/// Throws NumericalFailure when both ends would separate or the contact splits (not supported).
UnilateralFlatPunchSolution solve_unilateral_flat_punch(const KernelTable& kernel, const FlatPunchOptions& options = {});

}  // namespace punchkit
