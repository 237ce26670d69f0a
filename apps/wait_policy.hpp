#pragma once
// The punchkit program's OpenMP waiting policy (issue 18): idle OpenMP workers sleep instead of spinning.

namespace punchkit::app {

// Unless the environment already chooses (OMP_WAIT_POLICY or GOMP_SPINCOUNT set), sets
// OMP_WAIT_POLICY=passive and re-executes the program (/proc/self/exe, same argv and descriptors).
// A setenv alone would come too late: GNU libgomp reads the environment once, in its constructor,
// before main runs. Returns (and changes nothing) when the environment chooses or the exec fails.
// Call first in main, before any OpenMP construct and before any thread exists.
void reexec_with_passive_openmp_wait(char** argv);

}  // namespace punchkit::app
