#include "spectral/bases/gauss_rules.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <mutex>

namespace punchkit {
namespace {

// Golub–Welsch: nodes are eigenvalues of the Jacobi matrix, weights mu0 * (first eigenvector component)^2.
QuadratureRule golub_welsch(const Eigen::VectorXd& diag, const Eigen::VectorXd& off, double mu0) {
    const int n = static_cast<int>(diag.size());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) J(i, i) = diag(i);
    for (int i = 0; i + 1 < n; ++i) J(i, i + 1) = J(i + 1, i) = off(i);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
    QuadratureRule r;
    for (int i = 0; i < n; ++i) {
        r.node.push_back(es.eigenvalues()(i));
        const double v = es.eigenvectors()(0, i);
        r.weight.push_back(mu0 * v * v);
    }
    return r;
}

template <class Make>
const QuadratureRule& cached(std::map<int, QuadratureRule>& cache, int n, Make make) {
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(n);
    if (it == cache.end()) it = cache.emplace(n, make(n)).first;
    return it->second;
}

}  // namespace

const QuadratureRule& gauss_legendre(int n) {
    static std::map<int, QuadratureRule> cache;
    return cached(cache, n, [](int m) {
        Eigen::VectorXd d = Eigen::VectorXd::Zero(m), o(m > 1 ? m - 1 : 0);
        for (int i = 1; i < m; ++i) o(i - 1) = i / std::sqrt(4.0 * i * i - 1.0);
        QuadratureRule r = golub_welsch(d, o, 2.0);
        for (int i = 0; i < m / 2; ++i) {  // enforce exact symmetry
            const double x = 0.5 * (r.node[m - 1 - i] - r.node[i]);
            const double w = 0.5 * (r.weight[i] + r.weight[m - 1 - i]);
            r.node[i] = -x, r.node[m - 1 - i] = x;
            r.weight[i] = r.weight[m - 1 - i] = w;
        }
        if (m % 2) r.node[m / 2] = 0.0;
        return r;
    });
}

const QuadratureRule& gauss_laguerre(int n) {
    static std::map<int, QuadratureRule> cache;
    return cached(cache, n, [](int m) {
        Eigen::VectorXd d(m), o(m > 1 ? m - 1 : 0);
        for (int i = 0; i < m; ++i) d(i) = 2.0 * i + 1.0;
        for (int i = 1; i < m; ++i) o(i - 1) = i;
        return golub_welsch(d, o, 1.0);
    });
}

}  // namespace punchkit
