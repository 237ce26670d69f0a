#include "plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace punchkit::app {
namespace {

std::atomic<pid_t> running_child{0};

// A gnuplot single-quoted string: '' stands for ', control characters (which would end the
// command) become spaces.
std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        if (c == '\'') q += "''";
        else q += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
    return q + "'";
}

// Okabe and Ito's colour-blind-safe palette, with dash patterns for grey-scale prints.
const char* const palette =
    "set linetype 1 lc rgb '#0072B2' dt 1\nset linetype 2 lc rgb '#D55E00' dt 2\nset linetype 3 lc rgb '#009E73' dt 3\n"
    "set linetype 4 lc rgb '#000000' dt 4\nset linetype 5 lc rgb '#CC79A7' dt 5\nset linetype 6 lc rgb '#E69F00' dt 6\n"
    "set linetype 7 lc rgb '#56B4E9' dt 1\nset linetype 8 lc rgb '#F0E442' dt 2\nset linetype cycle 8\n";

std::string script(const PlotSpec& spec, const std::string& name) {
    std::string gp = std::string("set datafile separator ','\nset datafile missing 'null'\nset key outside right top box\nset grid\n") +
                     palette;
    if (spec.zero_line) gp += "set xzeroaxis lt -1 lw 1\n";
    if (spec.motion_arrow)
        gp += "set arrow 1 from graph 0.22, graph 0.93 to graph 0.04, graph 0.93 lw 2 lc rgb '#444444'\n"
              "set label 1 'motion of the punch' at graph 0.23, graph 0.93 left tc rgb '#444444'\n";
    gp += "set title " + quote(spec.title) + "\nset xlabel " + quote(spec.xlabel) + "\nset ylabel " + quote(spec.ylabel) + "\n";
    if (spec.logx) gp += "set logscale x\nset format x '10^{%T}'\n";
    if (spec.logy) gp += "set logscale y\nset format y '10^{%T}'\n";
    gp += spec.extra + "\n";
    std::string plot = "plot ";
    for (std::size_t i = 0; i < spec.curves.size(); ++i) {
        const Curve& c = spec.curves[i];
        plot += (i ? ", " : "") + quote(c.data_file.empty() ? spec.data_file : c.data_file) + " using " +
                std::to_string(c.x_column) + ":" + std::to_string(c.column) + " skip 1 with " +
                (c.style.empty() ? spec.style : c.style) + (c.title.empty() ? " notitle" : " title " + quote(c.title));
    }
    // `out`: the output's base name; punchkit passes a temporary one (-e) and renames the files after
    gp += "if (!exists('out')) out = " + quote(name) + "\n";
    for (const char* term : {"pngcairo size 1000,620 enhanced font ',11'", "svg size 1000,620 enhanced"}) {
        const std::string ext = std::string(term).rfind("png", 0) == 0 ? ".png" : ".svg";
        gp += std::string("set terminal ") + term + "\nset output out.'" + ext + "'\n" + plot + "\nunset output\n";
    }
    return gp;
}

// Runs `gnuplot -e "out='<out>'" script` in dir, stderr to log, without a shell; true when it exits 0.
bool run_gnuplot(const std::string& dir, const std::string& script_name, const std::string& out, const std::string& log_name) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, log_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::string prog = "gnuplot", e = "-e", set_out = "out='" + out + "'", arg = script_name;  // out: our own name
    char* argv[] = {prog.data(), e.data(), set_out.data(), arg.data(), nullptr};
    posix_spawnattr_t attr;  // the child gets default signal actions (the program ignores SIGPIPE)
    posix_spawnattr_init(&attr);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, "gnuplot", &fa, &attr, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) return false;
    running_child = pid;
    int status = 0;
    pid_t w;
    while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
    }
    running_child = 0;
    return w == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

bool gnuplot_available() {
    const char* path = std::getenv("PATH");
    std::string p = path ? path : "/usr/bin:/bin";
    std::size_t pos = 0;
    while (pos <= p.size()) {
        const std::size_t colon = p.find(':', pos);
        const std::string d = p.substr(pos, colon == std::string::npos ? std::string::npos : colon - pos);
        if (!d.empty() && ::access((d + "/gnuplot").c_str(), X_OK) == 0) return true;
        if (colon == std::string::npos) break;
        pos = colon + 1;
    }
    return false;
}

bool render_plot(const PlotSpec& spec, OutputDir& dir, const std::string& name) {
    dir.write(name + ".gp", script(spec, name));
    if (!gnuplot_available()) return false;
    const std::string log = name + ".gnuplot.log", partial = ".punchkit-partial-" + name;
    if (!run_gnuplot(dir.path(), name + ".gp", partial, log)) {
        for (const char* ext : {".png", ".svg"}) std::remove(dir.file(partial + ext).c_str());
        throw IoError("gnuplot failed on '" + dir.file(name + ".gp") + "' (its messages: '" + dir.file(log) + "')");
    }
    std::remove(dir.file(log).c_str());
    for (const char* ext : {".png", ".svg"}) dir.commit(partial + ext, name + ext);
    return true;
}

void kill_plot_children() noexcept {
    const pid_t pid = running_child.load();
    if (pid > 0) ::kill(pid, SIGTERM);
}

}  // namespace punchkit::app
