// casedef: constantsdef, mkconfig, geometry/definition, floatings, properties, motion.
#include "case_reader.hpp"
#include "floating_series.hpp"

#include "initials.hpp"
#include "surge/core/xml_load.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace surge::gencase {
using namespace xml;

namespace {
void read_definition(CaseXml& x, const Elem* e, double dp_override, CaseModel& m) {
    x.definition = e;
    at_most_once(x.ctx, e, {"pointref", "pointmin", "pointmax"});
    m.dp = dp_override > 0 ? dp_override : req_double(x.ctx, e, "dp");
    if (!(m.dp > 0) || !std::isfinite(m.dp))
        fail(x.ctx, e, "dp must be a positive number (got " + attr_str(e, "dp") + ")");
    bool has_ref = false;
    for_children(x.ctx, e, {"pointref", "pointmin", "pointmax"}, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "pointref") {
            m.pointref = req_vec3(x.ctx, k);
            has_ref = true;
        } else if (n == "pointmin") {
            m.pointmin = req_vec3(x.ctx, k);
        } else {
            m.pointmax = req_vec3(x.ctx, k);
        }
    });
    req_child(x.ctx, e, "pointmin");
    req_child(x.ctx, e, "pointmax");
    // Without pointref GenCase aligns the lattice on pointmin.
    if (!has_ref) m.pointref = m.pointmin;
    for (int a = 0; a < 3; ++a)
        if (m.pointmax[a] < m.pointmin[a])
            fail(x.ctx, e, std::string("pointmax.") + "xyz"[a] + " is below pointmin." + "xyz"[a]);
    m.dim = m.pointmin.y() == m.pointmax.y() ? 2 : 3;
}

void read_mkconfig(CaseXml& x, const Elem* e, CaseModel& m) {
    x.boundcount = attr_int(x.ctx, e, "boundcount", 240);
    x.fluidcount = attr_int(x.ctx, e, "fluidcount", 9);
    if (x.boundcount < 1 || x.fluidcount < 1) fail(x.ctx, e, "boundcount and fluidcount must be >= 1");
    // DualSPHysics numbers fluid mks from 1 and boundary mks after them, leaving one gap.
    m.mkfluidfirst = 1;
    m.mkboundfirst = x.fluidcount + 2;
    if (m.mkboundfirst + x.boundcount > 65535) fail(x.ctx, e, "too many mks (limit 65535)");
    for_children(x.ctx, e, {"mkorientbound", "mkorientfluid"}, [](const Elem*) {});
}
}  // namespace

