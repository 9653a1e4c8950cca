// execution/special/wavepaddles (piston_solitary, piston, piston_spectrum, flap, flap_spectrum) and
// execution/special/damping
// (dampingzone, dampingbox, dampingcylinder), with DualSPHysics' `active` switches on the
// sections and their children.
#include "case_reader.hpp"

#include <cctype>
#include <cstdlib>
#include <sstream>
#include <map>

namespace surge::gencase {
using namespace xml;

namespace {
bool active(const CaseXml& x, const Elem* e) { return attr_bool(x.ctx, e, "active", true); }

// An attribute's text in lower case (DualSPHysics reads these words in any case).
std::string lowered(const Elem* e, const char* name) {
    std::string v = attr_str(e, name);
    for (char& c : v) c = char(std::tolower(static_cast<unsigned char>(c)));
    return v;
}

void read_piston_solitary(CaseXml& x, const Elem* e, CaseModel& m) {
    PistonSolitary ps;
    int waves = 1;
    std::map<int, PistonSolitary::Wave> extra;
    bool has_mk = false, has_depth = false, has_h = false;
    for_children(x.ctx, e, {}, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "mkbound") { ps.mkbound = attr_int(x.ctx, k, "value", 0); has_mk = true; }
        else if (n == "theory") ps.theory = attr_int(x.ctx, k, "value", 2);
        else if (n == "start") ps.start = value_of(x.ctx, k);
        else if (n == "depth") { ps.depth = value_of(x.ctx, k); has_depth = true; }
        else if (n == "waveheight") { ps.waveheight = value_of(x.ctx, k); has_h = true; }
        else if (n == "durationcoef") ps.durationcoef = value_of(x.ctx, k);
        else if (n == "pistondir") ps.pistondir = attr_vec3(x.ctx, k, Vec3(1, 0, 0));
        else if (n == "waves") waves = attr_int(x.ctx, k, "value", 1);
        else if (n == "savemotion") return;
        else if (n.rfind("startcoef", 0) == 0 || n.rfind("waveheight", 0) == 0) {
            const bool sc = n.rfind("startcoef", 0) == 0;
            const int idx = std::atoi(n.c_str() + (sc ? 9 : 10));
            if (idx < 2) fail(x.ctx, k, "unknown element in <piston_solitary>");
            (sc ? extra[idx].startcoef : extra[idx].waveheight) = value_of(x.ctx, k);
        } else if (n.rfind("durationcoef", 0) == 0) {
            x.warnings.push_back("piston_solitary: " + n + " ignored (one durationcoef for all waves)");
        } else {
            fail(x.ctx, k, "unknown element in <piston_solitary>");
        }
    });
    if (!has_mk) fail(x.ctx, e, "missing <mkbound>");
    if (!has_depth || !(ps.depth > 0)) fail(x.ctx, e, "missing or non-positive <depth>");
    if (!has_h || !(ps.waveheight > 0)) fail(x.ctx, e, "missing or non-positive <waveheight>");
    if (ps.theory < 1 || ps.theory > 3) fail(x.ctx, child(e, "theory"), "theory must be 1, 2 or 3");
    if (ps.pistondir.norm() == 0) fail(x.ctx, child(e, "pistondir"), "pistondir is zero");
    ps.pistondir.normalize();
    // Waves 2..N take the previous wave's values unless given (DualSPHysics defaults).
    PistonSolitary::Wave prev{1.0, ps.waveheight};
    for (int w = 2; w <= waves; ++w) {
        PistonSolitary::Wave cur = prev;
        if (extra.count(w)) {
            if (extra[w].startcoef > 0) cur.startcoef = extra[w].startcoef;
            if (extra[w].waveheight > 0) cur.waveheight = extra[w].waveheight;
        }
        ps.extra_waves.push_back(cur);
        prev = cur;
    }
    m.pistons.push_back(ps);
}

// What the regular and the irregular piston share: the children read alike and the checks
// of what they give. `read_piston_common` returns false for a child that is none of them.
struct PistonSeen {
    bool mkbound = false, depth = false, height = false, period = false;
};

