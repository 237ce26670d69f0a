#include "wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace punchkit::app {

void reexec_with_passive_openmp_wait(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;  // chosen (or already re-executed)
    if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
    execv("/proc/self/exe", argv);
    unsetenv("OMP_WAIT_POLICY");  // no /proc: run on with the runtime's default policy
}

}  // namespace punchkit::app
