#include "spectral/assembly/extended_parabolic_system.hpp"

#include <fftw3.h>
#include <omp.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>
#include <vector>

#include "punchkit/errors.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/detail/fftw_plan.hpp"
#include "spectral/detail/parallel_policy.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"
#include "spectral/kernel/extended_viscous_table.hpp"

namespace punchkit {

bool parabolic_system_is_extended(const LayerParameters& p, Variant variant, int n) {
    return long_double_is_extended() && variant == Variant::spectral && !has_windowed_term(p) && p.eps < fine_grid_eps_max &&
           n <= extended_parabolic_max_n;
}

#if PUNCHKIT_HAVE_FFTW3L
namespace {

constexpr long double pi = extended_pi;
constexpr int transform_cols = extended_parabolic_max_n;  // every n up to it reads the same transform
constexpr int psi_chunks = 64;  // rows per chunk ~q/128: the long bands (small i) spread over several chunks

// q: at least extended_points_per_eps/eps points per direction, and what extended_parabolic_max_n modes need
// (coefficient_grid_size). The kernel is analytic in |Im w| < ~2 eps, so the midpoint rule's aliasing falls like
// exp(-c q eps): at kappa = 1, eps = 0.0101 (mu 10, kl 100; elastic) a, gamma, e, g moved by 5e-10, 1.8e-12, 2e-14 at
// q eps = 8.7, 10.3, 11.6 against q eps = 20.7, and from 13.1 on by ~1e-14 (their long double rounding); 14 keeps
// a margin (q = 1458 at eps = 0.0101 where the double assembly's 16/eps + 25% took 2048, 2x the samples).
constexpr double extended_points_per_eps = 14.0;
int grid_size(const LayerParameters& p) {
    const int thin = smooth_transform_size(static_cast<int>(std::ceil(extended_points_per_eps / p.eps)));
    return std::max(thin, coefficient_grid_size(transform_cols, true));
}

// H (the derivative rows) and F_reg = F1 + kl [W - expm1(s) ln eps] (g's kernel, parabolic_system.cpp spectral_moment)
// at t_k = k extended_grid_step, k = -K..K (index k + K): |w| = eps |t| <= 2 with the stencils' reach.
struct NodeArrays {
    long K;
    std::vector<long double> h, f;
};
// A wake's long double table with its weights kl and kl/mu (a spectrum's terms sum: the kernel is linear in them).
struct Wake {
    long double kl, k;
    std::shared_ptr<const ExtendedViscousTable> table;
};
std::vector<Wake> wakes_of(const KernelTable& kernel) {
    const LayerParameters& p = kernel.parameters();
    std::vector<Wake> wakes;
    for (const ViscousTerm& t : p.terms())
        wakes.push_back({static_cast<long double>(t.kl), static_cast<long double>(t.kl) / static_cast<long double>(t.mu),
                         ExtendedViscousTable::shared(p.kappa, p.eps, t.mu, kernel.w_max() / p.eps)});
    return wakes;
}
NodeArrays node_arrays(const KernelTable& kernel) {
    const LayerParameters& p = kernel.parameters();
    const long double eps = p.eps, log_eps = logl(eps);
    const std::shared_ptr<const ExtendedElasticTable> elastic = ExtendedElasticTable::shared(p.kappa);
    const std::vector<Wake> wakes = wakes_of(kernel);
    NodeArrays a;
    // A stencil at t <= 2/eps reads nodes up to floor(t/h) + 7; the viscous tables hold ceil(t_max/h) + 14 (t_max = w_max/eps,
    // w_max >= 2), so this K stays inside them whatever the rounding of 2/(eps h).
    a.K = static_cast<long>(ceill(2.0L / eps / extended_grid_step)) + extended_stencil_points / 2 + 1;
    a.h.resize(2 * a.K + 1), a.f.resize(2 * a.K + 1);
    for (long j = -a.K; j <= a.K; ++j) {
        const long double f1 = elastic->F1_node(j);
        long double h = -elastic->F1_derivative_node(j) / eps, f = f1;
        for (const Wake& w : wakes) {
            const long double v = w.table->W_node(j), e = expm1l(j * extended_grid_step / w.table->c());
            h -= w.k * (v - f1 - log_eps - e * log_eps);
            f += w.kl * (v - e * log_eps);
        }
        a.h[j + a.K] = h, a.f[j + a.K] = f;
    }
    return a;
}

// Per-thread batches of in-place transforms over rows [first, end) of the q x q array (row-major), or columns.
struct Batches {
    std::vector<std::unique_ptr<FftwlPlan>> plans;
};
Batches batches(long double* x, int q, int count, bool rows, int threads) {
    Batches b;
    const fftwl_r2r_kind kind = rows ? FFTW_RODFT10 : FFTW_REDFT10;
    for (int t = 0; t < threads; ++t) {
        const int first = count * t / threads, end = count * (t + 1) / threads;
        if (end == first) continue;
        const int howmany = end - first, stride = rows ? 1 : q, dist = rows ? q : 1;
        long double* at = x + (rows ? static_cast<long>(first) * q : first);
        b.plans.push_back(std::make_unique<FftwlPlan>([&] {
            return fftwl_plan_many_r2r(1, &q, howmany, at, nullptr, stride, dist, at, nullptr, stride, dist, &kind,
                                       FFTW_ESTIMATE);
        }));
    }
    return b;
}

// What a layer's solves at every n share: H/pi's coefficients C ((transform_cols + 1) x transform_cols) and g's kernel
// Psi on the q angles.
struct LayerTransform {
    ExtendedMatrix C;
    std::vector<long double> psi;
};

// Psi(tau_j) + pi ln(2 eps) (parabolic_system.cpp, spectral_moment, folded) from the F_reg samples h (pi/q) F_reg(x_j -
// x_i) already summed in psi, plus the log potential of each term's e^{-x/mu}: kl [pi ln 2 - pi e^{tau/mu} L(tau)].
void finish_psi(const LayerParameters& p, const std::vector<long double>& c, std::vector<long double>& psi) {
    const int q = static_cast<int>(psi.size());
    const long double fold = pi * logl(2.0L * static_cast<long double>(p.eps));
    for (long double& v : psi) v += fold;
    for (const ViscousTerm& term : p.terms()) {
        const long double z = 1.0L / static_cast<long double>(term.mu), kl = term.kl, i0_minus_one = bessel_i0_minus_one(z);
        const std::vector<long double> b = exponential_chebyshev_coefficients_extended(60, z);
        for (int j = 0; j < q; ++j) {
            long double S = 0.0L, t_prev = 1.0L, t = c[j];  // T_m(c_j) by the recurrence
            for (std::size_t m = 1; m < b.size(); ++m) {
                S += b[m] * t / static_cast<long double>(m);
                const long double next = 2.0L * c[j] * t - t_prev;
                t_prev = t, t = next;
            }
            psi[j] += kl * wake_log_potential(c[j], z, i0_minus_one, S);
        }
    }
}

// The midpoint angles' cosines and sines, in long double.
struct Angles {
    std::vector<long double> c, s;
};
Angles midpoint_angles(int q) {
    Angles a{std::vector<long double>(q), std::vector<long double>(q)};
    for (int j = 0; j < q; ++j) {
        const long double th = pi * (j + 0.5L) / q;
        a.c[j] = cosl(th), a.s[j] = sinl(th);
    }
    return a;
}
long double& at(std::vector<long double>& v, int q, int i, int j) { return v[static_cast<std::size_t>(i) * q + j]; }

// Samples X(i, j) = H(c_j - c_i) s_j (q x q, row-major) and Psi's sum of h F_reg(x_i - x_j) (returned). One stencil at
// t = (c_i - c_j)/eps >= 0 gives H(+-w): the four samples (i, j), (j, i), (q-1-j, q-1-i), (q-1-i, q-1-j) of row i's
// band j in [i, q-1-i] (c_{q-1-k} = -c_k), and F_reg(+-w) for Psi at i, j and their mirrors. Row i's band goes to rows i
// and q-1-i of X, its transposed samples to those rows of T, and reach the rest of X by a transpose in cache-sized
// blocks afterwards (as kernel_coefficient_matrix: strided writes cost more than the samples).
std::vector<long double> sample(const NodeArrays& a, const Angles& g, long double eps, std::vector<long double>& X, int threads) {
    const int q = static_cast<int>(g.c.size());
    std::vector<long double> T(X.size());
    const long double inv_eps = 1.0L / eps, h = pi / q;
    const long double* H = a.h.data() + a.K;  // H[k] = H(t_k)
    const long double* F = a.f.data() + a.K;
    // Psi's sums per fixed chunk of rows, added in chunk order: the same bits at any thread count and schedule.
    const int half = (q + 1) / 2, chunks = std::min(half, psi_chunks);
    std::vector<std::vector<long double>> psi(chunks, std::vector<long double>(q, 0.0L));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads > 1)
    for (int chunk = 0; chunk < chunks; ++chunk) {
        std::vector<long double>& own = psi[chunk];
        for (int i = half * chunk / chunks; i < half * (chunk + 1) / chunks; ++i)
            for (int j = i; j <= q - 1 - i; ++j) {
                const ExtendedStencil st = extended_stencil((g.c[i] - g.c[j]) * inv_eps);
                long double h_plus = 0.0L, h_minus = 0.0L, f_plus = 0.0L, f_minus = 0.0L;
                for (int m = 0; m < extended_stencil_points; ++m) {  // node -(first + m) for -t
                    const long k = st.first + m;
                    h_plus += st.weight[m] * H[k], h_minus += st.weight[m] * H[-k];
                    f_plus += st.weight[m] * F[k], f_minus += st.weight[m] * F[-k];
                }
                at(X, q, i, j) = h_minus * g.s[j];  // w = c_j - c_i <= 0
                at(T, q, i, j) = h_plus * g.s[i];   // X(j, i)
                at(X, q, q - 1 - i, q - 1 - j) = h_plus * g.s[j];
                at(T, q, q - 1 - i, q - 1 - j) = h_minus * g.s[i];  // X(q-1-j, q-1-i)
                own[i] += h * f_plus;  // Psi(tau_i) gets F(x_i - x_j) = F(+d), Psi(tau_j) F(-d); the mirror pair likewise
                if (j != i) own[j] += h * f_minus;
                if (i + j != q - 1) {
                    own[q - 1 - j] += h * f_plus;
                    if (j != i) own[q - 1 - i] += h * f_minus;
                }
            }
    }
    constexpr int block = 64;  // row r of X holds the band [min(r, q-1-r), max(r, q-1-r)]; the rest is X(r, b) = T(b, r)
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads > 1)
    for (int rb = 0; rb < q; rb += block)
        for (int bb = 0; bb < q; bb += block)
            for (int r = rb; r < std::min(q, rb + block); ++r) {
                const int lo = std::min(r, q - 1 - r), hi = std::max(r, q - 1 - r), end = std::min(q, bb + block);
                for (int b = bb; b < std::min(lo, end); ++b) at(X, q, r, b) = at(T, q, b, r);
                for (int b = std::max(bb, hi + 1); b < end; ++b) at(X, q, r, b) = at(T, q, b, r);
            }
    for (int t = 1; t < chunks; ++t)
        for (int j = 0; j < q; ++j) psi[0][j] += psi[t][j];
    return std::move(psi[0]);
}

