// The friction outputs and the physical workflow as users' scripts call them (issue "Friction,
// dissipation and the physical workflow"): field names, list rows, consistency of T, T/P and T V.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"

using nlohmann::json;
using punchkit::test_support::run_argv;

namespace {
const std::vector<std::string> material{"--R", "0.1", "--h", "0.01", "--lambda", "0.01", "--beta", "0.001", "--G", "1e7", "--nu", "0.45"};
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}
}  // namespace

TEST(CliFriction, ParabolicJsonHasFrictionEqualToGammaMinusE) {
    const auto r = run_argv({"parabolic", "--eps", "8", "--mu", "600", "--kl", "1001"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_DOUBLE_EQ(j["friction"].get<double>(), j["gamma"].get<double>() - j["e"].get<double>());
    EXPECT_NEAR(j["friction"].get<double>(), 1.3127 + 0.1689, 2e-4);  // the paper's printed gamma and e
    EXPECT_TRUE(j["version"].is_string());
    const auto v = run_argv({"--version"});
    EXPECT_EQ(v.code, 0);
    EXPECT_EQ(v.out.rfind("punchkit ", 0), 0u) << v.out;
    const auto s = run_argv({"sweep", "--eps", "8", "--mu", "600", "--kl", "1001", "--outputs", "friction", "--format", "jsonl"});
    EXPECT_DOUBLE_EQ(json::parse(s.out)["friction"].get<double>(), j["friction"].get<double>());
}

TEST(CliFriction, SolveWithAListOfSpeedsGivesOneRowPerSpeed) {
    const auto r = run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "0.3,1,10", "--format", "csv"}, material));
    ASSERT_EQ(r.code, 0) << r.err;
    std::stringstream lines(r.out);
    std::string header, row;
    std::getline(lines, header);
    EXPECT_EQ(header.rfind("V,P,a,", 0), 0u) << header;
    for (const char* col : {"friction_coefficient", "dissipation", "error_estimate", "resolved", "T"})
        EXPECT_NE(header.find(col), std::string::npos) << col;
    int rows = 0;
    while (std::getline(lines, row)) ++rows;
    EXPECT_EQ(rows, 3);
    const auto j = run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "0.3,1,10"}, material));
    const json cases = json::parse(j.out);
    ASSERT_TRUE(cases.is_array());
    ASSERT_EQ(cases.size(), 3u);
    for (const auto& c : cases) {
        const double T = c["T"], V = c["V"], P = c["P"];
        EXPECT_NEAR(c["friction_coefficient"].get<double>(), T / P, 1e-12 * std::fabs(T / P));
        EXPECT_NEAR(c["dissipation"].get<double>(), T * V, 1e-12 * std::fabs(T * V));
    }
    // the single-speed case equals the corresponding row
    const json one = json::parse(run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "1"}, material)).out);
    EXPECT_DOUBLE_EQ(one["T"].get<double>(), cases[1]["T"].get<double>());
}

TEST(CliFriction, SolveTakesTheDimensionlessCommandsOptions) {
    const auto t = run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "1", "--tol", "1e-12", "--x", "-0.5,0,0.5"}, material));
    ASSERT_EQ(t.code, 0) << t.err;
    const json j = json::parse(t.out);
    EXPECT_EQ(j["resolved"], true);
    EXPECT_LE(j["error_estimate"].get<double>(), 1e-12);
    EXPECT_EQ(j["points"].size(), 3u);
    const auto u = run_argv({"solve", "--punch", "rectangular", "--a", "0.01", "--delta", "1e-4", "--h", "0.08", "--V", "6", "--lambda",
                             "1", "--beta", "0.000999", "--G", "1e6", "--contact", "unilateral"});
    ASSERT_EQ(u.code, 0) << u.err;
    const json k = json::parse(u.out);
    EXPECT_LT(k["contact"][1].get<double>(), 0.01);  // eps = 8, mu = 600: the trailing part separates
    EXPECT_EQ(k["T"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(k["moment"].get<double>(), k["P"].get<double>() * k["e"].get<double>());
    // a silent unresolved result was the complaint: an unresolved case warns (this slow-speed case, mu = 0.019, kl = 9, is
    // resolved at the default n since the windowed split runs on sine-mapped nodes: estimate 1.5e-7, error 4.5e-9
    // against Chebyshev nodes at n = 1024; at n = 16 it is not)
    const auto slow = run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "0.01", "--n", "16"}, material));
    EXPECT_EQ(json::parse(slow.out)["resolved"], false);
    EXPECT_NE(slow.err.find("not resolved"), std::string::npos) << slow.err;
    const auto fine = run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "0.01"}, material));
    EXPECT_EQ(json::parse(fine.out)["resolved"], true) << fine.err;
}

TEST(CliFriction, SolvePlotsFrictionAgainstSpeed) {
    const std::string dir = ::testing::TempDir() + "punchkit_solve_plot_" + std::to_string(getpid());
    std::filesystem::remove_all(dir);
    const auto r = run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "0.3,1,10", "--plot", "friction", "--out", dir}, material));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/solve_friction.csv"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/solve_friction.png"));
    EXPECT_EQ(run_argv(with({"solve", "--punch", "parabolic", "--P", "1000", "--V", "1", "--plot", "a"}, material)).code, 2);
}
