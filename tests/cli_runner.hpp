#pragma once
// Runs the punchkit program and captures stdout, stderr and the exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace punchkit::test_support {

struct CliResult {
    int code = -1;
    std::string out, err;
};

inline CliResult run_cli(const std::string& args) {
    // ctest runs test processes concurrently: the file name carries the pid (a per-process counter alone
    // made two tests share a file and read each other's stderr).
    static int counter = 0;
    const std::string err_file = ::testing::TempDir() + "punchkit_cli_stderr_" + std::to_string(getpid()) + "_" +
                                 std::to_string(++counter);
    const std::string cmd = std::string(PUNCHKIT_CLI) + " " + args + " 2>" + err_file;
    CliResult r;
    FILE* pipe = popen(cmd.c_str(), "r");
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream f(err_file);
    std::stringstream ss;
    ss << f.rdbuf();
    r.err = ss.str();
    std::remove(err_file.c_str());
    return r;
}

}  // namespace punchkit::test_support
