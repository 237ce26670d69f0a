#pragma once
/// \file layer_symbol.hpp
/// The symbol of the layer kernel (paper, eq 1.3) and the pieces of it that the
/// transforms use. All functions are exact to a few ulps for every real u and
/// kappa in [1, 3]; none of them cancels catastrophically.

namespace punchkit {

/// L(u) = (2 kappa sinh 2u - 4u) / (2 kappa cosh 2u + kappa^2 + 1 + 4u^2)   (eq 1.3).
/// Odd in u; L(u) ~ 4 (kappa-1) u / (kappa+1)^2 at 0, L -> 1 as u -> infinity.
double layer_symbol(double u, double kappa);

/// 1 - L(|u|), evaluated without cancellation: for u > 0
/// 1 - L = e^{-2u} (2 kappa e^{-2u} + kappa^2 + (1+2u)^2) / (kappa (1 + e^{-4u}) + (kappa^2+1+4u^2) e^{-2u}),
/// which decays like (4u^2/kappa) e^{-2u}. Even in u.
double one_minus_layer_symbol(double u, double kappa);

/// L(u)/u, even and analytic in |Im u| < u0(kappa) (0.739 at kappa = 1, 1.19 at kappa = 3).
/// Value at u = 0: 4 (kappa - 1)/(kappa + 1)^2.
double layer_symbol_over_u(double u, double kappa);

/// r(u) = (L(u) - tanh u)/u: the symbol left after the half-space-like part tanh(u)/u
/// (whose cosine transform is ln coth(pi|t|/4)) is taken out. Even, analytic in the strip
/// |Im u| < u0(kappa), decays like 2 (1 - 2u^2/kappa) e^{-2u}/u.
double layer_symbol_remainder(double u, double kappa);

/// Distance u0 from the real axis of the nearest zero of 2 kappa cosh 2u + kappa^2 + 1 + 4u^2
/// (it lies on the imaginary axis: u = i y with 2 kappa cos 2y + kappa^2 + 1 = 4 y^2).
/// It sets the strip of analyticity of L(u)/u and the exponential decay rate of the kernel.
double layer_symbol_strip(double kappa);

}  // namespace punchkit
