// Retardation spectra on the command line (issue 17): --spectrum in kernel/rectangular/parabolic/sweep,
// solve --material (JSON creep or relaxation form, CSV), and their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

using nlohmann::json;
using punchkit::test_support::run_argv;

namespace {

std::string example(const char* name) { return std::string(PUNCHKIT_SOURCE_DIR) + "/examples/materials/" + name; }

std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST(CliSpectrum, OneTermSpectrumEqualsKlMu) {
    for (const char* cmd : {"kernel", "rectangular", "parabolic"}) {
        const auto a = run_argv({cmd, "--eps", "0.5", "--spectrum", "50:3", "--format", "json"});
        const auto b = run_argv({cmd, "--eps", "0.5", "--kl", "50", "--mu", "3", "--format", "json"});
        ASSERT_EQ(a.code, 0) << a.err;
        ASSERT_EQ(b.code, 0) << b.err;
        json ja = json::parse(a.out), jb = json::parse(b.out);
        EXPECT_EQ(ja["spectrum"], "50:3");
        ja.erase("spectrum");
        EXPECT_EQ(ja, jb) << cmd;
    }
}

TEST(CliSpectrum, TwoTermsSolveAndReportTheirScheme) {
    const auto r = run_argv({"parabolic", "--spectrum", "300:20,700:2000", "--n", "64", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_TRUE(j["resolved"].get<bool>());
    EXPECT_LT(j["error_estimate"].get<double>(), 1e-10);
    EXPECT_EQ(j["spectrum"], "300:20,700:2000");
    EXPECT_EQ(j["mu"], 20.0);  // the dominant term
}

TEST(CliSpectrum, ErrorsNameTheOptionAndTheTerm) {
    auto r = run_argv({"kernel", "--spectrum", "300:20", "--kl", "5"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--spectrum"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--kl"), std::string::npos) << r.err;
    r = run_argv({"rectangular", "--spectrum", "300:20,x:3"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--spectrum[1]"), std::string::npos) << r.err;
    r = run_argv({"parabolic", "--spectrum", "300:20,5:0"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--spectrum[1] MU"), std::string::npos) << r.err;
    r = run_argv({"parabolic", "--spectrum", "300:20,5:0.001"});  // below the supported mu
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("spectrum[1].mu"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(CliSpectrum, SweepMuAxisScalesEveryTerm) {
    const auto r = run_argv({"sweep", "--punch", "rectangular", "--eps", "0.5", "--mu", "10,100", "--spectrum", "100:10,200:1000",
                             "--format", "json", "--outputs", "P_per_g"});
    ASSERT_EQ(r.code, 0) << r.err;
    // mu = 100 scales both terms by 10: the same case as --spectrum 100:100,200:10000
    const auto b = run_argv({"rectangular", "--eps", "0.5", "--spectrum", "100:100,200:10000", "--format", "json"});
    ASSERT_EQ(b.code, 0) << b.err;
    const json j = json::parse(r.out), jb = json::parse(b.out);
    ASSERT_EQ(j["points"].size(), 2u);
    EXPECT_EQ(j["points"][1]["mu"], 100.0);
    EXPECT_EQ(j["points"][1]["kl"], 300.0);
    EXPECT_NEAR(j["points"][1]["P_per_g"].get<double>(), jb["P_per_g"].get<double>(), 1e-13 * jb["P_per_g"].get<double>());
}

TEST(CliSpectrum, SolveWithTheRubberMaterialGivesAFrictionCurve) {
    const auto r = run_argv({"solve", "--punch", "parabolic", "--P", "1000", "--R", "0.1", "--h", "0.005", "--V", "0.1,1,10",
                             "--material", example("rubber.json"), "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    ASSERT_EQ(j.size(), 3u);
    for (const auto& c : j) {
        EXPECT_TRUE(c["resolved"].get<bool>());
        EXPECT_GT(c["friction_coefficient"].get<double>(), 0.0);
        EXPECT_NEAR(c["kappa"].get<double>(), 1.04, 1e-15);
        // never below one unit of double precision (2.2e-16): at V = 10 the n/2 change is below it
        EXPECT_GE(c["error_estimate"].get<double>(), 2.220446049250313e-16);
    }
    // the same material as a CSV of the relaxation terms
    const std::string csv = write_temp("rubber.csv",
                                       "# nu = 0.49\n# G_inf = 1e6\nG,tau\n2e7,1e-3\n3e7,1e-2\n3e7,1e-1\n1.8e7,1\n8e6,10\n3e6,100\n1.2e6,1e3\n5e5,1e4\n");
    const auto c = run_argv({"solve", "--punch", "parabolic", "--P", "1000", "--R", "0.1", "--h", "0.005", "--V", "0.1,1,10",
                             "--material", csv, "--format", "json"});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_EQ(json::parse(c.out), j);
}

TEST(CliSpectrum, MaterialErrorsNameTheTerm) {
    const std::string bad = write_temp("bad_material.json",
                                       R"({"nu": 0.4, "relaxation": {"G_inf": 1e6, "terms": [{"G": 1e6, "tau": 1}, {"G": 1e6, "tau": -2}]}})");
    auto r = run_argv({"solve", "--P", "1000", "--R", "0.1", "--h", "0.005", "--V", "1", "--material", bad});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("relaxation.terms[1].tau"), std::string::npos) << r.err;
    const std::string creep = write_temp("bad_creep.json", R"({"nu": 0.4, "G_f": 1e6, "creep": [{"kl": 3, "lambda": 1}, {"kl": 0, "lambda": 2}]})");
    r = run_argv({"solve", "--P", "1000", "--R", "0.1", "--h", "0.005", "--V", "1", "--material", creep});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("creep[1].kl"), std::string::npos) << r.err;
    r = run_argv({"solve", "--P", "1000", "--R", "0.1", "--h", "0.005", "--V", "1", "--lambda", "1", "--material", example("rubber.json")});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--material"), std::string::npos) << r.err;
}
