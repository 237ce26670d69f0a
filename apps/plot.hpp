#pragma once
// Plots through gnuplot (Debian package gnuplot-nox), driven by a generated script.
// If gnuplot is missing the data files are still written and the caller is told how to plot.
#include <string>
#include <vector>

namespace punchkit::app {

struct Curve {
    std::string title;
    int column;  // 1-based data column for y (x is column 1)
};

struct PlotSpec {
    std::string title, xlabel, ylabel;
    std::string data_file;          // CSV with a header row
    std::vector<Curve> curves;
    bool logx = false, logy = false;
    std::string extra;              // more gnuplot commands (ranges, key placement)
};

/// True when a gnuplot executable is on PATH.
bool gnuplot_available();
/// Writes base.gp and renders base.png and base.svg; returns false (and leaves the script) when
/// gnuplot is missing or fails.
bool render_plot(const PlotSpec& spec, const std::string& base);

}  // namespace punchkit::app
