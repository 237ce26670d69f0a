#pragma once
// One result of a command: named scalars plus a table of points, rendered as JSON
// ({scalars..., "points":[{column: value}, ...]}), CSV (scalars as '# key=value' lines,
// then a header row) or an aligned text table; or, for the report commands, plain text.
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace punchkit::app {

using Scalar = std::variant<double, long, std::string, std::vector<double>, bool>;

struct Output {
    std::vector<std::pair<std::string, Scalar>> scalars;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    /// Rows made while they are printed, instead of `rows` (many points: no table of rows in memory):
    /// row(i, values) sets the columns.size() values of row i < generated_rows.
    std::size_t generated_rows = 0;
    std::function<void(std::size_t i, double* values)> row;
    std::string text;      ///< report commands: printed verbatim instead of the scalars and rows
    bool streamed = false;  ///< already written row by row (sweep): nothing more to print
    int exit_code = 0;      ///< 0, or 4 (a --tol not met), 3 (cases failed): results are still printed

    void set(std::string key, Scalar v) { scalars.emplace_back(std::move(key), std::move(v)); }
    void set(std::string key, const char* v) = delete;  // would become a bool: pass a std::string
};

enum class Format { json, csv, table, jsonl };
/// json, csv or table (and jsonl where `allow_jsonl`); anything else is InvalidParameter naming 'format'.
Format parse_format(const std::string& s, bool allow_jsonl = false);

/// Where a command's standard output goes, as it is produced (throws IoError when it cannot be written).
using OutputSink = std::function<void(std::string_view)>;

/// Writes the output's text to the sink in pieces of about 64 KB (a streamed output: only an empty piece, the
/// sink's last flush). Fresh pages for one big string cost more than the formatting on the measured VM.
void write_output(const Output& out, Format f, const OutputSink& sink);

}  // namespace punchkit::app
