#include "spectral/assembly/extended_flat_matrix.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "punchkit/errors.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/detail/fftw_plan.hpp"
#include "spectral/detail/parallel_policy.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"
#include "spectral/kernel/extended_viscous_table.hpp"

namespace punchkit {
#if PUNCHKIT_HAVE_FFTW3L
namespace {

std::vector<long double> angles(int n) {
    std::vector<long double> t(n);
    for (int i = 0; i < n; ++i) t[i] = extended_pi * (i + 0.5L) / n;
    return t;
}

// log_operator_matrix (chebyshev.hpp) in long double: Lg_kj = ln 2 + S(|j - k|) + S(j + k + 1), S(d) = sum_{m=1}^{n-1}
// cos(pi m d/n)/m from one REDFT00.
ExtendedMatrix log_rows(int n) {
    std::vector<long double> x(n + 1, 0.0L), S(n + 1, 0.0L);
    for (int m = 1; m < n; ++m) x[m] = 1.0L / m;
    if (n >= 2) {
        FftwlPlan([&] { return fftwl_plan_r2r_1d(n + 1, x.data(), S.data(), FFTW_REDFT00, FFTW_ESTIMATE); }).execute();
        for (long double& v : S) v *= 0.5L;
    }
    ExtendedMatrix L(n, n);
    const long double ln2 = logl(2.0L);
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
            const int d = j + k + 1;
            L(k, j) = ln2 + S[std::abs(j - k)] + S[d <= n ? d : 2 * n - d];
        }
    return L;
}

}  // namespace

#endif

bool flat_matrix_is_extended(const LayerParameters& p, double l, Variant variant, int n) {
    return long_double_is_extended() && variant == Variant::spectral && !has_windowed_term(p) && uses_fine_grid(p, l) &&
           n <= extended_flat_max_n;
}

