#include "json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace punchkit::app {

std::string format_number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[40];
    // the text of printf("%.17g") (the standard specifies it so), about 5x faster than snprintf
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    return std::string(buf, r.ptr);
}

namespace {
std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\', q += c;
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            q += buf;
        } else q += c;
    }
    return q + "\"";
}
}  // namespace

void JsonWriter::prefix(const char* key) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    if (key) out_ += quoted(key) + ':';
}

JsonWriter& JsonWriter::begin_object(const char* key) {
    prefix(key);
    out_ += '{';
    first_.push_back(true);
    return *this;
}
JsonWriter& JsonWriter::end_object() {
    first_.pop_back();
    out_ += '}';
    return *this;
}
JsonWriter& JsonWriter::begin_array(const char* key) {
    prefix(key);
    out_ += '[';
    first_.push_back(true);
    return *this;
}
JsonWriter& JsonWriter::end_array() {
    first_.pop_back();
    out_ += ']';
    return *this;
}
JsonWriter& JsonWriter::number(const char* key, double v) {
    prefix(key);
    out_ += format_number(v);
    return *this;
}
JsonWriter& JsonWriter::integer(const char* key, long v) {
    prefix(key);
    out_ += std::to_string(v);
    return *this;
}
JsonWriter& JsonWriter::string(const char* key, const std::string& v) {
    prefix(key);
    out_ += quoted(v);
    return *this;
}
JsonWriter& JsonWriter::boolean(const char* key, bool v) {
    prefix(key);
    out_ += v ? "true" : "false";
    return *this;
}
JsonWriter& JsonWriter::null(const char* key) {
    prefix(key);
    out_ += "null";
    return *this;
}
JsonWriter& JsonWriter::numbers(const char* key, const std::vector<double>& v) {
    begin_array(key);
    for (double x : v) number(x);
    return end_array();
}

}  // namespace punchkit::app
