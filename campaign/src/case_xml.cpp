// Editing the base case's XML for the campaign's cases (docs/campaign.md "Case files").
#include "surge/campaign/case_xml.hpp"

#include "surge/core/errors.hpp"
#include "xml_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>

namespace surge::campaign {
namespace {
using xml::Elem;
constexpr double kPi = 3.14159265358979323846;

Elem* path_child(Elem* e, std::initializer_list<const char*> names) {
    for (const char* n : names) e = e ? e->FirstChildElement(n) : nullptr;
    return e;
}

Elem* get_or_add(tinyxml2::XMLDocument& doc, Elem* parent, const char* name) {
    Elem* e = parent->FirstChildElement(name);
    return e ? e : parent->InsertEndChild(doc.NewElement(name))->ToElement();
}

// "20", "20,21" or "20-22" (DualSPHysics mk lists).
std::vector<int> mk_list(const std::string& file, const Elem* e) {
    const char* v = e->Attribute("mkbound");
    if (!v) xml::fail(file, e, "missing attribute mkbound");
    std::vector<int> out;
    std::stringstream ss(v);
    std::string item;
    while (std::getline(ss, item, ',')) {
        double a = 0, b = 0;
        const auto dash = item.find('-', 1);
        const bool range = dash != std::string::npos;
        if (!xml::parse_number(range ? item.substr(0, dash) : item, a) ||
            (range && !xml::parse_number(item.substr(dash + 1), b)))
            xml::fail(file, e, std::string("mkbound=\"") + v + "\" is not a list of mk numbers");
        if (!range) b = a;
        for (int k = static_cast<int>(a); k <= static_cast<int>(b); ++k) out.push_back(k);
    }
    return out;
}

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

Elem* new_elem(tinyxml2::XMLDocument& doc, const char* name,
               std::initializer_list<std::pair<const char*, std::string>> attrs) {
    Elem* e = doc.NewElement(name);
    for (const auto& a : attrs) e->SetAttribute(a.first, a.second.c_str());
    return e;
}

Elem* mainlist_of(tinyxml2::XMLDocument& doc, const std::string& file) {
    Elem* ml = path_child(doc.RootElement(), {"casedef", "geometry", "commands", "mainlist"});
    if (!ml) xml::fail(file, doc.RootElement(), "no casedef/geometry/commands/mainlist");
    return ml;
}
}  // namespace

BoxPose boulder_pose(const Placement& p) {
    const Boulder& b = p.boulder;
    const double L = b.length * p.scale, W = b.width * p.scale, H = b.height * p.scale;
    const double theta = std::atan(p.gradient);
    // Bottom-face centre on the slope's surface, then dp/2 out along the surface normal
    // (-sin, 0, cos): the body's real surface lies dp/2 beyond its particles (docs/floating.md).
    const double zs = p.toez + p.gradient * (p.xb0 - p.toex);
    BoxPose r;
    r.move[0] = p.xb0 - 0.5 * p.dp * std::sin(theta);
    r.move[1] = p.dim == 3 ? p.ymid : 0.0;
    r.move[2] = zs + 0.5 * p.dp * std::cos(theta);
    r.angle_deg = -theta * 180 / kPi;  // GenCase's rotate about +y turns +x towards -z
    // 2-D: the y extent only has to cover the y = 0 lattice plane (as the examples draw it).
    r.point[0] = -L / 2;
    r.point[1] = p.dim == 3 ? -W / 2 : -1.0;
    r.point[2] = 0;
    r.size[0] = L;
    r.size[1] = p.dim == 3 ? W : 2.0;
    r.size[2] = H;
    r.mass = b.density * L * H * (p.dim == 3 ? W : 1.0);  // 2-D: per metre of width
    return r;
}

double case_dp(const tinyxml2::XMLDocument& doc, const std::string& file) {
    const Elem* def = path_child(const_cast<Elem*>(doc.RootElement()), {"casedef", "geometry", "definition"});
    if (!def) xml::fail(file, doc.RootElement(), "no casedef/geometry/definition");
    return xml::req_number(file, def, "dp");
}

std::vector<int> strip_floating_bodies(tinyxml2::XMLDocument& doc, const std::string& file) {
    Elem* root = doc.RootElement();
    if (!root) xml::fail(file, nullptr, "empty document");
    std::vector<int> mks;
    Elem* casedef = root->FirstChildElement("casedef");
    if (Elem* fl = casedef ? casedef->FirstChildElement("floatings") : nullptr) {
        for (Elem* f = fl->FirstChildElement("floating"); f; f = f->NextSiblingElement("floating"))
            for (int mk : mk_list(file, f)) mks.push_back(mk);
        casedef->DeleteChild(fl);
    }
    if (mks.empty()) return mks;
    const std::set<int> floating(mks.begin(), mks.end());

    // Mainlist: a floating body's section runs from its setmkbound to the next setmk*.
    Elem* ml = mainlist_of(doc, file);
    bool in_body = false;
    for (Elem* e = ml->FirstChildElement(); e;) {
        Elem* next = e->NextSiblingElement();
        const std::string n = e->Name();
        if (n.rfind("setmk", 0) == 0) {
            in_body = n == "setmkbound" && floating.count(static_cast<int>(xml::opt_number(file, e, "mk", -1)));
            if (in_body) ml->DeleteChild(e);
        } else if (in_body && (n.rfind("draw", 0) == 0 || n.rfind("fill", 0) == 0)) {
            ml->DeleteChild(e);
        }
        e = next;
    }
    // Chrono entries of the removed bodies.
    if (Elem* chrono = path_child(root, {"execution", "special", "chrono"}))
        for (Elem* e = chrono->FirstChildElement("bodyfloating"); e;) {
            Elem* next = e->NextSiblingElement("bodyfloating");
            const std::vector<int> own = mk_list(file, e);
            if (std::any_of(own.begin(), own.end(), [&](int mk) { return floating.count(mk) > 0; }))
                chrono->DeleteChild(e);
            e = next;
        }
    return mks;
}

int add_boulder(tinyxml2::XMLDocument& doc, const std::string& file, const Placement& p,
                const std::vector<int>& free_mk) {
    Elem* root = doc.RootElement();
    Elem* casedef = root ? root->FirstChildElement("casedef") : nullptr;
    if (!casedef) xml::fail(file, root, "no casedef");
    Elem* ml = mainlist_of(doc, file);
    const Boulder& b = p.boulder;
    const double theta = std::atan(p.gradient);
    const double half_run = 0.5 * b.length * p.scale * std::cos(theta);
    if (p.gradient > 0 ? p.xb0 - half_run < p.toex : p.xb0 + half_run > p.toex)
        throw RunError(file + ": boulder " + b.name + " at X_B0 = " + num(p.xb0) +
                       " m would overhang the slope's toe (x = " + num(p.toex) + " m)");

    // mkbound: the removed body's, else one above every setmkbound of the mainlist.
    int mk = 0;
    std::string drawmode = "full";  // GenCase's default, restored after the box
    Elem* before = nullptr;         // the first setmkfluid
    for (Elem* e = ml->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        if (n == "setmkbound") mk = std::max(mk, static_cast<int>(xml::opt_number(file, e, "mk", 0)) + 1);
        if (n == "setmkfluid" && !before) before = e;
        if (n == "setdrawmode" && !before && e->Attribute("mode")) drawmode = e->Attribute("mode");
    }
    if (!free_mk.empty()) mk = free_mk.front();
    if (const Elem* mkc = casedef->FirstChildElement("mkconfig"))
        if (mk >= xml::opt_number(file, mkc, "boundcount", 1e9))
            xml::fail(file, mkc, "no free mkbound below boundcount for the boulder (would need " + std::to_string(mk) + ")");

    const BoxPose pose = boulder_pose(p);
    std::vector<Elem*> cmds;
    cmds.push_back(nullptr);  // the comment, below
    cmds.push_back(new_elem(doc, "matrixsave", {}));
    cmds.push_back(new_elem(doc, "matrixreset", {}));
    cmds.push_back(new_elem(doc, "setmkbound", {{"mk", std::to_string(mk)}}));
    cmds.push_back(new_elem(doc, "setdrawmode", {{"mode", "full"}}));
    cmds.push_back(new_elem(doc, "move", {{"x", num(pose.move[0])}, {"y", num(pose.move[1])}, {"z", num(pose.move[2])}}));
    cmds.push_back(new_elem(doc, "rotate", {{"ang", num(pose.angle_deg)}, {"x", "0"}, {"y", "1"}, {"z", "0"}}));
    Elem* box = new_elem(doc, "drawbox", {});
    box->InsertEndChild(doc.NewElement("boxfill"))->ToElement()->SetText("solid");
    box->InsertEndChild(new_elem(doc, "point", {{"x", num(pose.point[0])}, {"y", num(pose.point[1])}, {"z", num(pose.point[2])}}));
    box->InsertEndChild(new_elem(doc, "size", {{"x", num(pose.size[0])}, {"y", num(pose.size[1])}, {"z", num(pose.size[2])}}));
    cmds.push_back(box);
    cmds.push_back(new_elem(doc, "matrixload", {}));
    cmds.push_back(new_elem(doc, "setdrawmode", {{"mode", drawmode}}));
    const std::string comment =
        " surge campaign: boulder " + b.name + " (mkbound " + std::to_string(mk) + "), bottom-face centre on the slope at x = " +
        num(p.xb0) + " m, moved dp/2 along the slope normal ";
    tinyxml2::XMLNode* prev = before ? before->PreviousSibling() : ml->LastChild();
    tinyxml2::XMLNode* at = prev ? ml->InsertAfterChild(prev, doc.NewComment(comment.c_str()))
                                 : ml->InsertFirstChild(doc.NewComment(comment.c_str()));
    for (std::size_t i = 1; i < cmds.size(); ++i) at = ml->InsertAfterChild(at, cmds[i]);

    Elem* floatings = get_or_add(doc, casedef, "floatings");
    Elem* fl = floatings->InsertEndChild(new_elem(doc, "floating", {{"mkbound", std::to_string(mk)}, {"property", "boulder_" + b.name}}))->ToElement();
    fl->InsertEndChild(new_elem(doc, "massbody", {{"value", num(pose.mass)}}));

    Elem* props = get_or_add(doc, casedef, "properties");
    Elem* prop = props->InsertEndChild(new_elem(doc, "property", {{"name", "boulder_" + b.name}, {"Kfric", num(b.kfric)}}))->ToElement();
    if (b.restitution >= 0) prop->SetAttribute("Restitution_Coefficient", num(b.restitution).c_str());

    Elem* execution = get_or_add(doc, root, "execution");
    Elem* special = execution->FirstChildElement("special");
    if (!special) special = execution->InsertFirstChild(doc.NewElement("special"))->ToElement();
    Elem* chrono = get_or_add(doc, special, "chrono");
    chrono->InsertEndChild(new_elem(doc, "bodyfloating", {{"id", b.name}, {"mkbound", std::to_string(mk)}}));
    return mk;
}

}  // namespace surge::campaign