void read_constants(CaseXml& x, const Elem* e, CaseModel& m) {
    Constants& c = m.constants;
    at_most_once(x.ctx, e, {"lattice", "gravity", "rhop0", "rhopgradient", "hswl", "gamma", "speedsystem",
                            "coefsound", "speedsound", "coefh", "hdp", "cflnumber", "h", "b", "massbound",
                            "massfluid"});
    for_children(x.ctx, e,
                 {"lattice", "gravity", "rhop0", "rhopgradient", "hswl", "gamma", "speedsystem",
                  "coefsound", "speedsound", "coefh", "hdp", "cflnumber", "h", "b", "massbound",
                  "massfluid"},
                 [&](const Elem* k) {
                     const std::string n = k->Name();
                     if (n == "lattice") {
                         c.lattice_bound = attr_int(x.ctx, k, "bound", 1);
                         c.lattice_fluid = attr_int(x.ctx, k, "fluid", 1);
                         for (int v : {c.lattice_bound, c.lattice_fluid})
                             if (v != 1 && v != 2)
                                 fail(x.ctx, k, "lattice bound and fluid must be 1 (cubic) or 2 (body-centred)");
                     } else if (n == "gravity") {
                         c.gravity = attr_vec3(x.ctx, k, c.gravity);
                     } else if (n == "rhop0") {
                         c.rhop0 = value_of(x.ctx, k);
                     } else if (n == "rhopgradient") {
                         c.rhopgradient = attr_int(x.ctx, k, "value", 2);
                         if (c.rhopgradient < 0 || c.rhopgradient > 3)
                             fail(x.ctx, k, "rhopgradient must be 1 (rhop0), 2 (water column) or 3 (max. height)");
                     } else if (n == "hswl") {
                         c.hswl_auto = attr_bool(x.ctx, k, "auto", true);
                         c.hswl = attr_double(x.ctx, k, "value", 0);
                     } else if (n == "gamma") {
                         c.gamma = value_of(x.ctx, k);
                     } else if (n == "speedsystem") {
                         c.speedsystem_auto = attr_bool(x.ctx, k, "auto", true);
                         c.speedsystem = attr_double(x.ctx, k, "value", 0);
                     } else if (n == "coefsound") {
                         c.coefsound = value_of(x.ctx, k);
                     } else if (n == "speedsound") {
                         c.speedsound_auto = attr_bool(x.ctx, k, "auto", true);
                         c.speedsound = attr_double(x.ctx, k, "value", 0);
                     } else if (n == "coefh") {
                         c.coefh = value_of(x.ctx, k);
                     } else if (n == "hdp") {
                         c.hdp = value_of(x.ctx, k);
                     } else if (n == "cflnumber") {
                         c.cflnumber = value_of(x.ctx, k);
                     } else {
                         // h, b, massbound, massfluid: computed unless auto="false" gives them.
                         const bool automatic = attr_bool(x.ctx, k, "auto", true);
                         const double v = automatic ? 0 : req_double(x.ctx, k, "value");
                         if (!automatic && !(v > 0))
                             fail(x.ctx, k, n + " given with auto=\"false\" must be positive (got " +
                                                attr_str(k, "value") + ")");
                         if (n == "h") c.h_auto = automatic, c.h = v;
                         else if (n == "b") c.b_auto = automatic, c.b = v;
                         else if (n == "massbound") c.massbound_auto = automatic, c.massbound = v;
                         else c.massfluid_auto = automatic, c.massfluid = v;
                     }
                 });
    if (!(c.rhop0 > 0)) fail(x.ctx, child(e, "rhop0"), "rhop0 must be positive");
    if (!(c.gamma > 0 && c.gamma <= 20))
        fail(x.ctx, child(e, "gamma"), "gamma must be in (0, 20] (7 for water; the Tait pressure is (rho/rho0)^gamma)");
    if (!(c.cflnumber > 0 && c.cflnumber <= 1)) fail(x.ctx, child(e, "cflnumber"), "cflnumber must be in (0, 1]");
    if (!(c.coefsound > 0)) fail(x.ctx, child(e, "coefsound"), "coefsound must be positive");
    for (const auto& [name, v] : {std::pair<const char*, double>{"hswl", c.hswl}, {"speedsystem", c.speedsystem},
                                  {"speedsound", c.speedsound}, {"coefh", c.coefh}, {"hdp", c.hdp}})
        if (!(v >= 0)) fail(x.ctx, child(e, name), std::string(name) + " must be non-negative");
    if (!(c.coefh > 0) && !(c.hdp > 0)) fail(x.ctx, e, "coefh (or hdp) must be positive");
}

