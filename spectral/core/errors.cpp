#include "punchkit/errors.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>

namespace punchkit {
namespace {
std::string format_value(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
// Length of the valid UTF-8 sequence (RFC 3629: no overlong forms, surrogates or code points above
// U+10FFFF) starting at s[i], or 0 when the bytes there are not one; control characters but newline and tab count as
// invalid (an error message must not carry terminal escapes).
std::size_t utf8_length(const std::string& s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = byte(0);
    if (c < 0x80) return (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f ? 0 : 1;
    const std::size_t len = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    if (len == 0 || i + len > s.size()) return 0;
    const unsigned char lo = c == 0xe0 ? 0xa0 : c == 0xf0 ? 0x90 : 0x80, hi = c == 0xed ? 0x9f : c == 0xf4 ? 0x8f : 0xbf;
    if (byte(1) < lo || byte(1) > hi) return 0;
    for (std::size_t k = 2; k < len; ++k)
        if ((byte(k) >> 6) != 0x2) return 0;
    return len;
}
}  // namespace

std::string printable_utf8(const std::string& text, std::size_t max_bytes) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t len = utf8_length(text, i);
        if (out.size() + std::max<std::size_t>(len, 1) > max_bytes) return out + "...";
        if (len == 0) {
            out += '?';
            ++i;
        } else {
            out.append(text, i, len);
            i += len;
        }
    }
    return out;
}

InvalidParameter::InvalidParameter(std::string name, double value, const std::string& allowed)
    : InvalidParameter(std::move(name), format_value(value), allowed) {}

InvalidParameter::InvalidParameter(std::string name, const std::string& value,
                                   const std::string& allowed)
    : std::invalid_argument("invalid parameter '" + printable_utf8(name, 80) + "' = " + printable_utf8(value) +
                            ": must be " + allowed),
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
