// `surge place` (place.hpp).
#include "surge/campaign/place.hpp"

#include "surge/core/errors.hpp"
#include "surge/core/staging.hpp"
#include "xml_util.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace surge::campaign {
namespace {
using xml::Elem;
namespace fs = std::filesystem;

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

Elem* child_path(Elem* e, std::initializer_list<const char*> names) {
    for (const char* n : names) e = e ? e->FirstChildElement(n) : nullptr;
    return e;
}

double attr(const std::string& file, const Elem* e, const char* name) {
    return xml::req_number(file, e, name);
}

Elem* new_elem(tinyxml2::XMLDocument& doc, const char* name,
               std::initializer_list<std::pair<const char*, std::string>> attrs) {
    Elem* e = doc.NewElement(name);
    for (const auto& a : attrs) e->SetAttribute(a.first, a.second.c_str());
    return e;
}

// The <floating> of mkbound mk (mkbound lists "20,21" and ranges "20-22" included).
Elem* find_floating(Elem* casedef, int mk) {
    Elem* fl = casedef ? casedef->FirstChildElement("floatings") : nullptr;
    for (Elem* f = fl ? fl->FirstChildElement("floating") : nullptr; f; f = f->NextSiblingElement("floating")) {
        const char* v = f->Attribute("mkbound");
        if (!v) continue;
        std::string s = v;
        std::size_t at = 0;
        while (at <= s.size()) {
            const std::size_t comma = s.find(',', at);
            const std::string item = s.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
            double a = 0, b = 0;
            const auto dash = item.find('-', 1);
            if (dash == std::string::npos ? xml::parse_number(item, a) && (b = a, true)
                                          : xml::parse_number(item.substr(0, dash), a) &&
                                                xml::parse_number(item.substr(dash + 1), b))
                if (mk >= a && mk <= b) return f;
            if (comma == std::string::npos) break;
            at = comma + 1;
        }
    }
    return nullptr;
}

// Relative file names name the same file from OUT's folder.
void rebase_paths(Elem* e, const fs::path& from, const fs::path& to) {
    for (; e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        for (const char* a : {"file", "modelfile"}) {
            const bool path_attr = (std::string(a) == "file" && (n == "drawfilestl" || n == "propertyfile")) ||
                                   (std::string(a) == "modelfile" && n.rfind("body", 0) == 0);
            const char* v = e->Attribute(a);
            if (!path_attr || !v || fs::path(v).is_absolute()) continue;
            const fs::path target = fs::weakly_canonical(from / v);
            e->SetAttribute(a, target.lexically_relative(fs::weakly_canonical(to)).string().c_str());
        }
        rebase_paths(e->FirstChildElement(), from, to);
    }
}
}  // namespace

