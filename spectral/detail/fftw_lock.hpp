#pragma once
// FFTW's planner is not thread-safe (execution is): every plan is made and destroyed under one lock.
#include <fftw3.h>

#include <mutex>

#include "punchkit/errors.hpp"

namespace punchkit {

std::mutex& fftw_planner_mutex();

template <class MakePlan>
fftw_plan fftw_locked_plan(MakePlan make) {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_plan p = make();
    if (!p) throw NumericalFailure("FFTW could not create a plan");
    return p;
}

inline void fftw_locked_destroy(fftw_plan p) {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    fftw_destroy_plan(p);
}

}  // namespace punchkit
