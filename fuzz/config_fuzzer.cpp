// libFuzzer target over the JSON case files of punchkit solve (physical_case_from_json + validate),
// with inputs up to the size limit (scripts/fuzz.sh runs it with -max_len=1100000 so that inputs above
// max_config_bytes and deep nesting are reached). Any crash, sanitizer report or an exception other than
// InvalidParameter is a finding.
#include <cstdint>
#include <string>

#include "punchkit/errors.hpp"
#include "punchkit/physical_case.hpp"
#include "../apps/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        punchkit::physical_case_from_json(std::string(reinterpret_cast<const char*>(data), size)).validate();
    } catch (const punchkit::InvalidParameter&) {
    }
    return 0;
}
