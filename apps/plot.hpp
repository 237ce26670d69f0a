#pragma once
// Plots through gnuplot (Debian package gnuplot-nox), driven by a generated script. gnuplot runs
// without a shell (posix_spawnp with an argument vector) in the output directory, and the script
// names only files relative to it, so no user-given path or string reaches a shell or the script's
// syntax. If gnuplot is missing the data files are still written and the caller is told how to plot.
#include <string>
#include <vector>

#include "files.hpp"

namespace punchkit::app {

struct Curve {
    std::string title;
    int column;             ///< 1-based data column for y
    std::string data_file{};  ///< file name in the output directory; empty: PlotSpec::data_file
    int x_column = 1;
    std::string style{};    ///< empty: PlotSpec::style
};

struct PlotSpec {
    std::string title, xlabel, ylabel;
    std::string data_file;          ///< CSV with a header row, a file name in the output directory
    std::vector<Curve> curves;
    bool logx = false, logy = false;
    std::string style = "linespoints pointinterval 25 lw 2";
    bool zero_line = false;         ///< draw y = 0 (pressures that go negative)
    bool motion_arrow = false;      ///< mark the direction of motion (the punch moves toward -x)
    std::string extra;              ///< more gnuplot commands (ranges, key placement); program text only
};

/// True when a gnuplot executable is on PATH.
bool gnuplot_available();
/// Writes dir/name.gp and renders dir/name.png and dir/name.svg (under temporary names, renamed
/// when gnuplot succeeds). Returns false when gnuplot is missing (the script stays); throws IoError
/// when gnuplot fails (its messages are in dir/name.gnuplot.log).
bool render_plot(const PlotSpec& spec, OutputDir& dir, const std::string& name);

/// Ends a running gnuplot child (for the program's SIGINT/SIGTERM handler; async-signal-safe).
void kill_plot_children() noexcept;

}  // namespace punchkit::app
