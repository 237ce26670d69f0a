// Reliability of the program (issue "Reliability round 2"): each test reproduces an attack that
// crashed the program, injected a command, failed silently, hung or printed an unverified number.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_runner.hpp"

using nlohmann::json;
using punchkit::test_support::run_argv;
using punchkit::test_support::run_cli;
namespace fs = std::filesystem;

namespace {

std::string scratch(const std::string& name) {
    const fs::path p = fs::path(::testing::TempDir()) / ("punchkit_rel_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(p);
    return p.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Valid UTF-8 (no cut characters).
bool valid_utf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = s[i];
        const std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        if (!len || i + len > s.size()) return false;
        for (std::size_t k = 1; k < len; ++k)
            if ((static_cast<unsigned char>(s[i + k]) >> 6) != 2) return false;
        i += len;
    }
    return true;
}

const std::vector<std::string> parabolic_case{"solve", "--punch", "parabolic", "--P", "1000", "--R", "0.1", "--h", "0.06",
                                              "--V", "4.5", "--lambda", "1", "--beta", "0.000999", "--G", "1e6", "--nu", "0.3"};

}  // namespace

TEST(CliReliability, DeeplyNestedConfigIsRefusedNotACrash) {
    const std::string cfg = scratch("deep.json");
    write(cfg, std::string(100000, '[') + std::string(100000, ']'));
    const auto r = run_argv({"solve", "--config", cfg});
    EXPECT_EQ(r.code, 2) << r.err;  // was SIGSEGV (stack overflow while the message was built)
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("config"), std::string::npos) << r.err;
    write(cfg, "{\"punch\": \"" + std::string(2 << 20, 'x') + "\"}");  // over the size limit
    EXPECT_EQ(run_argv({"solve", "--config", cfg}).code, 2);
}

TEST(CliReliability, ConfigIntegersAreRangeCheckedBeforeConversion) {
    const std::string cfg = scratch("n.json");
    write(cfg, "{\"punch\":\"parabolic\",\"P\":1000,\"R\":0.1,\"h\":0.06,\"V\":4.5,\"lambda\":1,\"beta\":0.000999,"
               "\"G\":1e6,\"nu\":0.3,\"n\":4294967360}");
    const auto r = run_argv({"solve", "--config", cfg});
    EXPECT_EQ(r.code, 2) << r.out;  // 4294967360 wrapped to n = 64 and solved
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("'n'"), std::string::npos) << r.err;
}

TEST(CliReliability, OutputPathsNeverReachAShellOrTheGnuplotScript) {
    const std::string dir = scratch("inj");
    fs::create_directories(dir);
    // a shell command substitution, and a newline that would start a gnuplot command of its own
    for (const std::string& out : std::vector<std::string>{dir + "/a'$(touch " + dir + "/PWNED)'", dir + "/b'\nsystem \"touch " + dir + "/PWNED2\"\n'"}) {
        const auto r = run_argv({"bench-report", "--max-n", "16", "--out", out});
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_TRUE(fs::exists(out + "/report.md")) << out;
    }
    EXPECT_FALSE(fs::exists(dir + "/PWNED"));
    EXPECT_FALSE(fs::exists(dir + "/PWNED2"));
}

TEST(CliReliability, BenchReportWithASmallMaxNHasNoGarbage) {
    const std::string dir = scratch("br");
    const auto r = run_argv({"bench-report", "--max-n", "16", "--out", dir});
    ASSERT_EQ(r.code, 0) << r.err;
    std::string md = slurp(dir + "/report.md");
    for (char& c : md) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(md.find("nan"), std::string::npos) << md;
    EXPECT_EQ(md.find("n = 0"), std::string::npos) << md;
    EXPECT_EQ(md.find("| 0 |"), std::string::npos) << md;
    EXPECT_NE(md.find("openmp thread(s); load average (1 min) "), std::string::npos) << md;  // timings need their context
}

TEST(CliReliability, UnwritableOutputFailsWithTheFileNamed) {
    // /proc cannot hold new directories even for root
    const auto r = run_argv({"reproduce", "--out", "/proc/punchkit_cannot_exist"});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("/proc/punchkit_cannot_exist"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos);
    // a read-only directory, as an unprivileged user when the tests run as root (permissions bind then)
    if (geteuid() == 0 && access("/usr/bin/setpriv", X_OK) == 0) {
        const std::string ro = scratch("ro");
        fs::create_directories(ro);
        chmod(fs::path(ro).parent_path().c_str(), 0777);
        chmod(ro.c_str(), 0555);
        const std::string cmd = "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups " + std::string(PUNCHKIT_CLI) +
                                " sweep --eps 8 --mu 600 --plot a --out " + ro + " >/dev/null 2>&1";
        const int status = std::system(cmd.c_str());
        EXPECT_EQ(WEXITSTATUS(status), 1) << "sweep --plot into a read-only directory";
        EXPECT_TRUE(fs::is_empty(ro));
    }
}