// C_mn = int int H(cos th - cos psi) sin th v_m(psi) u_n(th) / pi (kernel_coefficient_matrix, in long double): the
// samples' RODFT10 along th, then REDFT10 along psi for the kept columns; and Psi from the same stencils.
LayerTransform layer_transform(const KernelTable& kernel) {
    const LayerParameters& p = kernel.parameters();
    const int q = grid_size(p), rows = transform_cols + 1;
    const int threads = q >= detail::parallel_min_row_n ? omp_get_max_threads() : 1;
    const Angles g = midpoint_angles(q);
    std::vector<long double> X(static_cast<std::size_t>(q) * q);
    LayerTransform out{ExtendedMatrix(rows, transform_cols), sample(node_arrays(kernel), g, p.eps, X, threads)};
    finish_psi(p, g.c, out.psi);
    const Batches by_row = batches(X.data(), q, q, true, threads), by_col = batches(X.data(), q, transform_cols, false, threads);
#pragma omp parallel for schedule(static, 1) num_threads(threads) if (threads > 1)
    for (int t = 0; t < static_cast<int>(by_row.plans.size()); ++t) by_row.plans[t]->execute();
#pragma omp parallel for schedule(static, 1) num_threads(threads) if (threads > 1)
    for (int t = 0; t < static_cast<int>(by_col.plans.size()); ++t) by_col.plans[t]->execute();
    const long double h2 = (pi / q) * (pi / q) / 4.0L, un = sqrtl(2.0L / pi);
    for (int n = 1; n <= transform_cols; ++n)
        for (int m = 0; m < rows; ++m) out.C(m, n - 1) = h2 * (m == 0 ? 1.0L / sqrtl(pi) : un) * un * at(X, q, m, n - 1) / pi;
    return out;
}

