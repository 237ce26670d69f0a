#pragma once
/// \file spectrum_superposition.hpp
/// Assembly for a retardation spectrum. Every discretization here is linear in the kernel and acts on unknowns
/// (nodal Phi or modal phi_n) that do not depend on it, so the matrix of F = F1 + sum_i kl_i K2(mu_i) is
///   M = M_el + sum_i (M_i - M_el),
/// M_i the one-term matrix of term i with its own split (separable for mu_i >= 1, windowed below, each with its
/// own fine grid) and M_el the elastic one. Exact superposition of consistent discretizations: the error is the
/// sum of the terms' errors. The schemes' node choice (beta of the sine map) is fixed by the caller for all terms.
#include "punchkit/kernel.hpp"

namespace punchkit {

/// build(one-term kernel) -> matrix or scalar; kernel.term_count() >= 2.
template <class Build>
auto superpose_spectrum(const KernelTable& kernel, Build&& build) {
    const auto elastic = build(kernel.elastic_kernel());
    auto sum = elastic;
    for (int i = 0; i < kernel.term_count(); ++i) sum += build(kernel.term_kernel(i)) - elastic;
    return sum;
}

}  // namespace punchkit
