// The JSON case files of `punchkit solve --config` (apps/case_file): errors name the field.
#include <gtest/gtest.h>

#include <string>

#include "apps/case_file.hpp"
#include "punchkit/errors.hpp"

using namespace punchkit;

TEST(CaseFile, ErrorsNameTheField) {
    auto field_of = [](const std::string& json) {
        try {
            physical_case_from_json(json).validate();
        } catch (const InvalidParameter& e) {
            return e.parameter();
        }
        return std::string("none");
    };
    EXPECT_EQ(field_of("{\"punch\":\"parabolic\",\"P\":\"lots\"}"), "P");
    EXPECT_EQ(field_of("{\"height\":1}"), "height");
    EXPECT_EQ(field_of("[1,2]"), "config");
    EXPECT_EQ(field_of("{\"P\":1,"), "config");
    EXPECT_EQ(field_of("{\"punch\":\"round\"}"), "punch");
    EXPECT_EQ(field_of("{\"punch\":\"parabolic\",\"P\":1,\"R\":1,\"h\":1,\"V\":1,\"lambda\":1,\"beta\":2,\"G\":1}"), "beta");
    EXPECT_EQ(field_of("{\"punch\":\"parabolic\",\"P\":1,\"R\":1,\"h\":1,\"V\":1,\"lambda\":1,\"beta\":0.5,\"G\":1,\"nu\":0.7}"), "nu");
    EXPECT_EQ(field_of("{\"punch\":\"parabolic\",\"P\":1,\"R\":1,\"h\":1,\"V\":1,\"lambda\":1,\"beta\":0.5,\"G\":1,\"n\":2.5}"), "n");
}
