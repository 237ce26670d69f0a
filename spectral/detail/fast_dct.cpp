#include "spectral/detail/fast_dct.hpp"

#include <cmath>
#include <stdexcept>

namespace punchkit::detail {

Dct::Dct(int n, fftw_r2r_kind kind, const double* in, double* out) : n_(n), kind_(kind), in_(in), out_(out) {
    if (n < 1 || (kind != FFTW_REDFT10 && kind != FFTW_REDFT01)) throw std::invalid_argument("Dct: n >= 1, REDFT10 or REDFT01");
    if (n % 2 != 0 || n < fft_min_n) {
        double* x = const_cast<double*>(in);  // FFTW's out-of-place r2r plans preserve their input
        plan_ = FftwPlan([&] { return fftw_plan_r2r_1d(n, x, out, kind, FFTW_ESTIMATE); });
        return;
    }
    const int h = n / 2;
    real_.reset(fftw_alloc_real(n));
    half_.reset(fftw_alloc_complex(h + 1));
    cos_.reset(fftw_alloc_real(h + 1));
    sin_.reset(fftw_alloc_real(h + 1));
    if (!real_ || !half_ || !cos_ || !sin_) throw std::bad_alloc();
    for (int k = 0; k <= h; ++k) {
        const double a = M_PI * k / (2.0 * n);
        cos_[k] = std::cos(a), sin_[k] = std::sin(a);
    }
    plan_ = FftwPlan([&] {
        return kind == FFTW_REDFT10 ? fftw_plan_dft_r2c_1d(n, real_.get(), half_.get(), FFTW_ESTIMATE)
                                    : fftw_plan_dft_c2r_1d(n, half_.get(), real_.get(), FFTW_ESTIMATE);
    });
}

void Dct::execute() const {
    const int n = n_, h = n / 2;
    if (!real_) return plan_.execute();
    double* v = real_.get();
    fftw_complex* V = half_.get();
    const double *c = cos_.get(), *s = sin_.get();
    if (kind_ == FFTW_REDFT10) {
        for (int j = 0; j < h; ++j) v[j] = in_[2 * j], v[n - 1 - j] = in_[2 * j + 1];
        plan_.execute();
        out_[0] = 2.0 * V[0][0];
        for (int k = 1; k < h; ++k) {
            const double a = V[k][0], b = V[k][1];
            out_[k] = 2.0 * (c[k] * a + s[k] * b);
            out_[n - k] = 2.0 * (s[k] * a - c[k] * b);
        }
        out_[h] = 2.0 * (c[h] * V[h][0] + s[h] * V[h][1]);
        return;
    }
    V[0][0] = in_[0], V[0][1] = 0.0;
    for (int k = 1; k <= h; ++k) {
        const double x = in_[k], y = in_[n - k];  // (X_n = 0 enters only at k = 0)
        V[k][0] = c[k] * x + s[k] * y;
        V[k][1] = s[k] * x - c[k] * y;
    }
    plan_.execute();  // c2r: v_j = sum_k V_k e^{2 pi i j k/n} (Hermitian V)
    for (int j = 0; j < h; ++j) out_[2 * j] = v[j], out_[2 * j + 1] = v[n - 1 - j];
}

}  // namespace punchkit::detail
