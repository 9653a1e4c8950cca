// Reading a study file (schema: docs/campaign.md).
#include "surge/campaign/study.hpp"

#include "surge/core/errors.hpp"
#include "xml_util.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

namespace surge::campaign {
namespace fs = std::filesystem;
using xml::Elem;

std::string format_number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

namespace {

// Names become folder names and CSV cells: keep them plain.
bool plain_name(const std::string& s) {
    if (s.empty()) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
}

void require_positive(const std::string& file, const Elem* e, const char* name, double v) {
    if (!(v > 0)) xml::fail(file, e, std::string("attribute ") + name + " must be positive (got " + format_number(v) + ")");
}

// 2 or 3 from the base case's casedef/geometry/definition (2-D when pointmin.y == pointmax.y,
// as GenCase decides).
int base_dimension(const std::string& study_file, const Elem* basecase_elem, const fs::path& base) {
    tinyxml2::XMLDocument doc;
    xml::load(doc, base.string());
    const Elem* def = doc.RootElement();
    for (const char* name : {"casedef", "geometry", "definition"}) def = def ? def->FirstChildElement(name) : nullptr;
    const Elem* pmin = def ? def->FirstChildElement("pointmin") : nullptr;
    const Elem* pmax = def ? def->FirstChildElement("pointmax") : nullptr;
    if (!pmin || !pmax)
        xml::fail(study_file, basecase_elem,
                  base.string() + " has no casedef/geometry/definition pointmin and pointmax");
    const std::string bf = base.string();
    return xml::opt_number(bf, pmin, "y", 0) == xml::opt_number(bf, pmax, "y", 0) ? 2 : 3;
}

// The case XML named by attribute `attr` of e (relative to the study file), which must exist;
// `what` follows "missing attribute ATTR" when it is absent.
fs::path case_file(const std::string& file, const fs::path& study, const Elem* e, const char* attr,
                   const std::string& what = "") {
    const char* f = e->Attribute(attr);
    if (!f || !*f) xml::fail(file, e, std::string("missing attribute ") + attr + what);
    const fs::path p = fs::absolute(study.parent_path() / f).lexically_normal();
    if (!fs::is_regular_file(p)) xml::fail(file, e, "base case " + p.string() + " does not exist");
    return p;
}

// The same, e allowing no other attribute.
fs::path base_case_file(const std::string& file, const fs::path& study, const Elem* e, const char* attr) {
    xml::check_attributes(file, e, {attr});
    return case_file(file, study, e, attr);
}

Boulder read_boulder(const std::string& file, const Elem* e) {
    xml::check_attributes(file, e, {"name", "length", "width", "height", "density", "kfric", "restitution"});
    Boulder b;
    b.line = e->GetLineNum();
    b.name = e->Attribute("name") ? e->Attribute("name") : "";
    if (!plain_name(b.name))
        xml::fail(file, e, "attribute name must be a non-empty name of letters, digits, '_', '-', '.' (got \"" + b.name + "\")");
    b.length = xml::req_number(file, e, "length");
    b.width = xml::req_number(file, e, "width");
    b.height = xml::req_number(file, e, "height");
    b.density = xml::req_number(file, e, "density");
    b.kfric = xml::req_number(file, e, "kfric");
    b.restitution = xml::opt_number(file, e, "restitution", -1);
    require_positive(file, e, "length", b.length);
    require_positive(file, e, "width", b.width);
    require_positive(file, e, "height", b.height);
    require_positive(file, e, "density", b.density);
    if (b.kfric < 0) xml::fail(file, e, "attribute kfric must be >= 0 (got " + format_number(b.kfric) + ")");
    if (xml::has(e, "restitution") && (b.restitution < 0 || b.restitution > 1))
        xml::fail(file, e, "attribute restitution must be in [0, 1] (got " + format_number(b.restitution) + ")");
    return b;
}

// In 2-D a case is per metre of width: boulders that differ only in W give identical cases,
// so the later one is run as the earlier one's twin (its rows copied, not recomputed).
void find_width_twins(Study& s) {
    for (std::size_t i = 0; i < s.boulders.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
            const Boulder &a = s.boulders[j], &b = s.boulders[i];
            if (a.width_twin_of < 0 && a.length == b.length && a.height == b.height && a.density == b.density &&
                a.kfric == b.kfric && a.restitution == b.restitution && a.width != b.width) {
                s.boulders[i].width_twin_of = static_cast<int>(j);
                s.warnings.push_back(s.file.string() + ":" + std::to_string(b.line) +
                                     ": <boulder>: warning: 2-D study: " + b.name + " differs from " +
                                     a.name + " only in width W, which a 2-D case (per metre of "
                                     "width) cannot resolve: its cases are not run, their rows are " +
                                     a.name + "'s");
                break;
            }
        }
}

// The names of attribute `attr` of e (whitespace-separated), each one of `known`.
std::vector<std::string> req_names(const std::string& file, const Elem* e, const char* attr,
                                   const std::vector<std::string>& known, const char* what) {
    const char* text = e->Attribute(attr);
    if (!text) xml::fail(file, e, std::string("missing attribute ") + attr);
    std::vector<std::string> out;
    std::string known_list;
    for (const std::string& k : known) known_list += (known_list.empty() ? "" : ", ") + k;
    for (const char* c = text; *c;) {
        while (*c && std::isspace(static_cast<unsigned char>(*c))) ++c;
        const char* start = c;
        while (*c && !std::isspace(static_cast<unsigned char>(*c))) ++c;
        if (c == start) break;
        const std::string name(start, c);
        if (std::find(known.begin(), known.end(), name) == known.end())
            xml::fail(file, e, std::string(attr) + ": " + name + " is not one of the study's " + what + " (" + known_list + ")");
        out.push_back(name);
    }
    if (out.empty()) xml::fail(file, e, std::string("attribute ") + attr + " lists nothing");
    return out;
}

// The values of attribute `attr` of e, each one of the study's `known` values.
std::vector<double> req_subset(const std::string& file, const Elem* e, const char* attr, const std::vector<double>& known,
                               const char* what) {
    std::vector<double> out = xml::req_numbers(file, e, attr);
    for (double v : out)
        if (std::find(known.begin(), known.end(), v) == known.end())
            xml::fail(file, e, std::string(attr) + ": " + format_number(v) + " is not one of the study's " + what);
    return out;
}

// <convergence basecase="..." boulders="B111 B211" positions="0.95 1" scales="1" [dp]
// [breaking]>: the study again, a subset of it on another base case.
std::shared_ptr<const Study> read_convergence(const std::string& file, const fs::path& path, const Elem* e,
                                              const Study& s) {
    xml::check_attributes(file, e, {"basecase", "breaking", "dp", "boulders", "positions", "scales"});
    auto c = std::make_shared<Study>(s);
    c->name = s.name + "_convergence";
    c->report_page.clear();
    c->warnings.clear();
    c->convergence = nullptr;
    c->basecase = case_file(file, path, e, "basecase", " (the finer base case)");
    c->basecase_dim = base_dimension(file, e, c->basecase);
    if (c->basecase_dim != s.basecase_dim)
        xml::fail(file, e, "base case " + c->basecase.string() + " is " + std::to_string(c->basecase_dim) +
                               "-D, the study's is " + std::to_string(s.basecase_dim) + "-D");
    c->breaking_basecase.clear();
    if (const char* b = e->Attribute("breaking"); b && *b) {
        c->breaking_basecase = case_file(file, path, e, "breaking");
    } else if (!s.breaking_basecase.empty()) {
        xml::fail(file, e, "the study gives <breaking basecase>: give the finer breaking base case as breaking=\"...\"");
    }
    c->dp = xml::opt_number(file, e, "dp", -1);
    if (xml::has(e, "dp")) require_positive(file, e, "dp", c->dp);
    std::vector<std::string> names;
    for (const Boulder& b : s.boulders) names.push_back(b.name);
    const auto chosen = req_names(file, e, "boulders", names, "boulders");
    c->boulders.clear();
    for (const Boulder& b : s.boulders)
        if (std::find(chosen.begin(), chosen.end(), b.name) != chosen.end()) {
            c->boulders.push_back(b);
            c->boulders.back().width_twin_of = -1;
        }
    c->positions = req_subset(file, e, "positions", s.positions, s.use_offsets ? "offsets" : "ratios");
    c->scales = req_subset(file, e, "scales", s.scales, "scales");
    if (c->basecase_dim == 2) find_width_twins(*c);
    return c;
}

}  // namespace

const Study& study_part(const Study& s, const std::string& part) {
    if (part.empty()) return s;
    if (part == kConvergencePart && s.convergence) return *s.convergence;
    throw InputError("--part", 0, "", "study " + s.name + " has no part " + part +
                                          (part == kConvergencePart ? " (no <convergence>)" : ""));
}

Study read_study(const fs::path& path) {
    const std::string file = path.string();
    tinyxml2::XMLDocument doc;
    xml::load(doc, file);
    const Elem* root = doc.RootElement();
    if (!root || std::strcmp(root->Name(), "study") != 0)
        xml::fail(file, root, "the root element must be <study>");
    xml::check_attributes(file, root, {"name"});
    Study s;
    s.file = path;
    s.name = root->Attribute("name") ? root->Attribute("name") : "";
    if (!plain_name(s.name))
        xml::fail(file, root, "attribute name must be a non-empty name of letters, digits, '_', '-', '.' (got \"" + s.name + "\")");

    std::map<std::string, const Elem*> seen;
    const Elem* basecase = nullptr;
    const Elem* slope = nullptr;
    const Elem* positions = nullptr;
    const Elem* scales = nullptr;
    const Elem* convergence = nullptr;
    for (const Elem* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        static const char* kKnown[] = {"basecase", "breaking", "slope", "flume", "boulder", "positions", "scales", "run", "dp", "report", "convergence"};
        if (std::none_of(std::begin(kKnown), std::end(kKnown), [&](const char* k) { return n == k; }))
            xml::fail(file, e, "unknown element (expected basecase, breaking, slope, flume, boulder, positions, scales, run, dp, report or convergence)");
        if (n != "boulder" && seen.count(n))
            xml::fail(file, e, "given twice (first at line " + std::to_string(seen[n]->GetLineNum()) + ")");
        seen[n] = e;
        if (n == "basecase") {
            s.basecase = base_case_file(file, path, e, "file");
            basecase = e;
        } else if (n == "breaking") {
            s.breaking_basecase = base_case_file(file, path, e, "basecase");
        } else if (n == "slope") {
            xml::check_attributes(file, e, {"toex", "toez", "gradient"});
            s.toex = xml::req_number(file, e, "toex");
            s.toez = xml::req_number(file, e, "toez");
            s.gradient = xml::req_number(file, e, "gradient");
            if (s.gradient == 0) xml::fail(file, e, "attribute gradient must not be 0 (a flat bed has no slope to rest on)");
            slope = e;
        } else if (n == "flume") {
            xml::check_attributes(file, e, {"ymid"});
            s.ymid = xml::req_number(file, e, "ymid");
            s.has_ymid = true;
        } else if (n == "boulder") {
            Boulder b = read_boulder(file, e);
            for (const Boulder& o : s.boulders)
                if (o.name == b.name)
                    xml::fail(file, e, "boulder " + b.name + " is already defined at line " + std::to_string(o.line));
            s.boulders.push_back(b);
        } else if (n == "positions") {
            xml::check_attributes(file, e, {"ratios", "offsets", "place"});
            if (const char* place = e->Attribute("place")) {
                if (std::strcmp(place, "similar") != 0 && std::strcmp(place, "own") != 0)
                    xml::fail(file, e, std::string("attribute place must be own (each scale's X_b) or similar (S times the scale-1 position), got \"") + place + "\"");
                s.place_similar = std::strcmp(place, "similar") == 0;
            }
            if (xml::has(e, "ratios") == xml::has(e, "offsets"))
                xml::fail(file, e, "give exactly one of ratios=\"...\" (X_B0 / X_b) or offsets=\"...\" (X_B0 - X_b, m)");
            s.use_offsets = xml::has(e, "offsets");
            s.positions = xml::req_numbers(file, e, s.use_offsets ? "offsets" : "ratios");
            if (!s.use_offsets)
                for (double r : s.positions)
                    if (!(r > 0)) xml::fail(file, e, "ratios must be positive (got " + format_number(r) + ")");
            positions = e;
        } else if (n == "scales") {
            xml::check_attributes(file, e, {"values"});
            s.scales = xml::req_numbers(file, e, "values");
            for (double v : s.scales)
                if (!(v > 0)) xml::fail(file, e, "scales must be positive (got " + format_number(v) + ")");
            scales = e;
        } else if (n == "run") {
            xml::check_attributes(file, e, {"breaking_tmax", "boulder_tmax", "settle_tmax", "threads"});
            s.breaking_tmax = xml::opt_number(file, e, "breaking_tmax", -1);
            s.boulder_tmax = xml::opt_number(file, e, "boulder_tmax", -1);
            s.settle_tmax = xml::opt_number(file, e, "settle_tmax", -1);
            if (xml::has(e, "breaking_tmax")) require_positive(file, e, "breaking_tmax", s.breaking_tmax);
            if (xml::has(e, "boulder_tmax")) require_positive(file, e, "boulder_tmax", s.boulder_tmax);
            if (xml::has(e, "settle_tmax")) require_positive(file, e, "settle_tmax", s.settle_tmax);
            if (s.settle_tmax > 0 && s.boulder_tmax > 0 && !(s.settle_tmax > s.boulder_tmax))
                xml::fail(file, e, "attribute settle_tmax must be above boulder_tmax (got " + format_number(s.settle_tmax) +
                                       " <= " + format_number(s.boulder_tmax) + ")");
            if (xml::has(e, "threads")) {
                const double t = xml::req_number(file, e, "threads");
                if (t < 1 || t != std::floor(t)) xml::fail(file, e, "attribute threads must be a whole number >= 1");
                s.threads = static_cast<int>(t);
            }
        } else if (n == "convergence") {
            convergence = e;  // read last: it picks from the boulders, positions and scales
        } else if (n == "report") {
            xml::check_attributes(file, e, {"page"});
            const char* page = e->Attribute("page");
            if (!page || !*page) xml::fail(file, e, "missing attribute page (the results page to write, e.g. ../../docs/study.md)");
            s.report_page = fs::absolute(path.parent_path() / page).lexically_normal();
            if (s.report_page.extension() != ".md")
                xml::fail(file, e, "attribute page must name a Markdown file ending in .md (got " + std::string(page) + ")");
            if (!fs::is_directory(s.report_page.parent_path()))
                xml::fail(file, e, "the folder of page " + s.report_page.parent_path().string() + " does not exist");
        } else if (n == "dp") {
            xml::check_attributes(file, e, {"value"});
            s.dp = xml::req_number(file, e, "value");
            require_positive(file, e, "value", s.dp);
        }
    }
    if (!basecase) xml::fail(file, root, "missing <basecase file=\"...\"/>");
    if (!slope) xml::fail(file, root, "missing <slope toex=\"...\" toez=\"...\" gradient=\"...\"/>");
    if (s.boulders.empty()) xml::fail(file, root, "no <boulder .../>: nothing to study");
    if (!positions) xml::fail(file, root, "missing <positions ratios=\"...\"/> (or offsets=\"...\")");
    if (!scales) xml::fail(file, root, "missing <scales values=\"...\"/>");
    for (std::size_t i = 0; i < s.scales.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (s.scales[i] == s.scales[j]) xml::fail(file, scales, "scale " + format_number(s.scales[i]) + " listed twice");
    for (std::size_t i = 0; i < s.positions.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (s.positions[i] == s.positions[j])
                xml::fail(file, positions, "position " + format_number(s.positions[i]) + " listed twice");

    if (s.place_similar && std::find(s.scales.begin(), s.scales.end(), 1.0) == s.scales.end())
        xml::fail(file, positions, "place=\"similar\" puts every scale's boulders at S times their scale-1 position: give scale 1 in <scales>");
    s.basecase_dim = base_dimension(file, basecase, s.basecase);
    if (s.basecase_dim == 3 && !s.has_ymid)
        xml::fail(file, root, "the base case is 3-D (definition pointmin.y != pointmax.y): give <flume ymid=\"...\"/>, "
                              "the y of the flume's mid-plane where the boulders are centred");
    if (s.basecase_dim == 3 && s.breaking_basecase.empty())
        s.warnings.push_back(file + ":" + std::to_string(root->GetLineNum()) +
                             ": <study>: warning: 3-D base case without <breaking basecase=\"...\"/>: "
                             "surge post breaking is 2-D only, give the 2-D flume for the breaking point");
    if (s.basecase_dim == 2) find_width_twins(s);
    if (convergence) s.convergence = read_convergence(file, path, convergence, s);
    return s;
}

}  // namespace surge::campaign
