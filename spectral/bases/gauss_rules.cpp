#include "spectral/bases/gauss_rules.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>
#include <mutex>
#include <utility>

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

template <class Rule, class Make>
const Rule& cached(std::map<int, Rule>& cache, int n, Make make) {
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(n);
    if (it == cache.end()) it = cache.emplace(n, make(n)).first;
    return it->second;
}

// P_n(x) and P_{n-1}(x) by the three-term recurrence, in long double.
std::pair<long double, long double> legendre_pair(int n, long double x) {
    long double p = 1.0L, q = 0.0L;  // P_j, P_{j-1}
    for (int j = 1; j <= n; ++j) {
        const long double next = ((2.0L * j - 1.0L) * x * p - (j - 1.0L) * q) / j;
        q = p, p = next;
    }
    return {p, q};
}

}  // namespace

// Newton's method on P_n(cos theta) in theta, in long double, from theta_k = pi (k + 3/4)/(n + 1/2) (Tricomi): with
// theta, 1 - x^2 = sin^2 theta carries no cancellation at the edges, and w = 2/((1 - x^2) P_n'^2) with
// P_n' = n (P_{n-1} - x P_n)/sin^2 theta (the x P_n term keeps the weight insensitive to the node's last bits).
// O(n^2): Golub–Welsch with Eigen's dense eigensolver was O(n^3) (44 ms at n = 383, set up once per N by the parabolic
// punch's sine-mapped rows) and less accurate (weights off by 2e-11 at n = 256, 1e-10 at 512; nodes by 3e-15). Against
// GSL's precomputed tables: nodes to 1.1e-16, weights to 2.7e-15 (test GaussRules.LegendreMatchesGslsTables).
const ExtendedQuadratureRule& gauss_legendre_extended(int n) {
    static std::map<int, ExtendedQuadratureRule> cache;
    return cached(cache, n, [](int m) {
        ExtendedQuadratureRule r{std::vector<long double>(m), std::vector<long double>(m)};
        const long double pi = 3.141592653589793238462643383279502884L;
        for (int k = 0; k < (m + 1) / 2; ++k) {
            long double theta = pi * (k + 0.75L) / (m + 0.5L);
            for (int it = 0; it < 20; ++it) {  // quadratic: 4-6 steps; near the edges theta is known to ~eps/sin theta only
                const long double x = std::cos(theta), s = std::sin(theta);
                const auto [p, q] = legendre_pair(m, x);
                const long double step = p * s / (m * (q - x * p));  // P_n / (sin theta P_n'(x))
                theta += step;
                if (std::fabs(step) <= 4.0L * LDBL_EPSILON * std::max(theta, 1.0L / s)) break;
            }
            const long double c = std::cos(theta), s = std::sin(theta);
            const auto [p, q] = legendre_pair(m, c);
            const long double d = m * (q - c * p);  // sin^2 theta P_n'(x)
            const long double x = 2 * k + 1 == m ? 0.0L : c;
            r.node[k] = -x, r.node[m - 1 - k] = x;
            r.weight[k] = r.weight[m - 1 - k] = 2.0L * s * s / (d * d);
        }
        return r;
    });
}

const QuadratureRule& gauss_legendre(int n) {
    static std::map<int, QuadratureRule> cache;
    return cached(cache, n, [](int m) {
        const ExtendedQuadratureRule& e = gauss_legendre_extended(m);
        QuadratureRule r{std::vector<double>(m), std::vector<double>(m)};
        for (int k = 0; k < m; ++k) r.node[k] = static_cast<double>(e.node[k]), r.weight[k] = static_cast<double>(e.weight[k]);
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
