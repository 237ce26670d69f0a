#include "punchkit/threading.hpp"

#include <atomic>
#include <mutex>

#include "spectral/detail/fftw_plan.hpp"

namespace punchkit {
namespace {

std::mutex default_mutex;
void default_lock(void*) { default_mutex.lock(); }
void default_unlock(void*) { default_mutex.unlock(); }

struct PlannerLock {
    void (*lock)(void*) = default_lock;
    void (*unlock)(void*) = default_unlock;
    void* data = nullptr;
};
PlannerLock planner_lock;  // set before the first use (documented), read afterwards

}  // namespace

void set_fftw_planner_lock(void (*lock)(void*), void (*unlock)(void*), void* data) {
    if (!lock || !unlock)
        planner_lock = PlannerLock{};
    else
        planner_lock = PlannerLock{lock, unlock, data};
}

FftwPlannerLock::FftwPlannerLock() { planner_lock.lock(planner_lock.data); }
FftwPlannerLock::~FftwPlannerLock() { planner_lock.unlock(planner_lock.data); }

}  // namespace punchkit