void read_floatings(CaseXml& x, const Elem* e, CaseModel&) {
    for_children(x.ctx, e, {"floating"}, [&](const Elem* f) {
        FloatingDecl d;
        d.elem = f;
        if (!has_attr(f, "mkbound")) fail(x.ctx, f, "missing attribute mkbound");
        const std::vector<int> mks = parse_mk_list(x, f, attr_str(f, "mkbound"), x.boundcount);
        if (mks.empty())
            fail(x.ctx, f, "mkbound=\"" + shown(attr_str(f, "mkbound")) + "\" names no mk below boundcount " +
                               std::to_string(x.boundcount));
        d.body.rhopbody = attr_double(x.ctx, f, "rhopbody", 0);
        d.relativeweight = attr_double(x.ctx, f, "relativeweight", 0);
        if (has_attr(f, "relativeweight") && !(d.relativeweight > 0))
            fail(x.ctx, f, "relativeweight must be positive (the body's density over rhop0)");
        if (d.relativeweight > 0 && d.body.rhopbody > 0)
            fail(x.ctx, f, "give rhopbody or relativeweight, not both");
        d.property = attr_str(f, "property");
        at_most_once(x.ctx, f, {"massbody", "masspart", "center", "inertia", "inertiafull", "translationDOF",
                                "rotationDOF", "linearvelini", "angularvelini", "linearvel", "angularvel",
                                "linearforce", "angularforce"});
        for_children(x.ctx, f,
                     {"massbody", "masspart", "center", "inertia", "inertiafull", "translationDOF",
                      "rotationDOF", "linearvelini", "angularvelini", "linearvel", "angularvel", "linearforce",
                      "angularforce"},
                     [&](const Elem* k) {
                         const std::string n = k->Name();
                         if (n == "massbody") {
                             d.has_massbody = true;
                             d.massbody = value_of(x.ctx, k);
                             if (!(d.massbody > 0)) fail(x.ctx, k, "massbody must be positive");
                         } else if (n == "masspart") {
                             x.warnings.push_back("masspart ignored: floating particle mass is massbody/count");
                         } else if (n == "center") {
                             d.has_center = true;
                             d.body.center = req_vec3(x.ctx, k);
                         } else if (n == "inertia") {
                             d.has_inertia = true;
                             d.body.inertia = req_vec3(x.ctx, k).asDiagonal();
                         } else if (n == "inertiafull") {
                             d.has_inertia = true;
                             int row = 0;
                             for_children(x.ctx, k, {"values"}, [&](const Elem* v) {
                                 if (row > 2) fail(x.ctx, v, "inertiafull has three <values> rows");
                                 for (int col = 0; col < 3; ++col) {
                                     const std::string a = "v" + std::to_string(row + 1) + std::to_string(col + 1);
                                     d.body.inertia(row, col) = req_double(x.ctx, v, a.c_str());
                                 }
                                 ++row;
                             });
                             if (row != 3) fail(x.ctx, k, "inertiafull needs three <values> rows");
                         } else if (n == "translationDOF") {
                             d.body.translation_dof = attr_vec3(x.ctx, k, Vec3(1, 1, 1));
                         } else if (n == "rotationDOF") {
                             d.body.rotation_dof = attr_vec3(x.ctx, k, Vec3(1, 1, 1));
                         } else if (n == "linearvelini") {
                             d.body.linvelini = attr_vec3(x.ctx, k);
                         } else if (n == "angularvelini") {
                             d.body.angvelini = attr_vec3(x.ctx, k);
                         } else if (n == "linearvel") {
                             d.body.linearvel = read_floating_series(x.ctx, k, "vel");
                         } else if (n == "angularvel") {
                             d.body.angularvel = read_floating_series(x.ctx, k, "vel");
                         } else if (n == "linearforce") {
                             d.body.linearforce = read_floating_series(x.ctx, k, "force");
                         } else {
                             d.body.angularforce = read_floating_series(x.ctx, k, "force");
                         }
                     });
        if (!d.has_massbody && !(d.body.rhopbody > 0) && !(d.relativeweight > 0))
            fail(x.ctx, f, "a floating needs rhopbody > 0, relativeweight > 0 or <massbody>");
        if (mks.size() > 1 && (d.has_center || d.has_inertia))
            fail(x.ctx, f, "<center> and <inertia> describe one body, and mkbound=\"" + shown(attr_str(f, "mkbound")) +
                               "\" names several: give them in one <floating> per body, or leave them out (computed)");
        // A list makes one body per mk, each with these settings (and massbody each).
        for (int mk : mks) {
            for (const auto& o : x.floatings)
                if (o.body.mkbound == mk)
                    fail(x.ctx, f, "mkbound " + std::to_string(mk) + " is already a floating (line " +
                                       std::to_string(o.elem->GetLineNum()) + ")");
            d.body.mkbound = mk;
            d.from_list = mks.size() > 1;
            x.floatings.push_back(d);
        }
    });
}

