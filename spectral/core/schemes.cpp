#include "punchkit/schemes.hpp"

#include "punchkit/errors.hpp"

namespace punchkit {

const char* to_string(Variant v) { return v == Variant::paper ? "paper" : "spectral"; }

Variant parse_variant(const std::string& s) {
    if (s == "paper") return Variant::paper;
    if (s == "spectral") return Variant::spectral;
    throw InvalidParameter("variant", s, "paper or spectral");
}

const char* to_string(Nodes m) {
    return m == Nodes::automatic ? "auto" : m == Nodes::chebyshev ? "chebyshev" : "sine-mapped";
}

Nodes parse_nodes(const std::string& s) {
    if (s == "auto") return Nodes::automatic;
    if (s == "chebyshev") return Nodes::chebyshev;
    if (s == "sine-mapped") return Nodes::sine_mapped;
    throw InvalidParameter("nodes", s, "auto, chebyshev or sine-mapped");
}

}  // namespace punchkit
