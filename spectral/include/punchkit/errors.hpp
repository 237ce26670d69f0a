#pragma once
/// \file errors.hpp
/// Exceptions thrown by punchkit. Every invalid input is reported by
/// InvalidParameter, which names the parameter, its value and the allowed range.
#include <stdexcept>
#include <string>

namespace punchkit {

/// A parameter is outside its documented range (or not a finite number).
class InvalidParameter : public std::invalid_argument {
public:
    InvalidParameter(std::string name, double value, const std::string& allowed);
    InvalidParameter(std::string name, const std::string& value, const std::string& allowed);
    const std::string& parameter() const noexcept { return name_; }

private:
    std::string name_;
};

/// A solution whose error estimate exceeds this is unresolved: its resolved() is false, the program warns
/// and prints "resolved": false.
inline constexpr double resolved_threshold = 1e-6;

/// A computation could not reach a trustworthy result (e.g. a singular system).
class NumericalFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// `text` as valid UTF-8 of at most max_bytes bytes: invalid bytes become '?', a cut never splits a
/// character, and a cut text ends in "...". Error messages quote users' text through it.
std::string printable_utf8(const std::string& text, std::size_t max_bytes = 200);

/// Throws InvalidParameter unless lo <= value <= hi and value is finite.
void require_in_range(const char* name, double value, double lo, double hi);
/// Throws InvalidParameter unless value > 0 and finite.
void require_positive(const char* name, double value);
/// Throws InvalidParameter unless value >= 0 and finite.
void require_nonnegative(const char* name, double value);
/// Throws InvalidParameter unless value is finite.
void require_finite(const char* name, double value);

}  // namespace punchkit
