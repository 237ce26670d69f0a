#pragma once
/// \file root_finding.hpp
/// Brent's method for a bracketed scalar root (f(lo), f(hi) of opposite signs).
#include <functional>

namespace punchkit {

/// Returns x in [lo, hi] with |x - root| <= rel_tol |x| (or an exact zero). Requires a sign change.
double brent_root(const std::function<double(double)>& f, double lo, double hi, double flo, double fhi,
                  double rel_tol = 2e-15, int max_iterations = 100);

}  // namespace punchkit
