// The command-line interface as users' scripts call it (kernel issue: exact flags and JSON fields).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using punchkit::test_support::run_cli;
using nlohmann::json;

TEST(CliKernel, JsonHasTheDocumentedFields) {
    const auto r = run_cli("kernel --kappa 1.8 --eps 0.25 --mu 600 --kl 1000 --w -2,-0.5,0.01,1");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    for (const char* k : {"kappa", "eps", "mu", "kl", "method", "points"}) EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["method"], "fast");
    ASSERT_EQ(j["points"].size(), 4u);
    for (const auto& pt : j["points"])
        for (const char* k : {"w", "F1", "F2", "F3", "F4", "K2", "F", "dFdw", "G"}) EXPECT_TRUE(pt[k].is_number()) << k;
    // F1 at t = w/eps = 4 against mpmath (1.3852928196826080268), printed with 17 digits
    EXPECT_NEAR(j["points"][3]["F1"].get<double>(), 1.3852928196826080268, 1e-15);
    EXPECT_NE(r.out.find("1.3852928196826"), std::string::npos);
}

TEST(CliKernel, FastAndReferenceAgree) {
    const auto a = json::parse(run_cli("kernel --w -1.5,0.3 --method fast").out);
    const auto b = json::parse(run_cli("kernel --w -1.5,0.3 --method reference").out);
    EXPECT_EQ(b["method"], "reference");
    for (int i = 0; i < 2; ++i)
        for (const char* k : {"F1", "F2", "F3", "K2"})
            EXPECT_NEAR(a["points"][i][k].get<double>(), b["points"][i][k].get<double>(), 1e-13) << k;
}

TEST(CliKernel, SingularValuesAtZeroAreNullOrContinuous) {
    const json j = json::parse(run_cli("kernel --w 0").out);
    const auto& pt = j["points"][0];
    EXPECT_TRUE(pt["dFdw"].is_null());
    EXPECT_TRUE(pt["G"].is_number());
    EXPECT_NEAR(pt["F4"].get<double>(), 0.57721566490153286, 1e-15);  // Euler's gamma
}

TEST(CliKernel, CsvAndTableFormats) {
    const auto csv = run_cli("kernel --w 0.5 --format csv");
    ASSERT_EQ(csv.code, 0);
    EXPECT_NE(csv.out.find("w,F1,F2,F3,F4,K2,F,dFdw,G"), std::string::npos);
    const auto table = run_cli("kernel --w 0.5 --format table");
    ASSERT_EQ(table.code, 0);
    EXPECT_NE(table.out.find("kappa = 1.8"), std::string::npos);
}

TEST(CliKernel, BadInputNamesTheParameterAndPrintsNothing) {
    struct Case { const char* args; const char* name; };
    for (Case c : {Case{"--eps 0", "eps"}, Case{"--eps -1", "eps"}, Case{"--mu 0", "mu"}, Case{"--kl -2", "kl"},
                   Case{"--kappa 3.5", "kappa"}, Case{"--kappa 0.5", "kappa"}, Case{"--kappa nan", "kappa"},
                   Case{"--eps abc", "eps"}, Case{"--w 0.1,zz", "w"}, Case{"--w 3", "w"}, Case{"--w nan", "w"},
                   Case{"--method slow", "method"}, Case{"--format xml", "format"}}) {
        const auto r = run_cli(std::string("kernel ") + c.args);
        EXPECT_EQ(r.code, 2) << c.args;
        EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
        EXPECT_NE(r.err.find(c.name), std::string::npos) << c.args << ": " << r.err;
    }
}

