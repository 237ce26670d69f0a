#include "material_file.hpp"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "punchkit/errors.hpp"

namespace punchkit {

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

double number_text(const std::string& text, const std::string& name) {
    const std::string t = trim(text);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v)) throw InvalidParameter(name, printable_utf8(t, 60), "a finite number");
    return v;
}

double json_number(const nlohmann::json& o, const char* key, const std::string& name) {
    if (!o.is_object() || !o.contains(key)) throw InvalidParameter(name, "(missing)", "a number");
    const auto& v = o.at(key);
    if (!v.is_number()) throw InvalidParameter(name, printable_utf8(v.dump(), 60), "a number");
    return v.get<double>();
}

Material finish(double nu, const CreepSpectrum* creep, const RelaxationSpectrum* relax) {
    Material m;
    m.nu = nu;
    if (creep) {
        m.creep = *creep;
    } else {
        validate(*relax);
        m.creep = creep_from_relaxation(*relax);
    }
    m.validate();
    return m;
}

void check_terms(std::size_t n, const char* name) {
    if (n < 1 || n > static_cast<std::size_t>(max_spectrum_terms))
        throw InvalidParameter(name, static_cast<double>(n), "1 to " + std::to_string(max_spectrum_terms) + " terms");
}

Material from_json(const std::string& text) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InvalidParameter("material", std::string("(unparsable)"), std::string("valid JSON: ") + printable_utf8(e.what()));
    }
    if (!j.is_object()) throw InvalidParameter("material", "(not an object)", "a JSON object");
    for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "nu" && it.key() != "G_f" && it.key() != "creep" && it.key() != "relaxation" && it.key() != "description")
            throw InvalidParameter(it.key(), "(a field)", "a known field (nu, G_f, creep, relaxation, description)");
    const double nu = json_number(j, "nu", "nu");
    const bool creep = j.contains("creep"), relax = j.contains("relaxation");
    if (creep == relax) throw InvalidParameter("material", "(creep and relaxation)", "exactly one of \"creep\" and \"relaxation\"");
    if (creep) {
        CreepSpectrum c;
        c.G_f = json_number(j, "G_f", "G_f");
        const auto& t = j.at("creep");
        if (!t.is_array()) throw InvalidParameter("creep", "(not an array)", "an array of {\"kl\", \"lambda\"}");
        check_terms(t.size(), "creep");
        for (std::size_t i = 0; i < t.size(); ++i) {
            const std::string n = "creep[" + std::to_string(i) + "]";
            c.terms.push_back({json_number(t[i], "kl", n + ".kl"), json_number(t[i], "lambda", n + ".lambda")});
        }
        return finish(nu, &c, nullptr);
    }
    if (j.contains("G_f")) throw InvalidParameter("G_f", "(given)", "absent with the relaxation form (G_f = G_inf + sum G_i)");
    const auto& r = j.at("relaxation");
    RelaxationSpectrum s;
    s.G_inf = json_number(r, "G_inf", "relaxation.G_inf");
    if (!r.contains("terms") || !r.at("terms").is_array())
        throw InvalidParameter("relaxation.terms", "(missing)", "an array of {\"G\", \"tau\"}");
    const auto& t = r.at("terms");
    check_terms(t.size(), "relaxation.terms");
    for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string n = "relaxation.terms[" + std::to_string(i) + "]";
        s.terms.push_back({json_number(t[i], "G", n + ".G"), json_number(t[i], "tau", n + ".tau")});
        require_positive((n + ".G").c_str(), s.terms.back().G);
        require_positive((n + ".tau").c_str(), s.terms.back().tau);
    }
    require_positive("relaxation.G_inf", s.G_inf);
    return finish(nu, nullptr, &s);
}

Material from_csv(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    double nu = std::nan(""), G = std::nan("");
    std::string modulus, header;
    std::vector<std::pair<double, double>> rows;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        const std::string t = trim(line);
        if (t.empty()) continue;
        if (t[0] == '#') {
            const auto eq = t.find('=');
            if (eq == std::string::npos) continue;
            const std::string key = trim(t.substr(1, eq - 1));
            if (key == "nu") nu = number_text(t.substr(eq + 1), "nu");
            else if (key == "G_f" || key == "G_inf") modulus = key, G = number_text(t.substr(eq + 1), key);
            continue;
        }
        if (header.empty()) {
            std::string h;
            for (char ch : t)
                if (ch != ' ' && ch != '\t') h += ch;
            if (h != "kl,lambda" && h != "G,tau") throw InvalidParameter("material header", printable_utf8(t, 60), "kl,lambda or G,tau");
            header = h;
            continue;
        }
        const auto comma = t.find(',');
        const std::string name = "material line " + std::to_string(line_no);
        if (comma == std::string::npos) throw InvalidParameter(name, printable_utf8(t, 60), "two numbers separated by a comma");
        rows.push_back({number_text(t.substr(0, comma), name), number_text(t.substr(comma + 1), name)});
        check_terms(rows.size() > static_cast<std::size_t>(max_spectrum_terms) ? rows.size() : 1, "material terms");
    }
    if (std::isnan(nu)) throw InvalidParameter("nu", "(missing)", "a comment line \"# nu = VALUE\"");
    if (header.empty()) throw InvalidParameter("material header", "(missing)", "kl,lambda or G,tau");
    if (header == "kl,lambda") {
        if (modulus != "G_f") throw InvalidParameter("G_f", "(missing)", "a comment line \"# G_f = VALUE\" with kl,lambda terms");
        CreepSpectrum c{G, {}};
        for (auto [a, b] : rows) c.terms.push_back({a, b});
        return finish(nu, &c, nullptr);
    }
    if (modulus != "G_inf") throw InvalidParameter("G_inf", "(missing)", "a comment line \"# G_inf = VALUE\" with G,tau terms");
    RelaxationSpectrum r{G, {}};
    for (auto [a, b] : rows) r.terms.push_back({a, b});
    return finish(nu, nullptr, &r);
}

}  // namespace

Material material_from_text(const std::string& text, const std::string& path) {
    const std::string t = trim(text);
    const bool json = (!t.empty() && t[0] == '{') || (path.size() >= 5 && path.substr(path.size() - 5) == ".json");
    return json ? from_json(text) : from_csv(text);
}

}  // namespace punchkit
