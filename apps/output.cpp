#include "output.hpp"

#include <cstdio>

#include "json_writer.hpp"
#include "punchkit/errors.hpp"

namespace punchkit::app {

Format parse_format(const std::string& s, bool allow_jsonl) {
    if (s == "json") return Format::json;
    if (s == "csv") return Format::csv;
    if (s == "table") return Format::table;
    if (allow_jsonl && s == "jsonl") return Format::jsonl;
    throw InvalidParameter("format", s, allow_jsonl ? "one of json, jsonl, csv, table" : "one of json, csv, table");
}

namespace {

std::string scalar_text(const Scalar& v) {
    if (auto d = std::get_if<double>(&v)) return format_number(*d);
    if (auto l = std::get_if<long>(&v)) return std::to_string(*l);
    if (auto s = std::get_if<std::string>(&v)) return *s;
    if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    std::string t = "[";
    for (double x : std::get<std::vector<double>>(v)) {
        if (t.size() > 1) t += ',';
        t += format_number(x);
    }
    return t + "]";
}

std::string render_json(const Output& out) {
    JsonWriter j;
    // One allocation for the rows (a growing buffer touches about twice the memory: fresh pages cost
    // more than the formatting here): about 26 characters per number plus its quoted key.
    std::size_t row_bytes = 3;
    for (const auto& c : out.columns) row_bytes += c.size() + 30;
    j.reserve(256 + out.rows.size() * row_bytes);
    j.begin_object();
    for (const auto& [key, v] : out.scalars) {
        if (auto d = std::get_if<double>(&v)) j.number(key.c_str(), *d);
        else if (auto l = std::get_if<long>(&v)) j.integer(key.c_str(), *l);
        else if (auto s = std::get_if<std::string>(&v)) j.string(key.c_str(), *s);
        else if (auto b = std::get_if<bool>(&v)) j.boolean(key.c_str(), *b);
        else j.numbers(key.c_str(), std::get<std::vector<double>>(v));
    }
    j.begin_array("points");
    for (const auto& row : out.rows) {
        j.begin_object();
        for (std::size_t c = 0; c < out.columns.size(); ++c) j.number(out.columns[c].c_str(), row[c]);
        j.end_object();
    }
    j.end_array().end_object();
    std::string s = std::move(j).release();
    s += '\n';
    return s;
}

std::string render_csv(const Output& out) {
    std::string s;
    for (const auto& [key, v] : out.scalars) s += "# " + key + "=" + scalar_text(v) + "\n";
    for (std::size_t c = 0; c < out.columns.size(); ++c) s += (c ? "," : "") + out.columns[c];
    s += "\n";
    s.reserve(s.size() + out.rows.size() * (out.columns.size() * 26 + 1));
    for (const auto& row : out.rows) {
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (c) s += ',';
            append_number(s, row[c]);
        }
        s += "\n";
    }
    return s;
}

std::string render_table(const Output& out) {
    std::string s;
    for (const auto& [key, v] : out.scalars) s += key + " = " + scalar_text(v) + "\n";
    char buf[64];
    for (const auto& c : out.columns) {
        std::snprintf(buf, sizeof buf, "%24s", c.c_str());
        s += buf;
    }
    s += "\n";
    for (const auto& row : out.rows) {
        for (double x : row) {
            std::snprintf(buf, sizeof buf, "%24s", format_number(x).c_str());
            s += buf;
        }
        s += "\n";
    }
    return s;
}

}  // namespace

std::string render(const Output& out, Format f) {
    if (out.streamed) return {};
    if (!out.text.empty()) return out.text;
    switch (f) {
        case Format::json:
        case Format::jsonl: return render_json(out);
        case Format::csv: return render_csv(out);
        case Format::table: return render_table(out);
    }
    return {};
}

}  // namespace punchkit::app
