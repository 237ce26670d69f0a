#pragma once
// FFTW's REDFT10 (DCT-II) and REDFT01 (DCT-III) by one real FFT of the same length. FFTW's r2r transforms run its
// scalar r2hc codelets; its r2c / c2r ones are SIMD: a REDFT10 (FFTW_ESTIMATE) took 38.0 us by FFTW's r2r against
// 14.0 us here at length 8192, 129 against 34.6 us at 16384, 275 against 66.0 us at 32768 (`bench_assembly
// --benchmark_filter=Redft10`; README, Performance, round 13). The windowed rows take one of the fine grid's length
// per row.
#include <fftw3.h>

#include <memory>

#include "spectral/detail/fftw_plan.hpp"

namespace punchkit::detail {

/// out = the transform of in (arrays of length n fixed at construction, as a plan's; in is left unchanged unless it is
/// out; execute() writes the object's scratch, so one object per thread), FFTW's
/// normalization: REDFT10 Y_k = 2 sum_j x_j cos(pi k (j + 1/2)/n); REDFT01 y_j = X_0 + 2 sum_{k>0} X_k cos(pi k (j + 1/2)/n).
/// Even n: Makhoul's permutation v = (x_0, x_2, ..., x_3, x_1) and Y_k = 2 Re(e^{-i pi k/(2n)} V_k), V the DFT of v
/// (REDFT01: its transpose, V_k = e^{i pi k/(2n)} (X_k - i X_{n-k}), y_2j = v_j, y_2j+1 = v_{n-1-j}). Odd n and
/// n < fft_min_n: FFTW's r2r.
class Dct {
public:
    /// Below this length FFTW's r2r: planning a new r2c length costs ~2 ms (FFTW_ESTIMATE, 1.6 ... 3 ms for lengths 2560
    /// ... 16384, measured) against ~0.5 ms for a new r2r one, and the r2c saves ~3 us per transform at 2560, 24 us at
    /// 8192: the cold --tol runs plan a dozen lengths.
    static constexpr int fft_min_n = 4096;
    Dct() = default;
    Dct(int n, fftw_r2r_kind kind, const double* in, double* out);  ///< kind: FFTW_REDFT10 or FFTW_REDFT01
    explicit operator bool() const noexcept { return static_cast<bool>(plan_); }
    void execute() const;

private:
    struct FftwFree {
        void operator()(void* p) const noexcept { fftw_free(p); }
    };
    int n_ = 0;
    fftw_r2r_kind kind_ = FFTW_REDFT10;
    const double* in_ = nullptr;
    double* out_ = nullptr;
    std::unique_ptr<double[], FftwFree> real_, cos_, sin_;  // the permuted sequence; cos, sin(pi k/(2n)), k <= n/2
    std::unique_ptr<fftw_complex[], FftwFree> half_;        // its DFT, k = 0 .. n/2
    FftwPlan plan_;
};

}  // namespace punchkit::detail
