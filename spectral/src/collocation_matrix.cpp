#include "punchkit/collocation_matrix.hpp"

#include <cmath>
#include <string>

#include "punchkit/chebyshev.hpp"
#include "punchkit/errors.hpp"

namespace punchkit {

const char* to_string(Variant v) { return v == Variant::paper ? "paper" : "spectral"; }

Variant parse_variant(const std::string& s) {
    if (s == "paper") return Variant::paper;
    if (s == "spectral") return Variant::spectral;
    throw InvalidParameter("variant", s, "paper or spectral");
}

Eigen::MatrixXd flat_punch_matrix(const KernelTable& kernel, int n, Variant variant) {
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    const LayerParameters& p = kernel.parameters();
    const std::vector<double> x = chebyshev_nodes(n);
    Eigen::MatrixXd A = log_operator_matrix(n);
    if (variant == Variant::paper) {
        const double log_eps = std::log(p.eps);
        for (int k = 0; k < n; ++k)
            for (int j = k; j < n; ++j) {  // one lookup serves (k, j) and (j, k): w_jk = -w_kj
                const KernelTable::Pair f = kernel.F_pair(x[k] - x[j]);
                A(k, j) += log_eps + f.minus;
                if (j != k) A(j, k) += log_eps + f.plus;
            }
        return A;
    }
    // Spectral split: A_kj = (1 + kl - kl e^{(x_j - x_k)/mu}) Lg_kj + R(x_j - x_k).
    for (int k = 0; k < n; ++k)
        for (int j = k; j < n; ++j) {
            const double d = x[k] - x[j];  // = -(x_j - x_k) >= 0
            const KernelTable::Pair r = kernel.regular_pair(d);
            if (p.viscous()) {
                const double e = std::exp(-d / p.mu);  // e^{(x_j - x_k)/mu}
                A(k, j) *= 1.0 + p.kl - p.kl * e;
                if (j != k) A(j, k) *= 1.0 + p.kl - p.kl / e;
            }
            A(k, j) += r.minus;
            if (j != k) A(j, k) += r.plus;
        }
    return A;
}

}  // namespace punchkit
