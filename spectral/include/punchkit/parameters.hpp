#pragma once
/// \file parameters.hpp
/// Dimensionless parameters of the layer kernel (paper, section 2).
#include <string>

namespace punchkit {

/// Parameters of the integral equation (2.4).
///  - kappa = 3 - 4 nu, in [1, 3]         (eq 1.3)
///  - eps   = h / a in (0, 1e12]           relative layer thickness
///  - mu    = lambda V / a in (0, 1e15]    relative wake length
///  - kl    = k lambda in [0, 1e12]        viscous weight; the paper's example
///                                         lambda/beta = 1001 gives kl = 1000
struct LayerParameters {
    double kappa = 1.8;
    double eps = 0.25;
    double mu = 600.0;
    double kl = 1000.0;

    /// Throws InvalidParameter (naming the field) when a value is out of range.
    void validate() const;
    /// True when the viscous part K2 enters the kernel (kl > 0).
    bool viscous() const noexcept { return kl > 0.0; }
    std::string describe() const;
};

}  // namespace punchkit
