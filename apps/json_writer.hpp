#pragma once
// Minimal streaming JSON writer: numbers with 17 significant digits (round-trip exact),
// NaN/inf written as null. (nlohmann::json prints shortest round-trip forms instead, and
// users' scripts here expect %.17g.)
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace punchkit::app {

class JsonWriter {
public:
    JsonWriter& begin_object(const char* key = nullptr);
    JsonWriter& end_object();
    JsonWriter& begin_array(const char* key = nullptr);
    JsonWriter& end_array();
    JsonWriter& number(const char* key, double v);
    JsonWriter& number(double v) { return number(nullptr, v); }
    JsonWriter& integer(const char* key, long v);
    JsonWriter& string(const char* key, const std::string& v);
    JsonWriter& boolean(const char* key, bool v);
    JsonWriter& null(const char* key);
    JsonWriter& numbers(const char* key, const std::vector<double>& v);
    const std::string& str() const { return out_; }
    std::string release() && { return std::move(out_); }  // the text, without a copy
    void reserve(std::size_t bytes) { out_.reserve(bytes); }

private:
    void prefix(const char* key);
    std::string out_;
    std::vector<bool> first_{true};
};

/// "%.17g", or "null" when not finite.
std::string format_number(double v);
/// format_number(v) appended to out (no temporary string).
void append_number(std::string& out, double v);
/// The longest format_number() text ("-2.2250738585072014e-308").
inline constexpr std::size_t max_number_chars = 24;
/// format_number(v) written at p (room for max_number_chars); returns the end.
char* write_number(char* p, double v);

}  // namespace punchkit::app
