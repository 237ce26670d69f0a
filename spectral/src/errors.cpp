#include "punchkit/errors.hpp"

#include <cmath>
#include <cstdio>

namespace punchkit {
namespace {
std::string format_value(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
}  // namespace

InvalidParameter::InvalidParameter(std::string name, double value, const std::string& allowed)
    : InvalidParameter(std::move(name), format_value(value), allowed) {}

InvalidParameter::InvalidParameter(std::string name, const std::string& value,
                                   const std::string& allowed)
    : std::invalid_argument("invalid parameter '" + name + "' = " + value + ": must be " + allowed),
      name_(std::move(name)) {}

void require_finite(const char* name, double value) {
    if (!std::isfinite(value)) throw InvalidParameter(name, value, "a finite number");
}

void require_in_range(const char* name, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi))  // also rejects NaN
        throw InvalidParameter(name, value, "in [" + format_value(lo) + ", " + format_value(hi) + "]");
}

void require_positive(const char* name, double value) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw InvalidParameter(name, value, "a finite number > 0");
}

void require_nonnegative(const char* name, double value) {
    if (!(value >= 0.0) || !std::isfinite(value))
        throw InvalidParameter(name, value, "a finite number >= 0");
}

}  // namespace punchkit
