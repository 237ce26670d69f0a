#pragma once
// The punchkit program's OpenMP waiting policy (issue 18): idle OpenMP workers sleep instead of spinning.

namespace punchkit::app {

// Unless the environment already chooses (OMP_WAIT_POLICY or GOMP_SPINCOUNT set) or the command starts
// no OpenMP team (`kernel`, `sweep`, no command), sets OMP_WAIT_POLICY=passive and re-executes the program
// (/proc/self/exe, same argv and descriptors). A setenv alone would come too late: GNU libgomp reads the
// environment once, in its constructor, before main runs (and a .preinit_array setenv is undone by libc's
// own initialization: tried). Returns (and changes nothing) otherwise or when the exec fails.
// Call first in main, before any OpenMP construct and before any thread exists.
void reexec_with_passive_openmp_wait(int argc, char** argv);

}  // namespace punchkit::app
