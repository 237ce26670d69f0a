#include "punchkit/series.hpp"

#include "punchkit/errors.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/bases/edge_map.hpp"

namespace punchkit {

double Series::variable(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    return basis == Basis::mapped_chebyshev ? EdgeMap{beta}.c_of_x(x) : x;
}

double Series::operator()(double x) const {
    const double v = variable(x);
    return coefficients.empty() ? 0.0 : chebyshev_evaluate(coefficients, v);
}

}  // namespace punchkit