std::shared_ptr<const LayerTransform> shared_layer_transform(const KernelTable& kernel) {
    const LayerParameters& p = kernel.parameters();
    static std::mutex m;
    static std::map<std::tuple<double, double, std::vector<std::pair<double, double>>>, std::shared_ptr<const LayerTransform>> cache;
    std::vector<std::pair<double, double>> terms;
    for (const ViscousTerm& t : p.terms()) terms.emplace_back(t.kl, t.mu);
    const auto key = std::make_tuple(p.kappa, p.eps, terms);
    return detail::shared_cached(cache, m, key, [&] { return std::make_shared<const LayerTransform>(layer_transform(kernel)); }, 4);
}

// sum_i (kl_i/mu_i) E' a E (mu_i) in long double (parabolic_system.cpp, separable_log_product: the same factors and sizes).
ExtendedMatrix log_part(int n, const LayerParameters& p) {
    const int mid = n + 40;
    const Eigen::SparseMatrix<long double> a = log_coefficient_matrix_sparse_extended(mid + 1, mid);
    ExtendedMatrix L = ExtendedMatrix::Zero(n + 1, n);
    for (const ViscousTerm& t : p.terms()) {
        const long double z = 1.0L / static_cast<long double>(t.mu), k = static_cast<long double>(t.kl) * z;
        const Eigen::SparseMatrix<long double> E = sine_exponential_multiplier_sparse_extended(mid, n, z);
        const Eigen::SparseMatrix<long double> Ep = cosine_exponential_multiplier_sparse_extended(n + 1, mid + 1, z);
        const Eigen::SparseMatrix<long double> product = Ep * (a * E);
        L += k * ExtendedMatrix(product);
    }
    return L;
}

}  // namespace

