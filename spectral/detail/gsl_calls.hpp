#pragma once
// GSL's error handler is process-wide; punchkit checks every status itself. QuietGsl bypasses the handler
// for the calling thread while it lives (a thread-local depth and a forwarding handler installed once);
// other threads' GSL errors still reach the host's handler or GSL's default (print and abort).
namespace punchkit::detail {

class QuietGsl {
public:
    QuietGsl();
    ~QuietGsl();
    QuietGsl(const QuietGsl&) = delete;
    QuietGsl& operator=(const QuietGsl&) = delete;
};

}  // namespace punchkit::detail
