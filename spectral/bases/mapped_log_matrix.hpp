#pragma once
/// \file mapped_log_matrix.hpp
/// Product integration of ln|x(c') - x(c)| in the mapped variable (collocation of the flat punch, sine-mapped).
#include <Eigen/Dense>
#include <memory>

namespace punchkit {

/// L with sum_j L_kj f(c_j) = int_{-1}^{1} f(c') ln|x(c') - x(c_k)| dc' for the degree < n interpolant
/// f of values f(c_j) at the Gauss–Lobatto nodes: exact for the split logarithms, Gauss for A
/// (geometric). O(n^3) once per (n, beta) (one matrix product), cached; shared by all parameter sets.
std::shared_ptr<const Eigen::MatrixXd> sine_mapped_log_matrix(int n, double beta = 0.0);

}  // namespace punchkit
