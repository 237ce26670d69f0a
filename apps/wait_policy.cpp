#include "wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace punchkit::app {

namespace {
// Commands that never start an OpenMP team skip the re-exec (it costs a second program start, ~10-15 ms
// of CPU on the measured VM): `kernel` has no parallel loop, `sweep` runs one OpenMP thread per worker,
// and no command (--help, --version, an error) computes nothing.
bool starts_openmp_team(int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return false;
    return std::strcmp(argv[1], "kernel") != 0 && std::strcmp(argv[1], "sweep") != 0;
}
}  // namespace

void reexec_with_passive_openmp_wait(int argc, char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;  // chosen (or already re-executed)
    if (!starts_openmp_team(argc, argv)) return;
    if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
    execv("/proc/self/exe", argv);
    unsetenv("OMP_WAIT_POLICY");  // no /proc: run on with the runtime's default policy
}

}  // namespace punchkit::app
