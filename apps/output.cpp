#include "output.hpp"

#include <algorithm>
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

// The text of an Output in three parts, head (scalars, column header), rows and tail, so that rows can be
// written as they are formatted.
class Renderer {
public:
    Renderer(const Output& out, Format f) : out_(out), f_(f) {
        if (f_ == Format::json || f_ == Format::jsonl)  // what JsonWriter writes before each value of a row
            for (std::size_t c = 0; c < out.columns.size(); ++c) {
                JsonWriter key;
                key.begin_object().number(out.columns[c].c_str(), 0.0);
                const std::string& k = key.str();  // {"name":0
                keys_.push_back((c ? "," : "") + k.substr(1, k.size() - 2));
                json_row_bytes_ += keys_.back().size() + max_number_chars;
            }
    }
    void head(std::string& s) const;
    void row(std::string& s, const double* v, std::size_t count);
    void tail(std::string& s) const {
        if (f_ == Format::json || f_ == Format::jsonl) s += "]}\n";
    }

private:
    const Output& out_;
    Format f_;
    std::vector<std::string> keys_;  // JSON: ,"column":
    std::size_t json_row_bytes_ = 3;  // at most
    std::size_t rows_ = 0;
};

void Renderer::head(std::string& s) const {
    if (f_ == Format::csv) {
        for (const auto& [key, v] : out_.scalars) s += "# " + key + "=" + scalar_text(v) + "\n";
        for (std::size_t c = 0; c < out_.columns.size(); ++c) s += (c ? "," : "") + out_.columns[c];
        s += "\n";
        return;
    }
    if (f_ == Format::table) {
        for (const auto& [key, v] : out_.scalars) s += key + " = " + scalar_text(v) + "\n";
        char buf[64];
        for (const auto& c : out_.columns) {
            std::snprintf(buf, sizeof buf, "%24s", c.c_str());
            s += buf;
        }
        s += "\n";
        return;
    }
    JsonWriter j;
    j.begin_object();
    for (const auto& [key, v] : out_.scalars) {
        if (auto d = std::get_if<double>(&v)) j.number(key.c_str(), *d);
        else if (auto l = std::get_if<long>(&v)) j.integer(key.c_str(), *l);
        else if (auto t = std::get_if<std::string>(&v)) j.string(key.c_str(), *t);
        else if (auto b = std::get_if<bool>(&v)) j.boolean(key.c_str(), *b);
        else j.numbers(key.c_str(), std::get<std::vector<double>>(v));
    }
    j.begin_array("points");
    s += j.str();
}

void Renderer::row(std::string& s, const double* v, std::size_t count) {
    if (f_ == Format::csv) {
        for (std::size_t c = 0; c < count; ++c) {
            if (c) s += ',';
            append_number(s, v[c]);
        }
        s += "\n";
    } else if (f_ == Format::table) {
        char buf[64];
        for (std::size_t c = 0; c < count; ++c) {
            std::snprintf(buf, sizeof buf, "%24s", format_number(v[c]).c_str());
            s += buf;
        }
        s += "\n";
    } else {  // written in place: one resize a row instead of an append (and its checks) per piece
        const std::size_t start = s.size();
        s.resize(start + json_row_bytes_);
        char* p = s.data() + start;
        if (rows_++) *p++ = ',';
        *p++ = '{';
        for (std::size_t c = 0; c < keys_.size(); ++c) {
            p = std::copy(keys_[c].begin(), keys_[c].end(), p);
            p = write_number(p, v[c]);
        }
        *p++ = '}';
        s.resize(p - s.data());
    }
}

}  // namespace

void write_output(const Output& out, Format f, const OutputSink& sink) {
    if (out.streamed) return sink({});
    if (!out.text.empty()) return sink(out.text);
    constexpr std::size_t piece = 1 << 16;
    Renderer r(out, f);
    std::string s;
    s.reserve(2 * piece);
    r.head(s);
    std::vector<double> values(out.columns.size());
    const std::size_t rows = out.row ? out.generated_rows : out.rows.size();
    for (std::size_t i = 0; i < rows; ++i) {
        if (out.row) out.row(i, values.data());
        const std::vector<double>& v = out.row ? values : out.rows[i];
        r.row(s, v.data(), v.size());
        if (s.size() >= piece) sink(s), s.clear();
    }
    r.tail(s);
    sink(s);
}

}  // namespace punchkit::app