template <class Piston>
bool read_piston_common(CaseXml& x, const Elem* k, Piston& p, PistonSeen& seen) {
    const std::string n = k->Name();
    if (n == "mkbound") { p.mkbound = attr_int(x.ctx, k, "value", 0); seen.mkbound = true; }
    else if (n == "start") p.start = value_of(x.ctx, k);
    else if (n == "duration") p.duration = value_of(x.ctx, k);
    else if (n == "depth") { p.depth = value_of(x.ctx, k); seen.depth = true; }
    else if (n == "pistondir") p.pistondir = attr_vec3(x.ctx, k, Vec3(1, 0, 0));
    else if (n == "waveheight") { p.waveheight = value_of(x.ctx, k); seen.height = true; }
    else if (n == "waveperiod") { p.waveperiod = value_of(x.ctx, k); seen.period = true; }
    else if (n == "gainstroke") p.gainstroke = value_of(x.ctx, k);
    else return false;
    return true;
}

// `height`, `period`: what the messages add after <waveheight>, <waveperiod>. Normalises
// pistondir.
template <class Piston>
void check_piston_common(CaseXml& x, const Elem* e, Piston& p, const PistonSeen& seen, const std::string& height,
                         const std::string& period) {
    if (!seen.mkbound) fail(x.ctx, e, "missing <mkbound>");
    if (!seen.depth || !(p.depth > 0)) fail(x.ctx, e, "missing or non-positive <depth>");
    if (!seen.height || !(p.waveheight > 0)) fail(x.ctx, e, "missing or non-positive <waveheight>" + height);
    if (!seen.period || !(p.waveperiod > 0)) fail(x.ctx, e, "missing or non-positive <waveperiod>" + period);
    if (p.duration < 0) fail(x.ctx, child(e, "duration"), "duration must not be negative (0: to the end)");
    if (p.pistondir.norm() == 0) fail(x.ctx, child(e, "pistondir"), "pistondir is zero");
    p.pistondir.normalize();
}

// A flap's children that a piston lacks (flapaxis0, flapaxis1, variabledraft); false when
// `k` is none of them.
bool read_flap_hinge(CaseXml& x, const Elem* k, FlapHinge& h, int& axes) {
    const std::string n = k->Name();
    if (n == "flapaxis0") { h.axis0 = req_vec3(x.ctx, k); ++axes; }
    else if (n == "flapaxis1") { h.axis1 = req_vec3(x.ctx, k); ++axes; }
    else if (n == "variabledraft") h.variabledraft = value_of(x.ctx, k);
    else return false;
    return true;
}

// Both hinge points given, apart, below the still water (variabledraft < depth) and, in 2-D,
// the axis along y (a turn about any other axis would leave the plane).
void check_flap_hinge(CaseXml& x, const Elem* e, const FlapHinge& h, int axes, double depth, int dim) {
    if (axes < 2) fail(x.ctx, e, "missing <flapaxis0> or <flapaxis1> (two points of the hinge axis)");
    const Vec3 a = h.axis1 - h.axis0;
    if (a.norm() == 0) fail(x.ctx, child(e, "flapaxis1"), "flapaxis1 is the same point as flapaxis0 (expected a second point of the hinge axis)");
    if (dim == 2 && (a.x() != 0 || a.z() != 0))
        fail(x.ctx, child(e, "flapaxis1"), "a 2-D flap turns about an axis along y (expected flapaxis1 - flapaxis0 = (0, y, 0))");
    if (!(h.variabledraft < depth))
        fail(x.ctx, child(e, "variabledraft"), "variabledraft (the hinge's height above the bed) must be below the depth");
}

// The children a paddle takes: those it shares with its twin, then the piston's direction
// and order (hinge null) or the flap's hinge.
std::vector<std::string> paddle_children(std::vector<std::string> common, const FlapHinge* hinge) {
    const std::vector<std::string> own = hinge ? std::vector<std::string>{"flapaxis0", "flapaxis1", "variabledraft"}
                                               : std::vector<std::string>{"pistondir", "waveorder"};
    common.insert(common.end(), own.begin(), own.end());
    return common;
}

