#pragma once
#include <string>

#include "output.hpp"

namespace punchkit::app {

/// Parses and runs one punchkit command line. Output goes to `out` (stdout text) and `err`
/// (messages); nothing is written to `out` on failure. With dry_run the command's inputs are
/// parsed and validated but nothing is computed or written (the fuzz target uses this).
int run_cli(int argc, const char* const* argv, std::string& out, std::string& err, bool dry_run = false);
/// The same with standard output going to `sink` as it is produced (the program's main: a sink that
/// writes to stdout and throws IoError when that fails, which gives exit code 1).
int run_cli(int argc, const char* const* argv, const OutputSink& sink, std::string& err, bool dry_run = false);

}  // namespace punchkit::app
