#pragma once
// `punchkit solve --config FILE`: a physical case from JSON text (nlohmann stays in the program).
#include <cstddef>
#include <string>

#include "punchkit/physical_case.hpp"

namespace punchkit {

/// Limits of a JSON case file: its size and its nesting (a case is one flat object).
inline constexpr std::size_t max_config_bytes = 1 << 20;
inline constexpr int max_config_depth = 8;
/// Reads a case from JSON text (fields as in PhysicalCase; "variant": "spectral"|"paper"). Throws
/// InvalidParameter naming 'config' for text over the limits or not a JSON object, else the field.
PhysicalCase physical_case_from_json(const std::string& text);

}  // namespace punchkit
