// punchkit command-line program (see cli.hpp for the exit codes).
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "punchkit/memory.hpp"

int main(int argc, char** argv) {
    punchkit::reuse_large_allocations();  // N^2 matrices: reuse pages (memory.hpp)
    std::string out, err;
    const int code = punchkit::app::run_cli(argc, argv, out, err);
    std::fwrite(out.data(), 1, out.size(), stdout);
    std::cerr << err;
    return code;
}