// <piston> and <flap>: regular waves (DualSPHysics' JWavePaddles defaults: start 0, duration
// 0 = to the end, waveorder 1, gainstroke 1, phase 0, ramp 0; variabledraft 0). `hinge`
// null: a piston (pistondir, waveorder); else a flap (its hinge; first order only).
PistonRegular read_regular_paddle(CaseXml& x, const Elem* e, FlapHinge* hinge, int dim) {
    PistonRegular p;
    PistonSeen seen;
    int axes = 0;
    const std::vector<std::string> common = {"mkbound", "start", "duration", "depth", "waveheight", "waveperiod",
                                             "gainstroke", "phase", "ramp", "savemotion"};
    for_children(x.ctx, e, paddle_children(common, hinge),
                 [&](const Elem* k) {
        if (hinge && read_flap_hinge(x, k, *hinge, axes)) return;
        if (read_piston_common(x, k, p, seen)) return;
        const std::string n = k->Name();
        if (n == "waveorder") p.waveorder = attr_int(x.ctx, k, "value", 1);
        else if (n == "phase") p.phase = value_of(x.ctx, k);
        else if (n == "ramp") p.ramp = value_of(x.ctx, k);
    });
    check_piston_common(x, e, p, seen, "", "");
    if (hinge) check_flap_hinge(x, e, *hinge, axes, p.depth, dim);
    if (p.waveorder != 1 && p.waveorder != 2)
        fail(x.ctx, child(e, "waveorder"), "waveorder must be 1 or 2 (got " + std::to_string(p.waveorder) + ")");
    if (p.ramp < 0) fail(x.ctx, child(e, "ramp"), "ramp must not be negative (periods)");
    return p;
}

// <piston_spectrum> and <flap_spectrum>: irregular waves (DualSPHysics' JWavePaddles
// defaults: start 0, duration 0 = to the end, spectrum jonswap, discretization stretched,
// waveorder 1, gainstroke 1, peakcoef 3.3, waves 50, serieini 0 without autofit, ramptime 0;
// variabledraft 0). `hinge` as for read_regular_paddle.
PistonSpectrum read_spectrum_paddle(CaseXml& x, const Elem* e, FlapHinge* hinge, int dim) {
    PistonSpectrum p;
    PistonSeen seen;
    int axes = 0;
    const std::string element = e->Name();
    const std::vector<std::string> common = {"mkbound", "start", "duration", "depth", "spectrum", "discretization",
                                             "waveheight", "waveperiod", "gainstroke", "peakcoef", "waves", "randomseed",
                                             "serieini", "ramptime", "saveserie", "saveseriewaves", "calcserielength",
                                             "savemotion"};
    for_children(x.ctx, e, paddle_children(common, hinge),
                 [&](const Elem* k) {
        if (hinge && read_flap_hinge(x, k, *hinge, axes)) return;
        if (read_piston_common(x, k, p, seen)) return;
        const std::string n = k->Name();
        if (n == "spectrum") {
            p.spectrum = lowered(k, "value");
            if (p.spectrum != "jonswap" && p.spectrum != "pierson-moskowitz")
                fail(x.ctx, k, "unknown spectrum \"" + p.spectrum + "\" (expected jonswap or pierson-moskowitz)");
        } else if (n == "discretization") {
            p.discretization = lowered(k, "value");
            if (p.discretization != "regular" && p.discretization != "random" && p.discretization != "stretched" &&
                p.discretization != "cosstretched")
                fail(x.ctx, k, "unknown discretization \"" + p.discretization + "\" (expected regular, random, stretched or cosstretched)");
        } else if (n == "waveorder") {
            const int order = attr_int(x.ctx, k, "value", 1);
            if (order != 1)
                fail(x.ctx, k, "waveorder " + std::to_string(order) + " is not supported for piston_spectrum (expected 1: Surge makes irregular waves at first order)");
        } else if (n == "peakcoef") p.peakcoef = value_of(x.ctx, k);
        else if (n == "waves") p.waves = attr_int(x.ctx, k, "value", 50);
        else if (n == "randomseed") p.randomseed = attr_int(x.ctx, k, "value", 0);
        else if (n == "serieini") {
            p.serieini = value_of(x.ctx, k);
            p.serieini_autofit = attr_bool(x.ctx, k, "autofit", false);
        } else if (n == "ramptime") p.ramptime = value_of(x.ctx, k);
    });
    check_piston_common(x, e, p, seen, " (the significant height Hs)", " (the peak period Tp)");
    if (hinge) check_flap_hinge(x, e, *hinge, axes, p.depth, dim);
    if (p.waves < 1) fail(x.ctx, child(e, "waves"), "waves (the number of components) must be at least 1");
    if (p.randomseed < 0) fail(x.ctx, child(e, "randomseed"), "randomseed must not be negative");
    if (p.peakcoef < 1) fail(x.ctx, child(e, "peakcoef"), "peakcoef (JONSWAP's gamma) must be at least 1");
    if (p.ramptime < 0) fail(x.ctx, child(e, "ramptime"), "ramptime must not be negative (s)");
    if (p.serieini < 0) fail(x.ctx, child(e, "serieini"), "serieini must not be negative (s)");
    if (p.discretization == "stretched" || p.discretization == "cosstretched")
        x.notes.push_back(element + " mkbound " + std::to_string(p.mkbound) + ": discretization " + p.discretization +
                          " is drawn as random (one frequency at a random place in each of " + std::to_string(p.waves) +
                          " equal bands over [fp/2, 3 fp]; docs/waves.md)");
    return p;
}

