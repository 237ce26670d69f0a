#include "plot.hpp"

#include <cstdlib>
#include <fstream>

namespace punchkit::app {

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

namespace {
std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += (c == '\'') ? std::string("''") : std::string(1, c);
    return q + "'";
}
}  // namespace

bool render_plot(const PlotSpec& spec, const std::string& base) {
    std::ofstream gp(base + ".gp");
    gp << "set datafile separator ','\n"
       << "set key outside right top box\n"
       << "set grid\n"
       << "set title " << quote(spec.title) << "\n"
       << "set xlabel " << quote(spec.xlabel) << "\n"
       << "set ylabel " << quote(spec.ylabel) << "\n";
    if (spec.logx) gp << "set logscale x\nset format x '10^{%T}'\n";
    if (spec.logy) gp << "set logscale y\nset format y '10^{%T}'\n";
    gp << spec.extra << "\n";
    std::string plot = "plot ";
    for (std::size_t i = 0; i < spec.curves.size(); ++i) {
        if (i) plot += ", ";
        plot += quote(spec.data_file) + " using 1:" + std::to_string(spec.curves[i].column) +
                " skip 1 with linespoints pointinterval 25 lw 2 title " + quote(spec.curves[i].title);
    }
    for (const char* term : {"pngcairo size 1000,620 enhanced font ',11'", "svg size 1000,620 enhanced"}) {
        const std::string ext = std::string(term).rfind("png", 0) == 0 ? ".png" : ".svg";
        gp << "set terminal " << term << "\nset output " << quote(base + ext) << "\n" << plot << "\nunset output\n";
    }
    gp.close();
    if (!gnuplot_available()) return false;
    const std::string cmd = "gnuplot " + quote(base + ".gp") + " 2>" + quote(base + ".gnuplot.log");
    const bool ok = std::system(cmd.c_str()) == 0;
    if (ok) std::remove((base + ".gnuplot.log").c_str());
    return ok;
}

}  // namespace punchkit::app
