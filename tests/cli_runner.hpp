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

#include <fcntl.h>
#include <spawn.h>

#include <vector>

namespace punchkit::test_support {

/// Runs the program with an argument vector (no shell sees the arguments); stdin is /dev/null, stdout
/// goes to `stdout_path` (default: a temporary file read back into out), stderr is captured.
inline CliResult run_argv(const std::vector<std::string>& args, const std::string& stdout_path = "") {
    static int counter = 0;
    const std::string base = ::testing::TempDir() + "punchkit_argv_" + std::to_string(getpid()) + "_" + std::to_string(++counter);
    const std::string out_file = stdout_path.empty() ? base + ".out" : stdout_path, err_file = base + ".err";
    std::vector<std::string> storage{PUNCHKIT_CLI};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    CliResult r;
    if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) == 0) {
        int status = 0;
        waitpid(pid, &status, 0);
        r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    posix_spawn_file_actions_destroy(&fa);
    auto slurp = [](const std::string& f) {
        std::ifstream in(f);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    };
    if (stdout_path.empty()) r.out = slurp(out_file), std::remove(out_file.c_str());
    r.err = slurp(err_file);
    std::remove(err_file.c_str());
    return r;
}

}  // namespace punchkit::test_support