// The settings every absorber shares (overlimit, redumax, factorxyz); false when `k` is none
// of them.
template <class Zone>
bool read_damping_common(CaseXml& x, const Elem* k, Zone& z) {
    const std::string n = k->Name();
    if (n == "overlimit") {
        z.overlimit = value_of(x.ctx, k);
        if (z.overlimit < 0) fail(x.ctx, k, "overlimit must not be negative");
    } else if (n == "redumax") {
        z.redumax = value_of(x.ctx, k);
        if (z.redumax < 0) fail(x.ctx, k, "redumax must not be negative");
    } else if (n == "factorxyz") {
        z.factorxyz = attr_vec3(x.ctx, k, Vec3(1, 1, 1));
    } else {
        return false;
    }
    return true;
}

void read_dampingzone(CaseXml& x, const Elem* e, CaseModel& m) {
    DampingZone z;
    z.limitmin = req_vec3(x.ctx, req_child(x.ctx, e, "limitmin"));
    z.limitmax = req_vec3(x.ctx, req_child(x.ctx, e, "limitmax"));
    if ((z.limitmax - z.limitmin).norm() == 0)
        fail(x.ctx, child(e, "limitmax"), "limitmax is the same point as limitmin (expected the end of the zone)");
    for_children(x.ctx, e, {"limitmin", "limitmax", "overlimit", "redumax", "factorxyz", "domain"}, [&](const Elem* k) {
        if (read_damping_common(x, k, z)) return;
        if (std::string(k->Name()) == "domain") {
            z.has_domain = true;
            z.domain_zmin = req_double(x.ctx, k, "zmin");
            z.domain_zmax = req_double(x.ctx, k, "zmax");
            if (z.domain_zmax < z.domain_zmin) fail(x.ctx, k, "domain zmax is below zmin");
            for_children(x.ctx, k, {}, [&](const Elem* q) {
                const std::string qn = q->Name();
                if (qn.rfind("point", 0) != 0) fail(x.ctx, q, "unknown element in <domain> (expected point1, point2, ...)");
                z.domain_xy.push_back(req_double(x.ctx, q, "x"));
                z.domain_xy.push_back(req_double(x.ctx, q, "y"));
            });
            if (z.domain_xy.size() < 6) fail(x.ctx, k, "the domain needs at least 3 points (a polygon in x-y)");
        }
    });
    m.damping.push_back(z);
}

// <directions value="all,-top,..."> as DualSPHysics reads it: words separated by commas or
// spaces, each adding a side or, after '-', taking it away; empty or absent: all six.
void read_box_directions(CaseXml& x, const Elem* k, DampingBox& b) {
    std::string v = lowered(k, "value");
    for (char& c : v) c = (c == ',' || c == '\t') ? ' ' : c;
    if (v.find_first_not_of(' ') == std::string::npos) return;
    bool* side[6] = {&b.left, &b.right, &b.front, &b.back, &b.bottom, &b.top};
    const char* names[6] = {"left", "right", "front", "back", "bottom", "top"};
    for (bool* s : side) *s = false;
    std::istringstream words(v);
    for (std::string w; words >> w;) {
        bool add = true;
        if (w[0] == '+' || w[0] == '-') { add = w[0] == '+'; w.erase(0, 1); }
        bool known = false;
        for (int i = 0; i < 6; ++i)
            if (w == "all" || w == names[i]) { *side[i] = add; known = true; }
        if (!known)
            fail(x.ctx, k, "unknown direction '" + w + "' (expected all, top, bottom, left, right, front or back, "
                           "each optionally after + or -)");
    }
    if (!(b.left || b.right || b.front || b.back || b.bottom || b.top))
        fail(x.ctx, k, "no direction is left active (expected at least one of top, bottom, left, right, front, back)");
}