TEST(CliRectangular, JsonHasTheDocumentedFields) {
    const auto r = run_cli("rectangular --kappa 1.8 --eps 0.25 --mu 600 --kl 1000 --n 64 --x -0.9,0,0.9");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    for (const char* k : {"kappa", "eps", "mu", "kl", "n", "variant", "P_per_g", "e_over_a", "sif_left", "sif_right",
                          "min_Phi", "error_estimate"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["variant"], "spectral");
    EXPECT_EQ(j["n"], 64);
    ASSERT_EQ(j["points"].size(), 3u);
    for (const auto& pt : j["points"]) {
        const double x = pt["x"], phi = pt["Phi"], p = pt["p"];
        EXPECT_NEAR(phi, p * std::sqrt(1 - x * x), 1e-14);  // Phi = p sqrt(1 - x^2)
    }
    EXPECT_LT(j["error_estimate"].get<double>(), 1e-8);
}

TEST(CliRectangular, WarnsAboutTensionAndRejectsBadN) {
    const auto r = run_cli("rectangular --eps 8 --mu 600 --kl 1000");
    ASSERT_EQ(r.code, 0);
    EXPECT_NE(r.err.find("min_Phi"), std::string::npos);
    for (const char* bad : {"--n 1", "--n 100000", "--n abc", "--variant exact", "--x 1.5"}) {
        const auto b = run_cli(std::string("rectangular ") + bad);
        EXPECT_EQ(b.code, 2) << bad;
        EXPECT_TRUE(b.out.empty()) << bad;
    }
}

TEST(CliSolve, PhysicalCaseJsonFields) {
    const auto r = run_cli("solve --punch parabolic --P 1000 --R 0.1 --h 0.06 --V 4.5 --lambda 1 --beta 0.000999 "
                           "--G 1e6 --nu 0.3 --n 64 --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    for (const char* k : {"punch", "a", "eps", "mu", "kl", "kappa", "gamma", "e", "delta", "P", "error_estimate", "points"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_NEAR(j["P"].get<double>(), 1000.0, 1e-9);
    EXPECT_NEAR(j["kl"].get<double>(), 1 / 0.000999 - 1, 1e-9);
    EXPECT_NEAR(j["eps"].get<double>() * j["a"].get<double>(), 0.06, 1e-15);  // eps = h/a
}

TEST(CliSolve, ConfigFileAndErrors) {
    const std::string cfg = ::testing::TempDir() + "punchkit_case_" + std::to_string(getpid()) + ".json";
    FILE* f = std::fopen(cfg.c_str(), "w");
    std::fputs("{\"punch\":\"rectangular\",\"a\":0.01,\"delta\":1e-4,\"h\":0.0025,\"V\":6,\"lambda\":1,\"beta\":0.000999000999,"
               "\"G\":1e6,\"nu\":0.3}", f);
    std::fclose(f);
    const auto ok = run_cli("solve --config " + cfg);
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(json::parse(ok.out)["punch"], "rectangular");
    const auto over = run_cli("solve --config " + cfg + " --delta 2e-4");  // flags override the file
    EXPECT_NEAR(json::parse(over.out)["P"].get<double>(), 2 * json::parse(ok.out)["P"].get<double>(), 1e-9);
    const auto missing = run_cli("solve --config /nonexistent.json");
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("config"), std::string::npos);
    const auto bad = run_cli("solve --punch parabolic --P -5 --R 0.1 --h 0.06 --V 4.5 --lambda 1 --beta 0.001 --G 1e6");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("'P'"), std::string::npos);
    EXPECT_TRUE(bad.out.empty());
}

TEST(CliSweep, GridWithRequestedOutputsOnly) {
    const auto r = run_cli("sweep --punch parabolic --eps 0.25,8 --mu 600,1000 --outputs a,gamma --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_EQ(j["points"].size(), 4u);
    for (const auto& p : j["points"]) {
        EXPECT_TRUE(p.contains("a"));
        EXPECT_FALSE(p.contains("g"));  // not requested, not computed
    }
    // the eps = 8, mu = 600 case equals the single-case command
    const json one = json::parse(run_cli("parabolic --eps 8 --mu 600 --kl 1000").out);
    EXPECT_DOUBLE_EQ(j["points"][2]["a"].get<double>(), one["a"].get<double>());
    const auto bad = run_cli("sweep --outputs a,P_per_g");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("outputs"), std::string::npos);
}

