#pragma once
// `punchkit solve --material FILE`: a material with a retardation spectrum, JSON or CSV (nlohmann stays in the program).
//  JSON, creep form:      {"nu": 0.45, "G_f": 1e8, "creep": [{"kl": 3, "lambda": 1e-3}, ...]}
//  JSON, relaxation form: {"nu": 0.45, "relaxation": {"G_inf": 1e6, "terms": [{"G": 2e6, "tau": 1e-4}, ...]}}
//                         (generalized Maxwell; converted exactly to the creep form, material.hpp)
//  CSV: '#'-comment lines "# nu = 0.45" and "# G_f = 1e8" (creep) or "# G_inf = 1e6" (relaxation), a header row
//       "kl,lambda" (creep) or "G,tau" (relaxation), then one term per row.
// At most max_spectrum_terms terms; errors name the term (e.g. "relaxation.terms[3].tau").
#include <string>

#include "punchkit/material.hpp"

namespace punchkit {

Material material_from_text(const std::string& text, const std::string& path);

}  // namespace punchkit