// <limitmin> / <limitmax> of a dampingbox: <pointini> and <pointend>, pointini <= pointend.
void read_box_corners(CaseXml& x, const Elem* k, Vec3& ini, Vec3& end) {
    for_children(x.ctx, k, {"pointini", "pointend"}, [](const Elem*) {});
    ini = req_vec3(x.ctx, req_child(x.ctx, k, "pointini"));
    end = req_vec3(x.ctx, req_child(x.ctx, k, "pointend"));
    if (!(ini.array() <= end.array()).all())
        fail(x.ctx, child(k, "pointend"), "pointend lies below pointini in x, y or z (expected the box's upper corner)");
}

void read_dampingbox(CaseXml& x, const Elem* e, CaseModel& m) {
    DampingBox b;
    for_children(x.ctx, e, {"directions", "limitmin", "limitmax", "overlimit", "redumax", "factorxyz"}, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "directions") read_box_directions(x, k, b);
        else if (n == "limitmin") read_box_corners(x, k, b.limitmin_ini, b.limitmin_end);
        else if (n == "limitmax") read_box_corners(x, k, b.limitmax_ini, b.limitmax_end);
        else read_damping_common(x, k, b);
    });
    req_child(x.ctx, e, "limitmin");
    const Elem* outer = req_child(x.ctx, e, "limitmax");
    if (!(b.limitmax_ini.array() <= b.limitmin_ini.array()).all() || !(b.limitmin_end.array() <= b.limitmax_end.array()).all())
        fail(x.ctx, outer, "the limitmin box is not inside the limitmax box");
    m.damping_boxes.push_back(b);
}

void read_dampingcylinder(CaseXml& x, const Elem* e, CaseModel& m) {
    DampingCylinder c;
    for_children(x.ctx, e, {"point1", "point2", "limitmin", "limitmax", "overlimit", "redumax", "factorxyz"},
                 [&](const Elem* k) { read_damping_common(x, k, c); });
    c.point1 = req_vec3(x.ctx, req_child(x.ctx, e, "point1"));
    c.point2 = req_vec3(x.ctx, req_child(x.ctx, e, "point2"));
    if ((c.point2 - c.point1).norm() == 0)
        fail(x.ctx, child(e, "point2"), "point2 is the same point as point1 (expected a second point of the axis)");
    c.radius_min = req_double(x.ctx, req_child(x.ctx, e, "limitmin"), "radius");
    c.radius_max = req_double(x.ctx, req_child(x.ctx, e, "limitmax"), "radius");
    if (c.radius_min < 0) fail(x.ctx, child(e, "limitmin"), "radius must not be negative");
    if (c.radius_max < c.radius_min)
        fail(x.ctx, child(e, "limitmax"), "radius is below limitmin's (expected the outer radius of the absorber)");
    m.damping_cylinders.push_back(c);
}
}  // namespace

void read_wavepaddles(CaseXml& x, const Elem* e, CaseModel& m) {
    if (!active(x, e)) return;
    for_children(x.ctx, e, {"piston_solitary", "piston", "piston_spectrum", "flap", "flap_spectrum"}, [&](const Elem* w) {
        if (!active(x, w)) return;
        const std::string n = w->Name();
        if (n == "piston") m.regular_pistons.push_back(read_regular_paddle(x, w, nullptr, m.dim));
        else if (n == "piston_spectrum") m.spectrum_pistons.push_back(read_spectrum_paddle(x, w, nullptr, m.dim));
        else if (n == "flap") {
            FlapRegular f;
            f.wave = read_regular_paddle(x, w, &f.hinge, m.dim);
            m.regular_flaps.push_back(f);
        } else if (n == "flap_spectrum") {
            FlapSpectrum f;
            f.wave = read_spectrum_paddle(x, w, &f.hinge, m.dim);
            m.spectrum_flaps.push_back(f);
        } else read_piston_solitary(x, w, m);
    });
}

void read_damping(CaseXml& x, const Elem* e, CaseModel& m) {
    if (!active(x, e)) return;
    for_children(x.ctx, e, {"dampingzone", "dampingbox", "dampingcylinder"}, [&](const Elem* z) {
        if (!active(x, z)) return;
        const std::string n = z->Name();
        if (n == "dampingzone") read_dampingzone(x, z, m);
        else if (n == "dampingbox") read_dampingbox(x, z, m);
        else read_dampingcylinder(x, z, m);
    });
}

}  // namespace surge::gencase
