// libFuzzer target over the command-line parsing and validation of every punchkit command, and
// (inputs starting with '{') over the JSON case files of punchkit solve
// (dry run: inputs are parsed and validated, nothing is computed). The input is split into
// arguments at newlines and NUL bytes. Any crash, sanitizer report, or an exit code outside
// {0, 2} is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "../apps/cli.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/physical_case.hpp"
#include "../apps/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 4096) return 0;
    if (size > 0 && data[0] == '{') {  // a JSON case file (punchkit solve --config): parse and validate
        try {
            punchkit::physical_case_from_json(std::string(reinterpret_cast<const char*>(data), size)).validate();
        } catch (const punchkit::InvalidParameter&) {
        }
        return 0;  // any other exception escapes and is a finding
    }
    std::vector<std::string> args{"punchkit"};
    std::string cur;
    for (size_t i = 0; i < size; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\n' || c == '\0') {
            args.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) args.push_back(cur);
    if (args.size() > 32) return 0;
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    std::string out, err;
    const int code = punchkit::app::run_cli(static_cast<int>(argv.size()), argv.data(), out, err, /*dry_run=*/true);
    if (code != 0 && code != 2) std::abort();  // validation must never fail numerically or internally
    if (code == 2 && !out.empty()) std::abort();  // nothing on stdout for rejected input
    return 0;
}