namespace {
// Kfric etc. as attributes or as <Kfric value=".."/> children, both seen in DualSPHysics files.
// The "_User" names (Kfric_User, ...) are DualSPHysics' way to override one value of a
// material file's property with a second property ("pvc+SetKfric"); later ones win.
void read_material(CaseXml& x, const Elem* p, Material& mat) {
    auto take = [&](const char* key, double& out) {
        for (const std::string k : {std::string(key), std::string(key) + "_User"}) {
            if (has_attr(p, k.c_str())) out = req_double(x.ctx, p, k.c_str());
            if (const Elem* c = child(p, k.c_str())) out = value_of(x.ctx, c);
        }
    };
    take("Kfric", mat.kfric);
    take("Sfric", mat.sfric);
    take("Restitution_Coefficient", mat.restitution);
    take("Young_Modulus", mat.young);
    take("PoissonRatio", mat.poisson);
}
}  // namespace

std::vector<int> parse_mk_list(const CaseXml& x, const Elem* e, const std::string& s, int limit) {
    std::vector<int> out;
    std::stringstream ss(s);
    std::string item;
    auto bad = [&](const std::string& why) {
        fail(x.ctx, e, "cannot read mk list \"" + shown(s) + "\": " + why +
                           " (expected mks and ranges such as \"1,3,5-7\")");
    };
    auto number = [&](const std::string& t) {
        const auto b = t.find_first_not_of(" \t"), en = t.find_last_not_of(" \t");
        if (b == std::string::npos) bad("an empty item");
        const std::string v = t.substr(b, en - b + 1);
        if (v.find_first_not_of("0123456789") != std::string::npos || v.size() > 9) bad("\"" + shown(v, 20) + "\" is not an mk");
        return std::stol(v);
    };
    while (std::getline(ss, item, ',')) {
        const auto dash = item.find('-');
        const long a = number(item.substr(0, dash));
        const long b = dash == std::string::npos ? a : number(item.substr(dash + 1));
        if (b < a) bad("range " + std::to_string(a) + "-" + std::to_string(b) + " goes down");
        for (long v = a; v <= std::min<long>(b, limit - 1L); ++v) out.push_back(static_cast<int>(v));
    }
    if (!s.empty() && s.back() == ',') bad("an empty item");
    return out;
}

void read_properties(CaseXml& x, const Elem* e) {
    for_children(x.ctx, e, {"links", "property", "propertyfile"}, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "property") {
            Material mat;
            read_material(x, k, mat);
            x.properties[attr_str(k, "name")] = mat;
        } else if (n == "propertyfile") {
            // An external file of <property> elements under the element path given.
            namespace fs = std::filesystem;
            const fs::path file = fs::path(x.ctx.dir) / attr_str(k, "file");
            tinyxml2::XMLDocument doc;
            try {
                load_xml(doc, file.string());
            } catch (const InputError& e) {
                fail(x.ctx, k, std::string("cannot read property file: ") + e.what());
            }
            CaseXml sub;
            sub.ctx = {file.string(), x.ctx.dir};
            for (const Elem* p = doc.RootElement()->FirstChildElement("property"); p;
                 p = p->NextSiblingElement("property")) {
                Material mat;
                read_material(sub, p, mat);
                x.properties[attr_str(p, "name")] = mat;
            }
        } else {
            for_children(x.ctx, k, {"link"}, [&](const Elem* l) {
                if (has_attr(l, "mkfluid")) return;  // fluid properties have no effect on contact
                for (int mk : parse_mk_list(x, l, attr_str(l, "mkbound"), x.boundcount))
                    x.links[mk] = attr_str(l, "property");
            });
        }
    });
}

}  // namespace surge::gencase