TEST(CliRectangular, UnilateralContactZone) {
    const auto r = run_cli("rectangular --eps 8 --mu 600 --kl 1000 --contact unilateral --x -0.9,0.5");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_TRUE(j["contact"].is_array());
    EXPECT_EQ(j["contact"][0].get<double>(), -1.0);
    EXPECT_LT(j["contact"][1].get<double>(), 0.0);
    EXPECT_EQ(j["points"][1]["p"].get<double>(), 0.0);  // x = 0.5 is off the zone
    EXPECT_GT(j["points"][0]["p"].get<double>(), 0.0);
    EXPECT_EQ(run_cli("rectangular --contact partial").code, 2);
}

TEST(CliNodes, SineMappedNodesAreSelectableAndReported) {
    // Automatic choice from kl/mu >= 150, forced choices, and bad values (exit 2, parameter named).
    const json a = json::parse(run_cli("rectangular --eps 0.25 --mu 1 --kl 1000 --n 128").out);
    EXPECT_EQ(a["scheme"], "sine-mapped");
    const json c = json::parse(run_cli("rectangular --eps 0.25 --mu 1 --kl 1000 --n 128 --nodes chebyshev").out);
    EXPECT_EQ(c["scheme"], "separable");
    EXPECT_NEAR(a["P_per_g"].get<double>(), c["P_per_g"].get<double>(), 1e-7 * c["P_per_g"].get<double>());
    const json p = json::parse(run_cli("parabolic --eps 8 --mu 1000 --kl 1000 --n 64 --nodes sine-mapped").out);
    EXPECT_EQ(p["scheme"], "sine-mapped");
    for (const char* bad : {"rectangular --nodes gauss", "parabolic --nodes sine-mapped --variant paper",
                            "parabolic --mu 0.005 --nodes sine-mapped"}) {
        const auto r = run_cli(bad);
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_TRUE(r.out.empty()) << bad;
        EXPECT_TRUE(r.err.find("nodes") != std::string::npos || r.err.find("mu") != std::string::npos) << r.err;
    }
}

namespace {
// "a,gamma,e,g,error_estimate" of `punchkit parabolic` (its "# name=value" lines), the sweep's CSV text.
std::string single_case_values(const std::string& eps, const std::string& mu) {
    const auto r = run_cli("parabolic --eps " + eps + " --mu " + mu + " --kl 1000 --format csv");
    std::string out;
    for (const char* name : {"a", "gamma", "e", "g", "error_estimate"}) {
        const std::string key = std::string("# ") + name + "=";
        const std::size_t at = r.out.find(key);
        if (at == std::string::npos) return "missing " + key;
        out += (out.empty() ? "" : ",") + r.out.substr(at + key.size(), r.out.find('\n', at) - at - key.size());
    }
    return out;
}
}  // namespace

// A sweep shares kernel tables, FFTW plans and the separable log part between its cases (issue 18): every row must
// hold the very digits of the case solved alone, whatever the sweep's order, size, repeats and thread count.
TEST(CliSweep, RowsEqualTheSingleCaseSolveDigitForDigit) {
    for (const std::string grid : {"--eps 8,0.25,1.3 --mu 600,10,600", "--eps 1.3,0.25,8 --mu 10,600 --threads 1"}) {
        const auto r = run_cli("sweep --punch parabolic " + grid + " --kl 1000 --outputs a,gamma,e,g,error_estimate --format csv");
        ASSERT_EQ(r.code, 0) << r.err;
        std::istringstream lines(r.out);
        int rows = 0;
        for (std::string line; std::getline(lines, line);) {
            if (line.empty() || line[0] == '#' || line[0] == 'k') continue;  // comments, header
            std::vector<std::string> f;
            std::istringstream cells(line);
            for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
            ASSERT_EQ(f.size(), 10u) << line;
            const std::string values = f[4] + "," + f[5] + "," + f[6] + "," + f[7] + "," + f[8];
            EXPECT_EQ(values, single_case_values(f[1], f[2])) << grid << ": eps " << f[1] << " mu " << f[2];
            ++rows;
        }
        EXPECT_GE(rows, 6) << grid;
    }
}
