// punchkit command-line program (see cli.cpp for the exit codes).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "cli.hpp"
#include "files.hpp"
#include "plot.hpp"
#include "punchkit/memory.hpp"
#include "wait_policy.hpp"

namespace {

// Writes to standard output and flushes (rows of a sweep must survive an interrupt); a failed write
// (a full disk, a closed pipe) is an IoError, exit code 1.
void write_stdout(std::string_view s) {
    if (!s.empty() && std::fwrite(s.data(), 1, s.size(), stdout) != s.size())
        throw punchkit::app::IoError(std::string("cannot write to standard output: ") + std::strerror(errno));
    if (std::fflush(stdout) != 0 || std::ferror(stdout))
        throw punchkit::app::IoError(std::string("cannot write to standard output: ") + std::strerror(errno));
}

void on_signal(int sig) {
    punchkit::app::kill_plot_children();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

int main(int argc, char** argv) {
    punchkit::app::reexec_with_passive_openmp_wait(argc, argv);  // idle OpenMP workers sleep (wait_policy.hpp)
    // A closed stdout would let the first file opened take descriptor 1 and receive the output.
    if (fcntl(STDOUT_FILENO, F_GETFD) < 0) {
        std::fputs("punchkit: error: standard output is closed\n", stderr);
        return 1;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);  // a closed pipe becomes a write error (EPIPE), reported with exit 1
    punchkit::reuse_large_allocations();  // N^2 matrices: reuse pages (memory.hpp)
    punchkit::advise_huge_page_heap();    // and fault them in 2 MiB at a time
    std::string err;
    const int code = punchkit::app::run_cli(argc, argv, write_stdout, err);
    std::fputs(err.c_str(), stderr);
    return code;
}
