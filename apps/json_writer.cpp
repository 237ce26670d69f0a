#include "json_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace punchkit::app {

std::string format_number(double v) {
    std::string s;
    append_number(s, v);
    return s;
}

void append_number(std::string& out, double v) {
    char buf[max_number_chars];
    out.append(buf, write_number(buf, v));
}

char* write_number(char* p, double v) {
    if (!std::isfinite(v)) return std::copy_n("null", 4, p);
    // the text of printf("%.17g") (the standard specifies it so), about 5x faster than snprintf
    return std::to_chars(p, p + max_number_chars, v, std::chars_format::general, 17).ptr;
}

namespace {
// Appends s quoted and escaped to q (no temporary strings: keys are written once per value).
void append_quoted(std::string& q, std::string_view s) {
    q += '"';
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\', q += c;
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            q += buf;
        } else q += c;
    }
    q += '"';
}
}  // namespace

void JsonWriter::prefix(const char* key) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    if (key) {
        append_quoted(out_, key);
        out_ += ':';
    }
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
    append_number(out_, v);
    return *this;
}
JsonWriter& JsonWriter::integer(const char* key, long v) {
    prefix(key);
    out_ += std::to_string(v);
    return *this;
}
JsonWriter& JsonWriter::string(const char* key, const std::string& v) {
    prefix(key);
    append_quoted(out_, v);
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
