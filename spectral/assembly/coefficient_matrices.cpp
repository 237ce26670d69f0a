#include "spectral/assembly/coefficient_matrices.hpp"

#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>

#include <omp.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>
#include <vector>

#include "spectral/detail/fftw_plan.hpp"
#include "spectral/detail/gsl_calls.hpp"
#include "punchkit/errors.hpp"
#include "spectral/detail/parallel_policy.hpp"
#include "spectral/detail/shared_cache.hpp"

namespace punchkit {

namespace {

// The transforms' plans: for each of nt threads, its chunk of the RODFT10 rows and of the REDFT10 columns of the
// row-major q x q array x (in place; FFTW_ESTIMATE does not touch the data). Made outside the parallel region:
// a failed plan throws.
struct BatchPlans {
    std::vector<FftwPlan> rows, cols;
};

BatchPlans make_batch_plans(double* x, int q, int cols, int nt) {
    auto chunk = [nt](int total, int t, int& first, int& count) {
        first = static_cast<int>(static_cast<long>(total) * t / nt);
        count = static_cast<int>(static_cast<long>(total) * (t + 1) / nt) - first;
    };
    const fftw_r2r_kind sine = FFTW_RODFT10, cosine = FFTW_REDFT10;
    BatchPlans b{std::vector<FftwPlan>(nt), std::vector<FftwPlan>(nt)};
    for (int t = 0; t < nt; ++t) {
        int r0, nr, c0, nc;
        chunk(q, t, r0, nr);
        chunk(cols, t, c0, nc);
        double* rp = x + static_cast<std::size_t>(r0) * q;
        double* cp = x + c0;
        if (nr > 0)
            b.rows[t] = FftwPlan([&] {
                return fftw_plan_many_r2r(1, &q, nr, rp, nullptr, 1, q, rp, nullptr, 1, q, &sine, FFTW_ESTIMATE);
            });
        if (nc > 0)
            b.cols[t] = FftwPlan([&] {
                return fftw_plan_many_r2r(1, &q, nc, cp, nullptr, q, 1, cp, nullptr, q, 1, &cosine, FFTW_ESTIMATE);
            });
    }
    return b;
}

// Planning (even FFTW_ESTIMATE) costs more than the small transforms of a sweep's solves, so the plans for the
// thread's reused work array are kept per thread, keyed on everything a plan depends on (the array's address
// too: a plan is bound to it). A kept plan is the one a new planning would make (the same problem and flags).
const BatchPlans& kept_batch_plans(double* x, int q, int cols, int nt) {
    using Key = std::tuple<const double*, int, int, int>;
    thread_local std::map<Key, BatchPlans> kept;
    const Key key{x, q, cols, nt};
    auto it = kept.find(key);
    if (it != kept.end()) return it->second;
    if (kept.size() >= 16) kept.clear();
    return kept.emplace(key, make_batch_plans(x, q, cols, nt)).first->second;
}

// cos and sin of the midpoint angles pi (i + 1/2)/q, shared per q: every solve's assembly needs them.
struct MidpointAngles {
    std::vector<double> c, s;
};
std::shared_ptr<const MidpointAngles> midpoint_angles(int q) {
    static std::mutex m;
    static std::map<int, std::shared_ptr<const MidpointAngles>> cache;
    return detail::shared_cached(cache, m, q, [q] {
        auto a = std::make_shared<MidpointAngles>();
        a->c.resize(q), a->s.resize(q);
        for (int i = 0; i < q; ++i) {
            const double ang = M_PI * (i + 0.5) / q;
            a->c[i] = std::cos(ang);
            a->s[i] = std::sin(ang);
        }
        return std::shared_ptr<const MidpointAngles>(std::move(a));
    }, 64);
}

}  // namespace

Eigen::MatrixXd kernel_coefficient_matrix(const PairKernel& k, int rows, int cols, int q) {
    const PairKernelRow row = [&k](int, const double* abs_w, int count, KernelTable::Pair* out) {
        for (int m = 0; m < count; ++m) out[m] = k(abs_w[m]);
    };
    return kernel_coefficient_matrix(row, rows, cols, q);
}

Eigen::MatrixXd kernel_coefficient_matrix(const PairKernelRow& k, int rows, int cols, int q) {
    if (q < rows || q < cols) throw InvalidParameter("q", q, ">= the number of rows and columns");
    // Sample X(i, j) = k(cos theta_j - cos psi_i) sin theta_j on the midpoint grid (same angles in both directions,
    // c_{q-1-i} = -c_i): w_ij = -w_ji, and (i, j) and its mirror (q-1-j, q-1-i) have the same w (to rounding), so one
    // pair lookup fills four samples. Row i < q/2 looks up its band j in [i, q-1-i] and fills rows i and q-1-i of X
    // there; the transposed samples go to rows i and q-1-i of L and reach the rest of X by a transpose in cache-sized
    // blocks afterwards (strided writes would dominate otherwise).
    const std::shared_ptr<const MidpointAngles> angles = midpoint_angles(q);
    const std::vector<double>&c = angles->c, &s = angles->s;
    // The q^2 work arrays are kept per thread between calls: fresh pages cost more than the
    // transform itself on this kind of machine (page faults).
    const std::size_t qq = static_cast<std::size_t>(q) * q;
    // Kept only up to reuse_limit doubles each (q ~ 1450, 2 x 17 MB): a large-n solve's buffers (2 x 210 MB at
    // n = 4096) are released when it returns rather than held by the thread for the process's life.
    constexpr std::size_t reuse_limit = std::size_t(1) << 21;
    thread_local std::vector<double> bx, bl;
    for (auto* b : {&bx, &bl})
        if (b->size() < qq) b->resize(qq);
    struct Release {
        std::size_t size;
        ~Release() {
            if (size > reuse_limit) bx = std::vector<double>(), bl = std::vector<double>();
        }
    } release{qq};
    struct View {
        double* p;
        double* get() const { return p; }
    } X{bx.data()}, L{bl.data()};
    auto at = [q](double* v, int i, int j) -> double& { return v[static_cast<std::size_t>(i) * q + j]; };
#pragma omp parallel if (q >= detail::parallel_min_lookup_n)
    {
        std::vector<double> abs_w(q);
        std::vector<KernelTable::Pair> v(q);
#pragma omp for schedule(dynamic, 8)
        for (int i = 0; i < (q + 1) / 2; ++i) {
            const int count = q - 2 * i, r = q - 1 - i;
            for (int t = 0; t < count; ++t) abs_w[t] = std::fabs(c[i + t] - c[i]);
            k(i, abs_w.data(), count, v.data());
            for (int t = 0; t < count; ++t) {
                const int j = i + t;  // w_ij = c_j - c_i <= 0 for j >= i; the transposed sample has -w_ij >= 0
                const double a = c[j] - c[i] <= 0 ? v[t].minus : v[t].plus, b = c[j] - c[i] >= 0 ? v[t].minus : v[t].plus;
                at(X.get(), i, j) = a * s[j];
                at(L.get(), i, j) = b * s[i];                  // X(j, i)
                at(X.get(), r, q - 1 - j) = b * s[q - 1 - j];  // w = c_i - c_j
                at(L.get(), r, q - 1 - j) = a * s[r];          // X(q-1-j, r), w = w_ij
            }
        }
    }
    // Row a of X now holds the band [min(a, q-1-a), max(a, q-1-a)]; the rest is X(a, b) = L(b, a).
    constexpr int block = 64;
#pragma omp parallel for schedule(dynamic, 1) if (q >= detail::parallel_min_element_n)
    for (int ab = 0; ab < q; ab += block)
        for (int bb = 0; bb < q; bb += block)
            for (int a = ab; a < std::min(q, ab + block); ++a) {
                const int lo = std::min(a, q - 1 - a), hi = std::max(a, q - 1 - a), end = std::min(q, bb + block);
                for (int b = bb; b < std::min(lo, end); ++b) at(X.get(), a, b) = at(L.get(), b, a);
                for (int b = std::max(bb, hi + 1); b < end; ++b) at(X.get(), a, b) = at(L.get(), b, a);
            }
    // Row-major q x q: dimension 0 is psi (cosine), dimension 1 is theta (sine).
    // Y[m][k] = 4 sum_i sum_j X[i][j] cos(pi m (i+1/2)/q) sin(pi (k+1)(j+1/2)/q), as two batches of 1-D
    // transforms split over the threads (FFTW itself is single-threaded here), the second pruned to
    // the `cols` columns that are kept: RODFT10 along theta for every psi row, then REDFT10 along psi.
    double* x = X.get();
    const int nt = omp_get_max_threads();
    BatchPlans own;  // for an array released after this call
    const BatchPlans& plans = qq <= reuse_limit ? kept_batch_plans(x, q, cols, nt) : (own = make_batch_plans(x, q, cols, nt));
#pragma omp parallel num_threads(nt) if (q >= detail::parallel_min_row_n)
    {  // a smaller team than asked for (nested regions) still executes every chunk
        const int first = omp_get_thread_num(), stride = omp_get_num_threads();
        for (int t = first; t < nt; t += stride)
            if (plans.rows[t]) plans.rows[t].execute();
#pragma omp barrier
        for (int t = first; t < nt; t += stride)
            if (plans.cols[t]) plans.cols[t].execute();
    }
    Eigen::MatrixXd C(rows, cols);
    const double h2 = (M_PI / q) * (M_PI / q) / 4.0, un = std::sqrt(2.0 / M_PI);
    for (int n = 1; n <= cols; ++n)
        for (int m = 0; m < rows; ++m) C(m, n - 1) = h2 * (m == 0 ? 1.0 / std::sqrt(M_PI) : un) * un * at(x, m, n - 1);
    return C;
}

int coefficient_grid_size(int n, bool analytic) {
    // Modes m < n alias with modes >= 2q - n. For an analytic kernel those are below the truncation
    // error once the solution has converged (q = 1.25 n); a kernel that is only continuous (paper
    // variant) or has structure on a short scale (windowed, mu < 1) needs q = 2 n.
    return smooth_transform_size(analytic ? n + std::max(32, n / 4) : 2 * n + 16);
}

int smooth_transform_size(int target) {
    int best = 1 << 30;
    for (long p2 = 1; p2 < 2L * target; p2 *= 2)
        for (long p3 = p2; p3 < 2L * target; p3 *= 3)
            if (p3 >= target && p3 < best) best = static_cast<int>(p3);
    return best;
}

namespace {
template <class Real>
Eigen::SparseMatrix<Real> log_matrix(int rows, int cols, Real log_2_scale) {
    std::vector<Eigen::Triplet<Real>> t;
    auto set = [&](int m, int n, Real v) {
        if (m >= 0 && m < rows && n >= 1 && n <= cols) t.emplace_back(m, n - 1, v);
    };
    set(0, 1, log_2_scale / sqrt(Real(2)));
    set(1, 2, Real(0.5));
    set(2, 1, Real(-0.25));
    for (int m = 2; m < rows; ++m) {
        if (m != 2) set(m, m - 1, Real(-0.5) / m);
        set(m, m + 1, Real(0.5) / m);
    }
    Eigen::SparseMatrix<Real> a(rows, cols);
    a.setFromTriplets(t.begin(), t.end());
    return a;
}
}  // namespace

Eigen::SparseMatrix<double> log_coefficient_matrix_sparse(int rows, int cols, double scale) {
    return log_matrix<double>(rows, cols, std::log(2.0 * scale));
}
Eigen::SparseMatrix<long double> log_coefficient_matrix_sparse_extended(int rows, int cols) {
    return log_matrix<long double>(rows, cols, logl(2.0L));
}

Eigen::MatrixXd log_coefficient_matrix(int rows, int cols, double scale) {
    return Eigen::MatrixXd(log_coefficient_matrix_sparse(rows, cols, scale));
}

namespace {
std::vector<double> bessel_i(int kmax, double z) {
    // I_k(z) one order at a time (the array routine leaves garbage once high orders underflow).
    std::vector<double> I(kmax + 1, 0.0);
    const detail::QuietGsl quiet;
    const double ez = std::exp(z);
    for (int k = 0; k <= kmax; ++k) {
        gsl_sf_result r;
        if (gsl_sf_bessel_In_scaled_e(k, z, &r) != GSL_SUCCESS || r.val == 0.0) break;  // underflow: rest is 0
        I[k] = r.val * ez;
    }
    return I;
}

// I_k(z), k = 0..kmax, in long double by the power series sum_m (z/2)^(2m+k)/(m! (m+k)!) (z = 1/mu <= 1 where it is
// used: the terms fall at least 4-fold each), up to the last order above 1e-22 I_0.
std::vector<long double> bessel_i_extended(int kmax, long double z) {
    std::vector<long double> I(kmax + 1, 0.0L);
    const long double h = 0.5L * z, h2 = h * h;
    long double lead = 1.0L;  // (z/2)^k/k!
    for (int k = 0; k <= kmax; ++k) {
        if (k > 0) lead *= h / k;
        long double term = lead, sum = 0.0L;
        for (int m = 0; term > 1e-24L * sum || m == 0; ++m) {
            sum += term;
            term *= h2 / ((m + 1.0L) * (m + 1.0L + k));
        }
        I[k] = sum;
        if (sum < 1e-22L * I[0]) break;
    }
    return I;
}
}  // namespace

// Last order with I_k(z) >= floor I_0(z) (the band of the multipliers): every entry of a row is a sum of I's that
// includes I_0 >= 1, so smaller orders change no entry in the working precision (floor 1e-18 in double, 1e-22 in long
// double). (Keeping every representable I_k made the band ~60 instead of ~5 at z = 1/600 and the banded products 20x
// slower than needed.)
template <class Real>
static int bessel_band(const std::vector<Real>& I, Real floor) {
    int k = static_cast<int>(I.size()) - 1;
    while (k > 0 && !(I[k] >= floor * I[0])) --k;
    return k;
}

namespace {
template <class Real>
Eigen::SparseMatrix<Real> sine_multiplier(int rows, int cols, const std::vector<Real>& I, int band) {
    std::vector<Eigen::Triplet<Real>> t;
    for (int n = 1; n <= cols; ++n)
        for (int j = std::max(1, n - band); j <= std::min(rows, n + band); ++j)
            t.emplace_back(j - 1, n - 1, I[std::abs(j - n)] - I[j + n]);
    Eigen::SparseMatrix<Real> E(rows, cols);
    E.setFromTriplets(t.begin(), t.end());
    return E;
}
// raw cosines: e^{-z cos psi} cos(m psi) = sum_j (-1)^{j+m} (I_{|j-m|} + I_{j+m}) (j == 0 ? 1/2 : 1) cos(j psi);
// in the orthonormal v_m the entry is scaled by norm(m)/norm(j).
template <class Real>
Eigen::SparseMatrix<Real> cosine_multiplier(int rows, int cols, const std::vector<Real>& I, int band) {
    const Real pi = Real(3.141592653589793238462643383279502884L);
    auto norm = [pi](int m) { return m == 0 ? Real(1) / sqrt(pi) : sqrt(Real(2) / pi); };
    std::vector<Eigen::Triplet<Real>> t;
    for (int m = 0; m < cols; ++m)
        for (int j = std::max(0, m - band); j <= std::min(rows - 1, m + band); ++j) {
            const Real raw = ((j + m) % 2 ? Real(-1) : Real(1)) * (I[std::abs(j - m)] + I[j + m]) * (j == 0 ? Real(0.5) : Real(1));
            t.emplace_back(j, m, raw * norm(m) / norm(j));
        }
    Eigen::SparseMatrix<Real> C(rows, cols);
    C.setFromTriplets(t.begin(), t.end());
    return C;
}
}  // namespace

namespace {
// The orders I_0 .. I_{rows+cols+1}(z) the multipliers read and their band, in the working precision.
template <class Real>
struct BesselOrders {
    std::vector<Real> I;
    int band;
};
BesselOrders<double> multiplier_orders(int rows, int cols, double z) {
    std::vector<double> I = bessel_i(rows + cols + 1, z);
    const int band = bessel_band(I, 1e-18);
    return {std::move(I), band};
}
BesselOrders<long double> multiplier_orders(int rows, int cols, long double z) {
    std::vector<long double> I = bessel_i_extended(rows + cols + 1, z);
    const int band = bessel_band(I, 1e-22L);
    return {std::move(I), band};
}
}  // namespace

Eigen::SparseMatrix<double> sine_exponential_multiplier_sparse(int rows, int cols, double z) {
    const BesselOrders<double> o = multiplier_orders(rows, cols, z);
    return sine_multiplier(rows, cols, o.I, o.band);
}
Eigen::SparseMatrix<long double> sine_exponential_multiplier_sparse_extended(int rows, int cols, long double z) {
    const BesselOrders<long double> o = multiplier_orders(rows, cols, z);
    return sine_multiplier(rows, cols, o.I, o.band);
}

Eigen::MatrixXd sine_exponential_multiplier(int rows, int cols, double z) {
    return Eigen::MatrixXd(sine_exponential_multiplier_sparse(rows, cols, z));
}

namespace {
template <class Real>
std::vector<Real> chebyshev_from_bessel(std::vector<Real> b) {  // b_0 = I_0, b_m = 2 (-1)^m I_m
    for (std::size_t m = 1; m < b.size(); ++m) b[m] *= (m % 2 ? Real(-2) : Real(2));
    return b;
}
}  // namespace
std::vector<double> exponential_chebyshev_coefficients(int count, double z) {
    return chebyshev_from_bessel(bessel_i(count - 1, z));
}
std::vector<long double> exponential_chebyshev_coefficients_extended(int count, long double z) {
    return chebyshev_from_bessel(bessel_i_extended(count - 1, z));
}

Eigen::SparseMatrix<double> cosine_exponential_multiplier_sparse(int rows, int cols, double z) {
    const BesselOrders<double> o = multiplier_orders(rows, cols, z);
    return cosine_multiplier(rows, cols, o.I, o.band);
}
Eigen::SparseMatrix<long double> cosine_exponential_multiplier_sparse_extended(int rows, int cols, long double z) {
    const BesselOrders<long double> o = multiplier_orders(rows, cols, z);
    return cosine_multiplier(rows, cols, o.I, o.band);
}

Eigen::MatrixXd cosine_exponential_multiplier(int rows, int cols, double z) {
    return Eigen::MatrixXd(cosine_exponential_multiplier_sparse(rows, cols, z));
}

}  // namespace punchkit
