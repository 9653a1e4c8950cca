#include "xml_util.hpp"

#include "surge/core/errors.hpp"
#include "surge/core/xml_load.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace surge::campaign::xml {

void fail(const std::string& file, const Elem* e, const std::string& msg) {
    throw InputError(file, e ? e->GetLineNum() : 0, e ? e->Name() : "", msg);
}

void load(tinyxml2::XMLDocument& doc, const std::string& file) { load_xml(doc, file); }

void check_attributes(const std::string& file, const Elem* e, std::initializer_list<const char*> known) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        bool ok = false;
        std::string list;
        for (const char* k : known) {
            ok = ok || !std::strcmp(k, a->Name());
            list += list.empty() ? k : std::string(", ") + k;
        }
        if (!ok)
            fail(file, e, std::string("unknown attribute ") + a->Name() + " (expected " +
                              (list.empty() ? std::string("none") : list) + ")");
    }
}

bool has(const Elem* e, const char* name) { return e->Attribute(name) != nullptr; }

bool parse_number(const std::string& text, double& out) {
    const char* s = text.c_str();
    char* end = nullptr;
    out = std::strtod(s, &end);
    if (end == s) return false;
    while (*end == ' ' || *end == '\t') ++end;
    return *end == '\0' && std::isfinite(out);
}

double req_number(const std::string& file, const Elem* e, const char* name) {
    const char* v = e->Attribute(name);
    if (!v) fail(file, e, std::string("missing attribute ") + name);
    double d = 0;
    if (!parse_number(v, d)) fail(file, e, std::string("attribute ") + name + "=\"" + shown(v) + "\" is not a number");
    return d;
}

double opt_number(const std::string& file, const Elem* e, const char* name, double def) {
    return has(e, name) ? req_number(file, e, name) : def;
}

std::vector<double> req_numbers(const std::string& file, const Elem* e, const char* name) {
    const char* v = e->Attribute(name);
    if (!v) fail(file, e, std::string("missing attribute ") + name);
    std::istringstream in(v);
    std::vector<double> out;
    std::string word;
    while (in >> word) {
        double d = 0;
        if (!parse_number(word, d))
            fail(file, e, std::string("attribute ") + name + ": \"" + word + "\" is not a number");
        out.push_back(d);
    }
    if (out.empty()) fail(file, e, std::string("attribute ") + name + " lists no numbers");
    return out;
}

}  // namespace surge::campaign::xml