namespace surge::gencase {
using namespace xml;

CaseXml read_case_xml(const std::string& path, double dp_override, CaseModel& m) {
    namespace fs = std::filesystem;
    CaseXml x;
    x.ctx.file = path;
    x.ctx.dir = fs::path(path).parent_path().string();
    if (x.ctx.dir.empty()) x.ctx.dir = ".";
    if (!fs::exists(path)) throw InputError(path, 0, "", "file not found");
    x.doc = std::make_unique<tinyxml2::XMLDocument>();
    load_xml(*x.doc, path);
    x.root = x.doc->RootElement();
    if (!x.root || std::string(x.root->Name()) != "case")
        fail(x.ctx, x.root, "the root element must be <case> (a DualSPHysics GenCase XML)");
    mark_used(x.root);
    m.source_xml = fs::absolute(path).string();
    m.name = fs::path(path).stem().string();
    if (m.name.size() > 4 && m.name.substr(m.name.size() - 4) == "_Def") m.name.resize(m.name.size() - 4);

    at_most_once(x.ctx, x.root, {"casedef", "execution"});
    const Elem* casedef = req_child(x.ctx, x.root, "casedef");
    for_children(x.ctx, x.root, {"casedef", "execution"}, [](const Elem*) {});
    at_most_once(x.ctx, casedef, {"constantsdef", "mkconfig", "geometry", "floatings", "properties", "motion", "initials", "normals"});
    // constantsdef and geometry/definition first: drawing needs dp and h.
    const Elem* geometry = req_child(x.ctx, casedef, "geometry");
    at_most_once(x.ctx, geometry, {"definition", "commands"});
    // mkconfig first: mk lists elsewhere are bounded by its boundcount.
    if (const Elem* k = child(casedef, "mkconfig")) read_mkconfig(x, k, m);
    for_children(x.ctx, casedef, {"constantsdef", "mkconfig", "geometry", "floatings", "properties", "motion", "initials", "normals"},
                 [&](const Elem* k) {
                     const std::string n = k->Name();
                     if (n == "constantsdef") read_constants(x, k, m);
                     else if (n == "floatings") read_floatings(x, k, m);
                     else if (n == "properties") read_properties(x, k);
                     else if (n == "motion") read_motion(x, k, m);
                     else if (n == "initials") read_initials(x, k, x.initials);
                     else if (n == "normals") read_normals(x, k);
                 });
    for_children(x.ctx, geometry, {"definition", "commands"}, [&](const Elem* k) {
        if (std::string(k->Name()) == "definition") read_definition(x, k, dp_override, m);
    });
    req_child(x.ctx, geometry, "definition");
    if (m.dim == 2 && !x.off_plane_turns.empty())
        fail(x.ctx, x.off_plane_turns.front(),
             "a 2-D case turns about y only (expected the file's Euler angles about x and z to be 0)");
    const Elem* commands = req_child(x.ctx, geometry, "commands");
    at_most_once(x.ctx, commands, {"mainlist"});
    for_children(x.ctx, commands, {"mainlist"}, [&](const Elem* k) { x.mainlist = k; });
    if (!x.mainlist) fail(x.ctx, commands, "missing <mainlist> element");
    if (const Elem* ex = child(x.root, "execution")) read_execution(x, ex, m);

    // Friction of floatings and fixed walls from the properties they are linked to.
    auto material_of = [&](const std::string& names, const Elem* where) {
        Material out;
        std::stringstream ss(names);
        std::string one;
        while (std::getline(ss, one, '+')) {
            auto it = x.properties.find(one);
            if (it == x.properties.end()) fail(x.ctx, where, "unknown property \"" + shown(one) + "\"");
            if (it->second.kfric >= 0) out.kfric = it->second.kfric;
            if (it->second.sfric >= 0) out.sfric = it->second.sfric;
            if (it->second.restitution >= 0) out.restitution = it->second.restitution;
            if (it->second.young >= 0) out.young = it->second.young;
            if (it->second.poisson >= 0) out.poisson = it->second.poisson;
        }
        return out;
    };
    // Young's modulus and Poisson ratio: one note per property combination that gives them.
    std::set<std::string> elastic_noted;
    auto note_elastic = [&](const std::string& prop, const Material& mat) {
        if ((mat.young < 0 && mat.poisson < 0) || !elastic_noted.insert(prop).second) return;
        std::ostringstream os;
        os << "property \"" << prop << "\": Young_Modulus " << mat.young << " Pa and PoissonRatio " << mat.poisson
           << " read, not used: Surge's contacts (ODE) are rigid, as with Chrono's default NSC contact; "
              "its Kfric, Sfric and Restitution_Coefficient are used";
        x.notes.push_back(os.str());
    };
    for (auto& f : x.floatings) {
        if (f.relativeweight > 0) f.body.rhopbody = f.relativeweight * m.constants.rhop0;
        std::string prop = f.property;
        if (prop.empty() && x.links.count(f.body.mkbound)) prop = x.links[f.body.mkbound];
        if (prop.empty()) continue;
        const Material mat = material_of(prop, f.elem);
        f.body.kfric = mat.kfric;
        f.body.sfric = mat.sfric;
        f.body.restitution = mat.restitution;
        note_elastic(prop, mat);
    }
    const Elem* props = child(casedef, "properties");
    for (const auto& [mk, prop] : x.links) {
        bool floating = false;
        for (const auto& f : x.floatings) floating = floating || f.body.mkbound == mk;
        if (floating) continue;
        const Material mat = material_of(prop, props);
        m.contact.materials.push_back({mk, mat.kfric, mat.sfric, mat.restitution});
        note_elastic(prop, mat);
    }
    // Values written on execution/special/chrono bodies win over properties.
    for (const auto& [mk, mat] : x.chrono_materials) {
        bool done = false;
        for (auto& f : x.floatings)
            if (f.body.mkbound == mk) {
                if (mat.kfric >= 0) f.body.kfric = mat.kfric;
                if (mat.sfric >= 0) f.body.sfric = mat.sfric;
                if (mat.restitution >= 0) f.body.restitution = mat.restitution;
                done = true;
            }
        for (auto& c : m.contact.materials)
            if (!done && c.mkbound == mk) {
                if (mat.kfric >= 0) c.kfric = mat.kfric;
                if (mat.sfric >= 0) c.sfric = mat.sfric;
                if (mat.restitution >= 0) c.restitution = mat.restitution;
                done = true;
            }
        if (!done) m.contact.materials.push_back({mk, mat.kfric, mat.sfric, mat.restitution});
    }
    // An mk of a floating list that a motion or wavemaker moves stays moving ("1-1000" with a piston).
    std::vector<FloatingDecl> kept;
    for (auto& f : x.floatings) {
        bool moving = false;
        for (const auto& g : m.motions)
            for (int v : g.mkbounds) moving = moving || v == f.body.mkbound;
        for (int v : m.wavemaker_mkbounds()) moving = moving || v == f.body.mkbound;
        if (moving && !f.from_list)
            fail(x.ctx, f.elem, "mkbound " + std::to_string(f.body.mkbound) + " is floating and moved by a motion or wavemaker");
        if (!moving) kept.push_back(f);
    }
    x.floatings = std::move(kept);
    m.floatings.clear();
    for (auto& f : x.floatings) {
        if (x.chrono_names.count(f.body.mkbound)) f.body.name = x.chrono_names[f.body.mkbound];
        m.floatings.push_back(f.body);
    }
    return x;
}

ParticleType bound_type(const CaseModel& m, int mkbound) {
    for (const auto& f : m.floatings)
        if (f.mkbound == mkbound) return ParticleType::Floating;
    for (const auto& g : m.motions)
        for (int v : g.mkbounds)
            if (v == mkbound) return ParticleType::Moving;
    for (int v : m.wavemaker_mkbounds())
        if (v == mkbound) return ParticleType::Moving;
    return ParticleType::Fixed;
}

}  // namespace surge::gencase