ExtendedMatrix extended_parabolic_system_matrix(const KernelTable& kernel, int n) {
    const LayerParameters& p = kernel.parameters();
    if (!parabolic_system_is_extended(p, Variant::spectral, n))
        throw NumericalFailure("extended_parabolic_system_matrix: no long double assembly here (it needs eps < 0.2, every "
                               "mu_i >= 1, n <= 512 and long double wider than double)");
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    ExtendedMatrix M = shared_layer_transform(kernel)->C.topLeftCorner(n + 1, n);
    if (p.viscous()) M += log_part(n, p);
    return M;
}

double extended_parabolic_indentation_kernel_sum(const KernelTable& kernel, const Eigen::Matrix<long double, Eigen::Dynamic, 1>& phi) {
    const int n = static_cast<int>(phi.size());
    if (!parabolic_system_is_extended(kernel.parameters(), Variant::spectral, n))
        throw NumericalFailure("extended_parabolic_indentation_kernel_sum: no long double assembly here");
    const std::vector<long double>& psi = shared_layer_transform(kernel)->psi;
    const int q = static_cast<int>(psi.size());
    // (1/pi) sum_j (pi/q) phi(cos th_j) sin th_j Psi_j, phi(cos th) = sqrt(2/pi) sum_k phi_k sin(k th) (sines by the
    // recurrence sin((k+1) th) = 2 cos th sin(k th) - sin((k-1) th))
    long double sum = 0.0L;
    for (int j = 0; j < q; ++j) {
        const long double th = pi * (j + 0.5L) / q, c2 = 2.0L * cosl(th), s1 = sinl(th);
        long double f = 0.0L, previous = 0.0L, current = s1;
        for (int k = 0; k < n; ++k) {
            f += phi(k) * current;
            const long double next = c2 * current - previous;
            previous = current, current = next;
        }
        sum += f * s1 * psi[j];
    }
    return static_cast<double>(sum * sqrtl(2.0L / pi) / q);
}

#else
ExtendedMatrix extended_parabolic_system_matrix(const KernelTable&, int) {
    throw NumericalFailure("punchkit was built without FFTW's long double library (fftw3l)");
}
double extended_parabolic_indentation_kernel_sum(const KernelTable&, const Eigen::Matrix<long double, Eigen::Dynamic, 1>&) {
    throw NumericalFailure("punchkit was built without FFTW's long double library (fftw3l)");
}
#endif

}  // namespace punchkit