TEST(CliReliability, OutPathThatIsAFileIsBadInput) {
    const std::string f = scratch("afile");
    write(f, "x");
    const auto r = run_argv({"reproduce", "--out", f});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("'out'"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(f), "x");
}

TEST(CliReliability, ReproduceSaysWhichFilesItReplaced) {
    const std::string dir = scratch("rep");
    const auto first = run_argv({"reproduce", "--out", dir, "--n", "16"});
    ASSERT_EQ(first.code, 0) << first.err;
    EXPECT_EQ(first.out.find("replaced"), std::string::npos);
    const auto second = run_argv({"reproduce", "--out", dir, "--n", "16"});
    ASSERT_EQ(second.code, 0) << second.err;
    EXPECT_NE(second.out.find("replaced"), std::string::npos);
    EXPECT_NE(second.out.find("results.json"), std::string::npos);
    for (const auto& e : fs::directory_iterator(dir))  // no temporary file left behind
        EXPECT_EQ(e.path().filename().string().find(".punchkit-tmp"), std::string::npos) << e.path();
    EXPECT_TRUE(json::accept(slurp(dir + "/results.json")));
}

TEST(CliReliability, StdoutWriteFailuresAreErrors) {
    const auto full = run_argv({"rectangular"}, "/dev/full");
    EXPECT_EQ(full.code, 1);
    EXPECT_NE(full.err.find("standard output"), std::string::npos) << full.err;
    const std::string closed = std::string(PUNCHKIT_CLI) + " rectangular >&- 2>/dev/null";
    EXPECT_EQ(WEXITSTATUS(std::system(closed.c_str())), 1);
}

TEST(CliReliability, HugeLoadIsRefusedAtOnceNamingP) {
    auto args = parabolic_case;
    args[4] = "1e12";
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_argv(args);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("'P'"), std::string::npos) << r.err;
    EXPECT_LT(seconds, 30.0);  // was 820 s at 2.1 GB (a generous bound: a refusal takes about a second)
}