#if PUNCHKIT_HAVE_FFTW3L
// As flat_punch_matrix's spectral split on the fine grid (collocation_matrix.cpp): A_kj = (1 + kl - kl e^{l (x_j -
// x_k)/mu}) Lg_kj, and row k adds (N/M) sum_q c_q ell_i(y_q) on the M zeros y_q of T_M (two DCTs per row), where with
// v = y_q - x_k, t = l v/eps, s = l v/mu
//   c_q = ln(eps/l) + F1(t) + kl [W(t) - expm1(s) ln(eps/l)]
// (R(l v) + ln l (kl e^s - 1 - kl), R = ln eps + F1 + kl (W - expm1(s) ln eps): extended_viscous_table.hpp). A
// spectrum sums its terms' kl parts: the superposition of the one-term matrices (spectrum_superposition.hpp), whose
// fine grids are all this one (fine_grid_size has no mu term from mu = 1 on), in one pass.
ExtendedMatrix extended_flat_punch_matrix(const KernelTable& kernel, int n, double l) {
    require_contact_zone(kernel, l);
    const LayerParameters& p = kernel.parameters();
    if (!flat_matrix_is_extended(p, l, Variant::spectral, n))
        throw NumericalFailure("extended_flat_punch_matrix: no long double assembly here (it needs eps/l < 0.2, every "
                               "mu_i >= 1, n <= 1024 and long double wider than double)");
    const std::shared_ptr<const ExtendedElasticTable> table = ExtendedElasticTable::shared(p.kappa);
    struct Wake {
        long double kl;
        std::shared_ptr<const ExtendedViscousTable> table;
    };
    std::vector<Wake> wakes;
    for (const ViscousTerm& t : p.terms())
        wakes.push_back({t.kl, ExtendedViscousTable::shared(p.kappa, p.eps, t.mu, kernel.w_max() / p.eps)});
    const int m = fine_grid_size(n, p.eps / l, HUGE_VAL);
    const std::vector<long double> theta = angles(n), psi = angles(m);
    std::vector<long double> x(n), y(m);
    for (int k = 0; k < n; ++k) x[k] = cosl(theta[k]);
    for (int q = 0; q < m; ++q) y[q] = cosl(psi[q]);
    const long double log_ratio = logl(static_cast<long double>(p.eps) / l);
    const long double scale = static_cast<long double>(l) / p.eps;
    const bool viscous = !wakes.empty();
    ExtendedMatrix A = log_rows(n);
    // The log rows' coefficient 1 - sum_i kl_i expm1(s_i), s_i = t/c_i with the table's c (extended_viscous_table.hpp);
    // at -s from the same expm1: expm1(-s) = -e/(1 + e), e = expm1(s).
    if (viscous) {
#pragma omp parallel for schedule(dynamic, 8) if (n >= detail::parallel_min_lookup_n)
        for (int k = 0; k < n; ++k)
            for (int j = k; j < n; ++j) {
                long double plus = 1.0L, minus = 1.0L;
                for (const Wake& w : wakes) {
                    const long double e = expm1l(scale * (x[j] - x[k]) / w.table->c());
                    plus -= w.kl * e, minus += w.kl * e / (1.0L + e);
                }
                A(k, j) *= plus;
                if (j != k) A(j, k) *= minus;
            }
    }
    // c_q as one function of t on the tables' grid: z_k = ln(eps/l) + F1(t_k) + kl [W(t_k) - expm1(t_k/c) ln(eps/l)],
    // analytic (F1's and W's nearest singularities at t = +-2i), so one 14-point stencil per sample (not F1's
    // logarithms, W's stencil and an expm1 per sample: 3x the cost).
    const long K = static_cast<long>(ceill(2.0L * scale / extended_grid_step)) + extended_stencil_points;
    std::vector<long double> z(2 * K + 1);
    for (long k = -K; k <= K; ++k) {
        long double v = log_ratio + table->F1_node(k);
        for (const Wake& w : wakes)
            v += w.kl * (w.table->W_node(k) - expm1l(k * extended_grid_step / w.table->c()) * log_ratio);
        z[k + K] = v;
    }
    // Row k's sample at y_q (t = l (y_q - x_k)/eps) and, from the same stencil, row n-1-k's at y_{m-1-q} = -y_q (at -t:
    // the nodes mirrored, x_{n-1-k} = -x_k).
    auto samples = [&](int k, long double* own, long double* mirrored) {
        for (int q = 0; q < m; ++q) {
            const ExtendedStencil st = extended_stencil(scale * (y[q] - x[k]));
            const long double* node = z.data() + (st.first + K);
            const long double* back = z.data() + (K - st.first);  // node -(first + j) at back[-j]
            long double even = 0.0L, odd = 0.0L, even_m = 0.0L, odd_m = 0.0L;  // two chains each: x87 adds are latency-bound
            for (int j = 0; j < extended_stencil_points; j += 2) {
                even += st.weight[j] * node[j], odd += st.weight[j + 1] * node[j + 1];
                if (mirrored) even_m += st.weight[j] * back[-j], odd_m += st.weight[j + 1] * back[-j - 1];
            }
            own[q] = even + odd;
            if (mirrored) mirrored[m - 1 - q] = even_m + odd_m;
        }
    };
    struct Workspace {  // per thread; planned here, outside the parallel region (a failed plan throws)
        std::vector<long double> c, v, head, r, mirrored;
        std::unique_ptr<FftwlPlan> to_cos, to_nodes;
    };
    std::vector<Workspace> ws(omp_get_max_threads());
    for (Workspace& w : ws) {
        w.c.resize(m), w.v.resize(m), w.head.resize(n), w.r.resize(n), w.mirrored.resize(m);
        w.to_cos = std::make_unique<FftwlPlan>(
            [&] { return fftwl_plan_r2r_1d(m, w.c.data(), w.v.data(), FFTW_REDFT10, FFTW_ESTIMATE); });
        w.to_nodes = std::make_unique<FftwlPlan>(
            [&] { return fftwl_plan_r2r_1d(n, w.head.data(), w.r.data(), FFTW_REDFT01, FFTW_ESTIMATE); });
    }
    auto add_row = [&](Workspace& w, int k) {  // row k += the fine-grid rows of the samples in w.c
        w.to_cos->execute();  // v_j = 2 sum_q c_q cos(j psi_q)
        for (int j = 0; j < n; ++j) w.head[j] = 0.5L * w.v[j];
        w.to_nodes->execute();  // r_i = head_0 + 2 sum_j head_j cos(j theta_i)
        for (int i = 0; i < n; ++i) A(k, i) += w.r[i] / m;
    };
    // Rows k < n/2 and their mirrors n-1-k: an elastic kernel is even, so A(n-1-k, n-1-i) = A(k, i) (copied below); the
    // wake's is not, so the mirrored row gets its own samples from the same stencils.
    const double work = static_cast<double>(viscous ? n : (n + 1) / 2) * m;  // long double samples: work-sized threads
#pragma omp parallel if (work >= 0.5 * detail::parallel_min_samples)
    {
        Workspace& w = ws[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 4)
        for (int k = 0; k < (n + 1) / 2; ++k) {
            const bool mirror = viscous && n - 1 - k != k;
            samples(k, w.c.data(), mirror ? w.mirrored.data() : nullptr);
            add_row(w, k);
            if (!mirror) continue;
            std::copy(w.mirrored.begin(), w.mirrored.end(), w.c.begin());
            add_row(w, n - 1 - k);
        }
    }
    if (!viscous)
        for (int k = 0; k < n / 2; ++k) A.row(n - 1 - k) = A.row(k).reverse();
    return A;
}

#else
ExtendedMatrix extended_flat_punch_matrix(const KernelTable&, int, double) {
    throw NumericalFailure("punchkit was built without FFTW's long double library (fftw3l)");
}
#endif

}  // namespace punchkit
