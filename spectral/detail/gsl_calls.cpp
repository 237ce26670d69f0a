#include "spectral/detail/gsl_calls.hpp"

#include <gsl/gsl_errno.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace punchkit::detail {
namespace {

thread_local int quiet_depth = 0;
gsl_error_handler_t* previous = nullptr;

void forwarding_handler(const char* reason, const char* file, int line, int gsl_errno) {
    if (quiet_depth > 0) return;  // punchkit's own call: the status is checked by the caller
    if (previous) return previous(reason, file, line, gsl_errno);
    std::fprintf(stderr, "gsl: %s:%d: ERROR: %s\nDefault GSL error handler invoked.\n", file, line, reason);
    std::abort();  // GSL's default behaviour
}

}  // namespace

QuietGsl::QuietGsl() {
    static std::once_flag installed;
    std::call_once(installed, [] { previous = gsl_set_error_handler(forwarding_handler); });
    ++quiet_depth;
}

QuietGsl::~QuietGsl() { --quiet_depth; }

}  // namespace punchkit::detail
