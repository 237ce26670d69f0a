#pragma once
// FFTW plans with ownership. The planner is not thread-safe (execution is): every plan is made and
// destroyed under the planner lock (punchkit/threading.hpp). Make plans outside OpenMP regions: a
// failed plan throws.
#include <fftw3.h>

#include <utility>

#include "punchkit/errors.hpp"

namespace punchkit {

/// RAII around the planner lock (the default mutex or the host's, set_fftw_planner_lock).
class FftwPlannerLock {
public:
    FftwPlannerLock();
    ~FftwPlannerLock();
    FftwPlannerLock(const FftwPlannerLock&) = delete;
    FftwPlannerLock& operator=(const FftwPlannerLock&) = delete;
};

class FftwPlan {
public:
    FftwPlan() = default;
    /// make() returns a new plan (e.g. fftw_plan_r2r_1d with FFTW_ESTIMATE); throws NumericalFailure on nullptr.
    template <class MakePlan>
    explicit FftwPlan(MakePlan make) {
        FftwPlannerLock lock;
        plan_ = make();
        if (!plan_) throw NumericalFailure("FFTW could not create a plan");
    }
    ~FftwPlan() { reset(); }
    FftwPlan(FftwPlan&& o) noexcept : plan_(std::exchange(o.plan_, nullptr)) {}
    FftwPlan& operator=(FftwPlan&& o) noexcept {
        if (this != &o) reset(), plan_ = std::exchange(o.plan_, nullptr);
        return *this;
    }
    FftwPlan(const FftwPlan&) = delete;
    FftwPlan& operator=(const FftwPlan&) = delete;
    explicit operator bool() const noexcept { return plan_ != nullptr; }
    void execute() const { fftw_execute(plan_); }
    /// New-array execute (same sizes, strides and alignment as at planning).
    void execute_r2r(double* in, double* out) const { fftw_execute_r2r(plan_, in, out); }

private:
    void reset() noexcept {
        if (!plan_) return;
        FftwPlannerLock lock;
        fftw_destroy_plan(plan_);
        plan_ = nullptr;
    }
    fftw_plan plan_ = nullptr;
};

#if PUNCHKIT_HAVE_FFTW3L
/// The same for FFTW's long double planner (fftwl_*; the extended-precision thin-layer path).
class FftwlPlan {
public:
    template <class MakePlan>
    explicit FftwlPlan(MakePlan make) {
        FftwPlannerLock lock;
        plan_ = make();
        if (!plan_) throw NumericalFailure("FFTW could not create a long double plan");
    }
    ~FftwlPlan() {
        FftwPlannerLock lock;
        fftwl_destroy_plan(plan_);
    }
    FftwlPlan(const FftwlPlan&) = delete;
    FftwlPlan& operator=(const FftwlPlan&) = delete;
    void execute() const { fftwl_execute(plan_); }

private:
    fftwl_plan plan_ = nullptr;
};
#endif

}  // namespace punchkit