PlaceResult place_body(tinyxml2::XMLDocument& doc, const std::string& file, const PlaceRequest& r) {
    Elem* root = doc.RootElement();
    if (!root) xml::fail(file, nullptr, "empty document");
    Elem* casedef = root->FirstChildElement("casedef");
    Elem* def = child_path(root, {"casedef", "geometry", "definition"});
    if (!def) xml::fail(file, root, "no casedef/geometry/definition");
    Elem* pmin = def->FirstChildElement("pointmin");
    Elem* pmax = def->FirstChildElement("pointmax");
    if (!pmin || !pmax) xml::fail(file, def, "expected <pointmin> and <pointmax>");
    PlaceResult out;
    out.dim = attr(file, pmin, "y") == attr(file, pmax, "y") ? 2 : 3;
    if (out.dim == 3 && !r.y) xml::fail(file, def, "a 3-D case: give --y, the y of the body's centre");
    if (!(r.gradient > 0 || r.gradient < 0)) throw InputError("--slope", 0, "", "the gradient must not be 0");

    Elem* floating = find_floating(casedef, r.mkbound);
    if (!floating)
        xml::fail(file, casedef ? casedef->FirstChildElement("floatings") : casedef,
                  "no <floating> with mkbound " + std::to_string(r.mkbound) + " (only a floating body can be placed)");
    for (const char* given : {"center", "inertia", "inertiafull"})
        if (floating->FirstChildElement(given))
            xml::fail(file, floating->FirstChildElement(given),
                      std::string("<") + given + "> would no longer match the moved body: remove it (gencase "
                      "computes it from the particles)");

    // The body's section of the mainlist: from its setmkbound to the next setmk*.
    Elem* ml = child_path(root, {"casedef", "geometry", "commands", "mainlist"});
    if (!ml) xml::fail(file, root, "no casedef/geometry/commands/mainlist");
    Elem* box = nullptr;
    Elem* section = nullptr;
    int draws = 0;
    bool in_body = false;
    for (Elem* e = ml->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        if (n.rfind("setmk", 0) == 0) {
            in_body = n == "setmkbound" && xml::opt_number(file, e, "mk", -1) == r.mkbound;
            if (in_body && !section) section = e;
        } else if (in_body && (n.rfind("draw", 0) == 0 || n.rfind("fill", 0) == 0)) {
            ++draws;
            if (n == "drawbox") box = e;
        }
    }
    if (!section) xml::fail(file, ml, "no <setmkbound mk=\"" + std::to_string(r.mkbound) + "\"> in the mainlist");
    if (draws != 1 || !box)
        xml::fail(file, section, "the body must be drawn by exactly one drawbox to be placed (found " +
                                     std::to_string(draws) + " draw commands)");
    if (const Elem* fill = box->FirstChildElement("boxfill"))
        if (!fill->GetText() || std::string(fill->GetText()).find("solid") == std::string::npos)
            xml::fail(file, fill, "the body's drawbox must be <boxfill>solid</boxfill>");
    Elem* size = box->FirstChildElement("size");
    Elem* point = box->FirstChildElement("point");
    if (!point) xml::fail(file, box, "missing <point>");
    double s[3];
    const char* names[3] = {"x", "y", "z"};
    if (size) {
        for (int a = 0; a < 3; ++a) s[a] = attr(file, size, names[a]);
    } else if (Elem* end = box->FirstChildElement("endpoint")) {
        for (int a = 0; a < 3; ++a) s[a] = attr(file, end, names[a]) - attr(file, point, names[a]);
    } else {
        xml::fail(file, box, "missing <size> or <endpoint>");
    }
    out.length = s[0];
    out.width = s[1];
    out.height = s[2];
    if (!(out.length > 0 && out.height > 0 && (out.dim == 2 || out.width > 0)))
        xml::fail(file, box, "the box must have a positive size");

    const double theta = std::atan(r.gradient);
    if (r.x.has_value() == r.along.has_value())
        throw InputError("--x/--along", 0, "", "give exactly one of --x X and --along S");
    out.x = r.x ? *r.x : r.toex + *r.along * std::cos(theta);
    out.along = (out.x - r.toex) / std::cos(theta);
    const double half_run = 0.5 * out.length * std::cos(theta);
    if (r.gradient > 0 ? out.x - half_run < r.toex : out.x + half_run > r.toex)
        throw InputError("--x/--along", 0, "",
                         "the body would hang over the slope's toe (x = " + num(r.toex) + " m): its bottom-face "
                         "centre at x = " + num(out.x) + " m is less than half its length from it");

    Placement p;
    p.boulder.length = out.length;
    p.boulder.width = out.width;
    p.boulder.height = out.height;
    p.xb0 = out.x;
    p.toex = r.toex;
    p.toez = r.toez;
    p.gradient = r.gradient;
    p.dim = out.dim;
    p.ymid = r.y.value_or(0.0);
    p.dp = case_dp(doc, file);
    out.pose = boulder_pose(p);

    const BoxPose& q = out.pose;
    const std::string note = " surge place: mkbound " + std::to_string(r.mkbound) + ", bottom-face centre on the slope at x = " +
                             num(out.x) + " m (" + num(out.along) + " m along it from the toe), moved dp/2 along the slope normal ";
    Elem* nb = new_elem(doc, "drawbox", {});
    nb->InsertEndChild(doc.NewElement("boxfill"))->ToElement()->SetText("solid");
    nb->InsertEndChild(new_elem(doc, "point", {{"x", num(q.point[0])}, {"y", num(q.point[1])}, {"z", num(q.point[2])}}));
    nb->InsertEndChild(new_elem(doc, "size", {{"x", num(q.size[0])}, {"y", num(q.size[1])}, {"z", num(q.size[2])}}));
    tinyxml2::XMLNode* at = box->PreviousSibling();
    auto insert = [&](tinyxml2::XMLNode* node) {
        at = at ? ml->InsertAfterChild(at, node) : ml->InsertFirstChild(node);
    };
    insert(doc.NewComment(note.c_str()));
    insert(new_elem(doc, "matrixsave", {}));
    insert(new_elem(doc, "matrixreset", {}));
    insert(new_elem(doc, "move", {{"x", num(q.move[0])}, {"y", num(q.move[1])}, {"z", num(q.move[2])}}));
    insert(new_elem(doc, "rotate", {{"ang", num(q.angle_deg)}, {"x", "0"}, {"y", "1"}, {"z", "0"}}));
    insert(nb);
    insert(new_elem(doc, "matrixload", {}));
    ml->DeleteChild(box);
    return out;
}

PlaceResult place_body_file(const std::string& in, const std::string& out, const PlaceRequest& r) {
    tinyxml2::XMLDocument doc;
    xml::load(doc, in);
    PlaceResult res = place_body(doc, in, r);
    const fs::path out_dir = fs::absolute(out).parent_path();
    if (!fs::is_directory(out_dir)) throw InputError(out, 0, "", "its folder does not exist");
    const fs::path in_dir = fs::absolute(in).parent_path();
    if (fs::weakly_canonical(in_dir) != fs::weakly_canonical(out_dir)) rebase_paths(doc.RootElement(), in_dir, out_dir);
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    write_text_atomic(out, printer.CStr());
    return res;
}

}  // namespace surge::campaign
