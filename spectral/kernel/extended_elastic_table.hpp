#pragma once
/// \file extended_elastic_table.hpp
/// F1 (eq 2.2) of one kappa in long double, for the thin-layer assemblies whose kernel cancels (extended_flat_matrix.hpp):
/// F1(t) = ln(|t| coth(pi|t|/4)) + int_0^inf r(u) cos(ut) du as in ElasticTable (r = (L - tanh)/u, one DCT-I on u = j/32,
/// here FFTW's long double planner), interpolated on t_k = k pi/256 by 14 points (the remainder has double poles at
/// t = +-2i; extended_grid.hpp). On a thin layer -ln|v| + ln(eps/l) + F1(l v/eps) cancels parts of
/// size ~|ln eps| into a kernel of size ~1/P_el (estimate_levels.hpp), so F1 in double (rounded to ~1e-16 |ln t|)
/// costs the flat punch digits: 1.7e-10 at kappa = 1, eps = 0.01; in long double (64-bit mantissa) ~2000x less.
#include <limits>
#include <memory>
#include <vector>

namespace punchkit {

/// Whether long double carries more digits than double here (x86: 64 against 53 bits): extended sums pay.
inline constexpr bool long_double_is_wider = std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits;
/// long_double_is_wider, and FFTW's long double library was found at configure time (PUNCHKIT_HAVE_FFTW3L); else no
/// extended table or assembly.
bool long_double_is_extended() noexcept;

class ExtendedElasticTable {
public:
    /// Throws NumericalFailure when built without fftw3l (long_double_is_extended() is false then).
    explicit ExtendedElasticTable(double kappa);
    /// F1(t) (eq 2.2), any real t (beyond |t| = 90, ln|t| + ln coth(pi|t|/4)).
    long double F1(long double t) const;
    /// F1 at the node t_k = k extended_grid_step, any k (F1 is analytic: its interpolation on the nodes errs as the
    /// remainder's; beyond |t| = 90 the remainder is dropped, as in F1(t)).
    long double F1_node(long k) const;
    /// K1(t) = F1(t) - ln|t| = ln coth(pi|t|/4) + the remainder, without the cancellation of F1 - ln|t| (t != 0).
    long double K1(long double t) const;
    /// dF1/dt at the node t_k: (pi/4) sgn(t) (1/x - 2/sinh 2x), x = pi|t|/4, plus -int_0^inf u r(u) sin(ut) du (one
    /// DST-I of u r(u) on the same u = j/32; 0 beyond |t| = 90). The parabolic punch's derivative rows (eq 4.14).
    long double F1_derivative_node(long k) const;
    /// The table of kappa, shared (built once per kappa; thread-safe).
    static std::shared_ptr<const ExtendedElasticTable> shared(double kappa);
    /// Drops the shared tables (clear_kernel_cache; tables in use stay alive).
    static void clear_cache();

private:
    long double remainder(long double t) const;  // int_0^inf r(u) cos(ut) du (0 beyond |t| = 90)
    std::vector<long double> rem_;  // at t_k, k = 0 .. M (even: rem(-t) = rem(t))
    std::vector<long double> rem_derivative_;  // its derivative at t_k, k = 0 .. M (odd)
};

}  // namespace punchkit
