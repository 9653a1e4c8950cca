#include "xml_read.hpp"

#include "xml_schema.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace surge::gencase::xml {

void fail(const Ctx& c, const Elem* e, const std::string& msg) {
    throw InputError(c.file, e ? e->GetLineNum() : 0, e ? e->Name() : "", msg);
}

namespace {
thread_local Usage* recording = nullptr;  // set by RecordUsage for --check only

void mark_attr(const Elem* e, const char* name) {
    if (recording && e->Attribute(name)) recording->attrs.emplace(e->GetLineNum(), path_of(e) + "@" + name);
}
}  // namespace

RecordUsage::RecordUsage(Usage& u) : previous_(recording) { recording = &u; }
RecordUsage::~RecordUsage() { recording = previous_; }

void mark_used(const Elem* e) {
    if (recording && e) recording->elems.emplace(e->GetLineNum(), path_of(e));
}

bool has_attr(const Elem* e, const char* name) {
    mark_attr(e, name);
    return e->Attribute(name) != nullptr;
}

std::string attr_str(const Elem* e, const char* name, const std::string& def) {
    mark_attr(e, name);
    const char* v = e->Attribute(name);
    return v ? std::string(v) : def;
}

std::string quoted(const char* name, const char* value) {
    return std::string("attribute ") + name + "=\"" + shown(value) + "\"";
}

namespace {
double parse_double(const Ctx& c, const Elem* e, const char* name, const char* text) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    while (end && *end == ' ') ++end;
    if (end == text || (end && *end != '\0') || errno == ERANGE)
        fail(c, e, quoted(name, text) + " is not a number");
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude)
        fail(c, e, quoted(name, text) + " is not a finite number of at most 1e15 in size");
    return v;
}
}  // namespace

double attr_double(const Ctx& c, const Elem* e, const char* name, double def) {
    mark_attr(e, name);
    const char* v = e->Attribute(name);
    return v ? parse_double(c, e, name, v) : def;
}

double req_double(const Ctx& c, const Elem* e, const char* name) {
    mark_attr(e, name);
    const char* v = e->Attribute(name);
    if (!v) fail(c, e, std::string("missing attribute ") + name);
    return parse_double(c, e, name, v);
}

int attr_int(const Ctx& c, const Elem* e, const char* name, int def) {
    mark_attr(e, name);
    const char* v = e->Attribute(name);
    if (!v) return def;
    const double d = parse_double(c, e, name, v);
    if (d < INT_MIN || d > INT_MAX || d != std::floor(d))
        fail(c, e, quoted(name, v) + " is not an integer");
    return static_cast<int>(d);
}

bool attr_bool(const Ctx& c, const Elem* e, const char* name, bool def) {
    mark_attr(e, name);
    const char* v = e->Attribute(name);
    if (!v) return def;
    if (!std::strcmp(v, "true") || !std::strcmp(v, "1")) return true;
    if (!std::strcmp(v, "false") || !std::strcmp(v, "0")) return false;
    fail(c, e, quoted(name, v) + " is not true/false");
}

Vec3 attr_vec3(const Ctx& c, const Elem* e, const Vec3& def) {
    return {attr_double(c, e, "x", def.x()), attr_double(c, e, "y", def.y()),
            attr_double(c, e, "z", def.z())};
}

Vec3 req_vec3(const Ctx& c, const Elem* e) {
    return {req_double(c, e, "x"), req_double(c, e, "y"), req_double(c, e, "z")};
}

double value_of(const Ctx& c, const Elem* e) { return req_double(c, e, "value"); }

double in_range(const Ctx& c, const Elem* e, const char* what, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s must be in [%g, %g] (got %g)", what, lo, hi, v);
        fail(c, e, buf);
    }
    return v;
}

const Elem* child(const Elem* e, const char* name) {
    const Elem* k = e->FirstChildElement(name);
    mark_used(k);
    return k;
}

const Elem* req_child(const Ctx& c, const Elem* e, const char* name) {
    const Elem* k = child(e, name);
    if (!k) fail(c, e, std::string("missing <") + name + "> element");
    return k;
}

void at_most_once(const Ctx& c, const Elem* e, std::initializer_list<const char*> names) {
    for (const char* n : names) {
        const Elem* first = nullptr;
        for (const Elem* k = e->FirstChildElement(n); k; k = k->NextSiblingElement(n)) {
            if (ignored(k)) continue;
            if (first)
                fail(c, k, std::string("a second <") + n + "> inside <" + e->Name() +
                               "> (the first is at line " + std::to_string(first->GetLineNum()) +
                               "; only one is allowed)");
            first = k;
        }
    }
}

bool switched_off(const Elem* e) {
    const char* a = e->Attribute("active");
    if (!a) return false;
    const std::string v = a;
    return v == "false" || v == "0";
}

void for_children(const Ctx& c, const Elem* e, std::initializer_list<const char*> known,
                  const std::function<void(const Elem*)>& f) {
    for_children(c, e, std::vector<std::string>(known.begin(), known.end()), f);
}

void for_children(const Ctx& c, const Elem* e, const std::vector<std::string>& known,
                  const std::function<void(const Elem*)>& f) {
    for (const Elem* k = e->FirstChildElement(); k; k = k->NextSiblingElement()) {
        if (ignored(k)) continue;
        std::string why;
        if (const Rule* r = rule(path_of(k)); r && r->use == Use::Refused) why = r->note;
        bool ok = known.size() == 0;
        for (const std::string& n : known) ok = ok || n == k->Name();
        if (why.empty() && !ok) {
            std::string list;
            for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
            why = std::string("unknown element inside <") + shown(e->Name(), 40) + "> (expected one of: " + list + ")";
        }
        if (!why.empty() && switched_off(k)) continue;
        if (!why.empty()) {
            if (!recording) fail(c, k, why);
            recording->refused.push_back({{k->GetLineNum(), path_of(k)}, why});
            continue;
        }
        mark_used(k);
        f(k);
    }
}

std::string text_of(const Elem* e) {
    const char* t = e->GetText();
    std::string s = t ? t : "";
    const auto b = s.find_first_not_of(" \t\r\n");
    const auto en = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? "" : s.substr(b, en - b + 1);
}

std::vector<std::string> split_bars(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
        std::size_t bar = s.find('|', start);
        if (bar == std::string::npos) bar = s.size();
        std::string piece = s.substr(start, bar - start);
        const auto b = piece.find_first_not_of(" \t\r\n");
        const auto en = piece.find_last_not_of(" \t\r\n");
        if (b != std::string::npos) out.push_back(piece.substr(b, en - b + 1));
        start = bar + 1;
    }
    return out;
}

}  // namespace surge::gencase::xml
