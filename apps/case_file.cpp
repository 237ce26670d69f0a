#include "case_file.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "punchkit/errors.hpp"

namespace punchkit {

namespace {

// Nesting depth of JSON text outside strings (brackets and braces), without recursion: nlohmann's
// parser copes with deep nesting, but the values' destruction and dump() recurse.
int json_depth(const std::string& text) {
    int depth = 0, deepest = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

std::string shown(const nlohmann::json& v) {
    return v.is_structured() ? std::string(v.is_array() ? "(an array)" : "(an object)") : printable_utf8(v.dump(), 60);
}

}  // namespace

PhysicalCase physical_case_from_json(const std::string& text) {
    if (text.size() > max_config_bytes)
        throw InvalidParameter("config", std::to_string(text.size()) + " bytes", "at most " + std::to_string(max_config_bytes) + " bytes");
    if (json_depth(text) > max_config_depth)
        throw InvalidParameter("config", "nested " + std::to_string(json_depth(text)) + " deep",
                               "a flat JSON object (nesting at most " + std::to_string(max_config_depth) + ")");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InvalidParameter("config", std::string("(unparsable)"), std::string("valid JSON: ") + printable_utf8(e.what()));
    }
    if (!j.is_object()) throw InvalidParameter("config", shown(j), "a JSON object");
    PhysicalCase c;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& k = it.key();
        const auto& v = it.value();
        auto number = [&]() {
            if (!v.is_number()) throw InvalidParameter(k, shown(v), "a number");
            return v.get<double>();
        };
        if (k == "punch" || k == "variant") {
            if (!v.is_string()) throw InvalidParameter(k, shown(v), "a string");
            if (k == "punch") c.punch = v.get<std::string>();
            else c.variant = parse_variant(v.get<std::string>());
        } else if (k == "P") c.P = number();
        else if (k == "R") c.R = number();
        else if (k == "a") c.a = number();
        else if (k == "delta") c.delta = number();
        else if (k == "h") c.h = number();
        else if (k == "V") c.V = number();
        else if (k == "lambda") c.lambda = number();
        else if (k == "beta") c.beta = number();
        else if (k == "kl") c.kl = number();
        else if (k == "G") c.G = number();
        else if (k == "nu") c.nu = number();
        else if (k == "n") {
            // range-checked as a number before the conversion (4294967360 must not wrap to 64)
            if (!v.is_number_integer()) throw InvalidParameter("n", shown(v), "an integer in [2, " + std::to_string(largest_n) + "]");
            const double n = v.get<double>();
            if (!(n >= 2 && n <= largest_n)) throw InvalidParameter("n", shown(v), "an integer in [2, " + std::to_string(largest_n) + "]");
            c.n = static_cast<int>(n);
        } else {
            throw InvalidParameter(k, shown(v), "a known field (punch, P, R, a, delta, h, V, lambda, beta, kl, G, nu, n, variant)");
        }
    }
    return c;
}

}  // namespace punchkit