TEST(CliReliability, PhysicalInputsAreNamedNotDerivedOnes) {
    const auto r = run_argv({"solve", "--punch", "rectangular", "--a", "0.01", "--delta", "1e-4", "--h", "1e-305", "--V", "4.5",
                             "--lambda", "1", "--beta", "0.000999", "--G", "1e6"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("'h'"), std::string::npos) << r.err;  // eps = h/a below its range
    EXPECT_NE(r.err.find("eps"), std::string::npos) << r.err;   // and which derived quantity
}

TEST(CliReliability, OverflowIsNotPrintedAsNull) {
    const auto r = run_argv({"solve", "--punch", "rectangular", "--a", "0.01", "--delta", "1e300", "--G", "1e300", "--h", "0.06",
                             "--V", "4.5", "--lambda", "1", "--beta", "0.000999", "--nu", "0.3"});
    EXPECT_NE(r.code, 0);
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliReliability, ParabolicSolveRefinesTheRootAtTheRequestedN) {
    // the bracket comes from n = 64, the root from n = 128: it must satisfy the n = 128 equation
    // a^2 P_hat(h/a, lambda V/a) = P R / Theta_f, checked with the dimensionless command at the found eps, mu
    auto args = parabolic_case;
    args.insert(args.end(), {"--n", "128"});
    const auto r = run_argv(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["resolved"], true);
    const double a = j["a"], eps = j["eps"], mu = j["mu"], kl = j["kl"];
    char e[40], m[40], k[40];
    std::snprintf(e, sizeof e, "%.17g", eps), std::snprintf(m, sizeof m, "%.17g", mu), std::snprintf(k, sizeof k, "%.17g", kl);
    const json d = json::parse(run_argv({"parabolic", "--kappa", "1.8", "--eps", e, "--mu", m, "--kl", k, "--n", "128"}).out);
    const double theta = 1e6 / 0.7, P_hat = d["P_hat"];
    EXPECT_NEAR(a * a * P_hat / (1000 * 0.1 / theta), 1.0, 1e-12);
}

TEST(CliReliability, SlowMotionOutsideTheSupportedRangeIsRefusedAtOnce) {
    // mu = 1e-4 ran 585 s under --tol while the estimate grew from 0.48 to 4.3e3, then exited 0
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_argv({"rectangular", "--kappa", "1", "--eps", "0.25", "--mu", "1e-4", "--kl", "1000", "--tol", "1e-8"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("'mu'"), std::string::npos) << r.err;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    EXPECT_EQ(run_argv({"rectangular", "--mu", "1e-4", "--kl", "0"}).code, 0);  // no viscous part: mu plays no role
}

TEST(CliReliability, UnmetTolExitsFourWithTheResultsMarked) {
    const auto r = run_argv({"parabolic", "--tol", "1e-15", "--n", "16", "--max-n", "64"});
    EXPECT_EQ(r.code, 4) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["resolved"], false);
    // The doubling stops at --max-n, or earlier only where the estimate has reached its rounding floor (3e-13 here).
    const int n = j["n"].get<int>();
    EXPECT_TRUE(n == 64 || (n < 64 && j["error_estimate"].get<double>() <= 3e-13)) << r.out;
    EXPECT_NE(r.err.find("--tol"), std::string::npos);
    // The warning says which: --max-n, or an estimate at its floor (more n does not help).
    EXPECT_NE(r.err.find(n == 64 ? "--max-n 64 reached" : "more n does not help"), std::string::npos) << r.err;
    // A rounding floor above the tolerance stops the doubling long before --max-n, and the warning must not send the
    // user to a larger n: slow motion on a thin layer (the sine-mapped derivative rows' noise, 1.5e-13/eps). (Until round
    // 25 the thin stiff layer kappa 1, eps 0.01, mu 100, kl 10 stopped so at g's floor, 5e-9; in long double it meets
    // 1e-12.)
    const auto floor = run_argv({"parabolic", "--kappa", "1.8", "--eps", "0.01", "--mu", "0.1", "--kl", "10", "--tol", "1e-12"});
    EXPECT_EQ(floor.code, 4) << floor.err;
    EXPECT_NE(floor.err.find("more n does not help"), std::string::npos) << floor.err;
    const auto met = run_argv({"parabolic", "--tol", "1e-10", "--n", "16"});
    EXPECT_EQ(met.code, 0) << met.err;
    EXPECT_EQ(json::parse(met.out)["resolved"], true);
}

TEST(CliReliability, OversizedSweepIsRefusedBeforeAllocation) {
    std::string big, kl;
    for (int i = 1; i <= 2000; ++i) big += (i > 1 ? "," : "") + std::to_string(i);
    for (int i = 0; i < 200; ++i) kl += (i ? "," : "") + std::to_string(i);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_argv({"sweep", "--punch", "parabolic", "--eps", big, "--mu", big, "--kl", kl});
    EXPECT_EQ(r.code, 2) << r.err;  // was 75 s to std::bad_alloc
    EXPECT_NE(r.err.find("grid"), std::string::npos) << r.err;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST(CliReliability, EveryResultSaysWhetherItIsResolved) {
    // n = 2 has no estimate: unresolved, said on stderr
    const auto tiny = run_argv({"rectangular", "--n", "2"});
    ASSERT_EQ(tiny.code, 0) << tiny.err;
    EXPECT_EQ(json::parse(tiny.out)["resolved"], false);
    EXPECT_NE(tiny.err.find("warning"), std::string::npos);
    const auto good = run_argv({"parabolic", "--n", "64"});
    EXPECT_EQ(json::parse(good.out)["resolved"], true);
    EXPECT_TRUE(good.err.empty()) << good.err;
    // the thin flat layer that printed P_per_g = -198 silently
    const auto sweep = run_argv({"sweep", "--punch", "rectangular", "--eps", "1e-3", "--mu", "1", "--kl", "0", "--outputs",
                                 "P_per_g", "--format", "csv"});
    EXPECT_NE(sweep.err.find("unresolved"), std::string::npos) << sweep.err;
    EXPECT_NE(sweep.out.find(",resolved\n"), std::string::npos) << sweep.out;
    EXPECT_NE(sweep.out.find(",false\n"), std::string::npos) << sweep.out;
    // unilateral contact warns too
    const auto uni = run_argv({"rectangular", "--contact", "unilateral", "--eps", "8", "--mu", "600", "--n", "8"});
    if (uni.code == 0) {
        const bool resolved = json::parse(uni.out)["resolved"];
        EXPECT_EQ(resolved, uni.err.find("not resolved") == std::string::npos) << uni.err;
    }
}

TEST(CliReliability, SweepJsonMarksEachPointAndFailuresExitThree) {
    const auto r = run_argv({"sweep", "--punch", "parabolic", "--eps", "8", "--mu", "600", "--kl", "1000", "--outputs", "a",
                             "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["n"], 64);
    EXPECT_EQ(j["points"][0]["resolved"], true);
    // mu < 0.01 with kl > 0 is refused: that case fails, the other is printed, exit 3
    const auto f = run_argv({"sweep", "--punch", "parabolic", "--eps", "1", "--mu", "0.005,10", "--kl", "1000",
                             "--outputs", "a", "--format", "jsonl"});
    EXPECT_EQ(f.code, 3) << f.err;
    std::stringstream lines(f.out);
    std::string first, second;
    std::getline(lines, first), std::getline(lines, second);
    EXPECT_TRUE(json::parse(first)["a"].is_null());
    EXPECT_TRUE(json::parse(first).contains("failure"));
    EXPECT_TRUE(json::parse(second)["a"].is_number());
    EXPECT_EQ(json::parse(second)["index"], 1);
}

TEST(CliReliability, InterruptedSweepKeepsTheRowsItComputed) {
    const std::string out = scratch("sweep.csv");
    std::string mus;
    for (int i = 1; i <= 60; ++i) mus += (i > 1 ? "," : "") + std::to_string(i);
    std::vector<std::string> storage{PUNCHKIT_CLI, "sweep", "--punch", "parabolic", "--eps", "0.25,1,8", "--mu", mus,
                                     "--n", "256", "--threads", "1"};
    std::vector<char*> argv;
    for (auto& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    // wait until two rows are there (header: 3 comment lines + column names), then interrupt
    int lines = 0;
    for (int i = 0; i < 4800 && lines < 6; ++i) {  // up to 240 s (sanitizer builds are slow)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        const std::string s = slurp(out);
        lines = static_cast<int>(std::count(s.begin(), s.end(), '\n'));
    }
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was interrupted: make it longer";
    const std::string s = slurp(out);
    EXPECT_GE(std::count(s.begin(), s.end(), '\n'), 6) << s;  // was 0 bytes
    EXPECT_NE(s.find("kappa,eps,mu,kl,a"), std::string::npos) << s;
}

TEST(CliReliability, FormatsAndEmptyValuesAreValidated) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{"rectangular", "--format", "text"},
                                                 {"kernel", "--kl", "", "--w", "1"},
                                                 {"rectangular", "--eps", ""},
                                                 {"solve", "--format", "xml"},
                                                 {"sweep", "--format", "text"}}) {
        const auto r = run_argv(args);
        EXPECT_EQ(r.code, 2) << args[1] << " " << args[2];
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    const auto fmt = run_argv({"rectangular", "--format", "text"});
    EXPECT_NE(fmt.err.find("json, csv, table"), std::string::npos) << fmt.err;  // the allowed ones listed
    const auto empty = run_argv({"kernel", "--kl", ""});
    EXPECT_NE(empty.err.find("--kl"), std::string::npos) << empty.err;
    EXPECT_NE(empty.err.find("''"), std::string::npos) << empty.err;  // the text typed, not 0
    const auto conv = run_argv({"rectangular", "--n", "1e3"});
    EXPECT_EQ(conv.code, 2);
    EXPECT_NE(conv.err.find("[2, 4096]"), std::string::npos) << conv.err;  // the allowed range
    const auto utf = run_argv({"rectangular", "--variant", std::string(70, 'x') + "\xc3\xa9\xc3\xa9\xc3\xa9" + std::string(200, 'y')});
    EXPECT_EQ(utf.code, 2);
    EXPECT_TRUE(valid_utf8(utf.err)) << utf.err;
    const auto bad = run_argv({"rectangular", "--variant", "\xff\xfe"});
    EXPECT_TRUE(valid_utf8(bad.err)) << bad.err;
}

TEST(CliReliability, KernelPointsFromARangeOrAFile) {
    // more points than the OS argument limit allows as a list: a range and a file give the same values
    const auto range = run_argv({"kernel", "--w", "-2:2:20001", "--format", "csv"});
    ASSERT_EQ(range.code, 0) << range.err;
    EXPECT_EQ(std::count(range.out.begin(), range.out.end(), '\n'), 20001 + 6);  // 5 scalar lines, header, rows
    const std::string f = scratch("w.txt");
    write(f, "-1.5\n0.25  1,\n");
    const auto file = run_argv({"kernel", "--w", "@" + f});
    const auto list = run_argv({"kernel", "--w", "-1.5,0.25,1"});
    ASSERT_EQ(file.code, 0) << file.err;
    EXPECT_EQ(file.out, list.out);
    for (const std::string bad : {"1:2", "1:2:0", "a:2:3", "@/nonexistent/w"}) EXPECT_EQ(run_argv({"kernel", "--w", bad}).code, 2) << bad;
}
