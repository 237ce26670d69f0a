#pragma once
/// \file reference_kernel.hpp
/// The reference path for the layer kernel: every function as an adaptive GSL quadrature of its
/// defining integral in the paper (QAWO/QAWF for the Fourier integrals, QAGS/QAGP/QAGIU
/// elsewhere), with GSL's error estimate returned next to the value. Slow (~1 ms per value) and
/// independent of the FFT tables: tests hold the fast path against it.
#include "punchkit/kernel.hpp"
#include "punchkit/parameters.hpp"

namespace punchkit {

/// A value with an absolute error estimate.
struct Estimate {
    double value = 0.0;
    double error = 0.0;
};

/// F1(t) = -int_0^inf ([1 - L(u)] cos ut - e^{-u})/u du   (eq 2.2), computed as
/// -int_0^inf (1 - L - e^{-u})/u cos(ut) du + (1/2) ln(1 + t^2).
Estimate reference_F1(double t, double kappa);
/// F1'(t) = int_0^inf (1 - L(u)) sin(ut) du.
Estimate reference_dF1dt(double t, double kappa);
/// F2(t) = int_0^inf (1 - L) u cos(ut)/(u^2 + b^2) du with b = eps/mu  (eq 2.5: mu^2 int ... /(eps^2 + mu^2 u^2)).
Estimate reference_F2(double t, double kappa, double b);
/// F3(t) = int_0^inf (1 - L) b sin(ut)/(u^2 + b^2) du  (eq 2.5).
Estimate reference_F3(double t, double kappa, double b);
/// F4(s) = -int_0^inf e^{-y} ln|s + y| dy, the quadrature form of e^s Ei(-s) - ln|s| (eq 2.5).
Estimate reference_F4(double s);
/// The direct form of eq 2.3: K2 = int_0^inf [L(u)/u] (b^2 cos ut - b u sin ut)/(b^2 + u^2) du.
/// Its integrand decays like 1/u up to u ~ b, which QAWF resolves only for moderate b = eps/mu
/// (checked to 1e-13 for b <= 10); KernelValues.K2 of ReferenceKernel uses eq 2.4 instead.
Estimate reference_K2_direct(double t, double kappa, double b);
/// int_0^inf tanh(u)/u cos(ut) du (its closed form is ln coth(pi|t|/4)).
Estimate reference_tanh_transform(double t);

/// All kernel functions at one w by quadrature (F2, F3, K2 NaN when kl = 0, as in KernelTable).
/// K2 is assembled as F1 + F2 + F3 + F4 - ln(mu/eps) (eq 2.4); value.error holds the summed
/// quadrature error estimates of each field.
class ReferenceKernel {
public:
    explicit ReferenceKernel(const LayerParameters& p);
    KernelValues values(double w) const;
    KernelValues errors(double w) const;  ///< absolute error estimates for values(w)
    struct Result {
        KernelValues value, error;
    };
    Result evaluate(double w) const;

private:
    LayerParameters p_;
};

}  // namespace punchkit
