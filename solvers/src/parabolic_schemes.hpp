#pragma once
// The parabolic punch's two solvers at one n (parabolic_punch.cpp adds the error estimate and the choice).
#include "punchkit/parabolic_punch.hpp"

namespace punchkit {

/// The orthogonal-polynomial method (section 4): the system (4.14) in the sine modes, g0 from eq 4.7.
ParabolicPunchSolution solve_parabolic_orthogonal(const KernelTable& kernel, int n, Variant variant, bool indentation);
/// The sine-mapped scheme (docs/method.md §4): the x-derivative of the equation collocated in c.
ParabolicPunchSolution solve_parabolic_mapped(const KernelTable& kernel, int n, bool indentation);
/// The paper's normalization (a, gamma, e, g) from the rho = 1 solution.
void set_paper_normalization(ParabolicPunchSolution& s);

}  // namespace punchkit
