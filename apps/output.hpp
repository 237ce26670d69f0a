#pragma once
// One result of a command: named scalars plus a table of points, rendered as JSON
// ({scalars..., "points":[{column: value}, ...]}), CSV (scalars as '# key=value' lines,
// then a header row) or an aligned text table.
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace punchkit::app {

using Scalar = std::variant<double, long, std::string, std::vector<double>>;

struct Output {
    std::vector<std::pair<std::string, Scalar>> scalars;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;

    void set(std::string key, Scalar v) { scalars.emplace_back(std::move(key), std::move(v)); }
};

enum class Format { json, csv, table, text };  // text: the scalar 'text' verbatim
Format parse_format(const std::string& s);
std::string render(const Output& out, Format f);

}  // namespace punchkit::app
