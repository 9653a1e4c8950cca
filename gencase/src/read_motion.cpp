// casedef/motion: objreal groups with their chains of segments, in DualSPHysics units
// (angles in degrees unless anglesunits="radians"; Surge stores angular rates in deg/s and
// deg/s^2 as DualSPHysics does, phases in rad). File motions (mvrectfile and its older
// names mvfile, mvpredef; mvrotfile; mvrotadvfile and mvpathfile, with Euler angles) are
// read here and their rows stored in the case.
#include "case_reader.hpp"
#include "motion_table.hpp"

#include <cctype>
#include <cmath>
#include <map>

namespace surge::gencase {
using namespace xml;

namespace {
constexpr double kPi = 3.14159265358979323846;

bool radians(const CaseXml& x, const Elem* e) {
    const std::string u = attr_str(e, "anglesunits", "degrees");
    if (u != "degrees" && u != "radians") fail(x.ctx, e, "anglesunits must be degrees or radians");
    return u == "radians";
}

// The factor from segment s's anglesunits to degrees.
double to_degrees(const CaseXml& x, const Elem* s) { return radians(x, s) ? 180.0 / kPi : 1.0; }

// <TAG NAME="..."/> of segment s, an angle (or rate) in its anglesunits, in degrees.
double degrees_of(const CaseXml& x, const Elem* s, const Elem* k, const char* name) {
    return req_double(x.ctx, k, name) * to_degrees(x, s);
}

// The rotation axis axisp1 -> axisp2 (right-hand rule).
void read_axis(const CaseXml& x, const Elem* s, MotionSegment& seg) {
    seg.axis_p1 = attr_vec3(x.ctx, req_child(x.ctx, s, "axisp1"));
    seg.axis_p2 = attr_vec3(x.ctx, req_child(x.ctx, s, "axisp2"));
    if ((seg.axis_p2 - seg.axis_p1).norm() == 0) fail(x.ctx, s, "axisp1 and axisp2 coincide");
}

// mvrot*, mvcir*: vel (mvrot, mvcir) or ace and an optional velini (the *ace kinds; without
// it the segment starts at the previous one's angular speed); mvcir* also the ref point.
void read_turn(const CaseXml& x, const Elem* s, MotionSegment& seg) {
    read_axis(x, s, seg);
    const std::string k = seg.kind;
    if (k == "mvcir" || k == "mvcirace") seg.ref = attr_vec3(x.ctx, req_child(x.ctx, s, "ref"));
    if (k == "mvrot" || k == "mvcir") {
        seg.ang_velocity = degrees_of(x, s, req_child(x.ctx, s, "vel"), "ang");
        return;
    }
    seg.ang_acceleration = degrees_of(x, s, req_child(x.ctx, s, "ace"), "ang");
    const Elem* v = child(s, "velini");
    seg.vel_prev = !v;
    if (v) seg.ang_velocity = degrees_of(x, s, v, "ang");
}

// mvrotsinu, mvcirsinu: freq@v (Hz), ampl@v (an angle), phase@v (an angle; without it the
// previous segment's phase goes on).
void read_turn_sinu(const CaseXml& x, const Elem* s, MotionSegment& seg) {
    read_axis(x, s, seg);
    if (seg.kind == "mvcirsinu") seg.ref = attr_vec3(x.ctx, req_child(x.ctx, s, "ref"));
    seg.sinu_freq = req_double(x.ctx, req_child(x.ctx, s, "freq"), "v");
    seg.sinu_ampl = degrees_of(x, s, req_child(x.ctx, s, "ampl"), "v");
    const Elem* ph = child(s, "phase");
    seg.phase_prev = !ph;
    if (ph) seg.sinu_phase = degrees_of(x, s, ph, "v") * kPi / 180.0;
}

// mvrectfile: a component the file does not give does not move (DualSPHysics).
void read_rect_file(const CaseXml& x, const Elem* s, MotionSegment& seg) {
    const FileMotion fm = read_file_motion(x.ctx, s, seg.kind);
    seg.file = attr_str(req_child(x.ctx, s, "file"), "name");
    seg.sample_time = fm.table.time;
    for (const auto& row : fm.table.values) {
        Vec3 p = Vec3::Zero();
        std::size_t k = 0;
        for (int a = 0; a < 3; ++a)
            if (fm.given[a]) p[a] = row[k++];
        seg.sample_pos.push_back(p);
    }
}

// mvrotfile: rows "time angle" (the angle in anglesunits) and the axis.
void read_rot_file(const CaseXml& x, const Elem* s, MotionSegment& seg) {
    read_axis(x, s, seg);
    const FileMotion fm = read_file_motion(x.ctx, s, seg.kind);
    seg.file = attr_str(req_child(x.ctx, s, "file"), "name");
    seg.sample_time = fm.table.time;
    for (const auto& row : fm.table.values) seg.sample_ang.push_back(row[0] * to_degrees(x, s));
}

// mvrotadvfile, mvpathfile: <file> with fieldang1/2/3 (and, for mvpathfile, fieldx/y/z),
// <center> (default the origin), <intrinsic value> (default false), <axes value> (three of
// X, Y, Z, no two in a row the same; default XYZ), mvpathfile's <movecenter value> (default
// true). The angles are stored in degrees.
void read_euler_file(CaseXml& x, const Elem* s, MotionSegment& seg) {
    const bool path = seg.kind == "mvpathfile";
    const FileMotion fm = read_file_motion(x.ctx, s, seg.kind);
    seg.file = attr_str(req_child(x.ctx, s, "file"), "name");
    seg.sample_time = fm.table.time;
    const double deg = to_degrees(x, s);
    for (const auto& row : fm.table.values) {
        std::size_t k = 0;
        if (path) {
            Vec3 p = Vec3::Zero();
            for (int a = 0; a < 3; ++a)
                if (fm.given[a]) p[a] = row[k++];
            seg.sample_pos.push_back(p);
        }
        seg.sample_euler.push_back(Vec3(row[k], row[k + 1], row[k + 2]) * deg);
    }
    if (const Elem* c = child(s, "center")) seg.center = req_vec3(x.ctx, c);
    if (const Elem* i = child(s, "intrinsic")) seg.euler_intrinsic = attr_bool(x.ctx, i, "value", false);
    if (const Elem* a = child(s, "axes")) {
        std::string v = attr_str(a, "value");
        for (char& ch : v) ch = char(std::toupper(static_cast<unsigned char>(ch)));
        const bool ok = v.size() == 3 && v.find_first_not_of("XYZ") == std::string::npos && v[0] != v[1] && v[1] != v[2];
        if (!ok) fail(x.ctx, a, "axes must be three of X, Y, Z with no two in a row the same (XYZ, ZYX, ZYZ, ...), got \"" + v + "\"");
        seg.euler_axes = v;
    }
    seg.movecenter = true;
    if (const Elem* mc = child(s, "movecenter")) seg.movecenter = attr_bool(x.ctx, mc, "value", true);
    for (const Vec3& e : seg.sample_euler)
        for (int k = 0; k < 3; ++k)
            if (seg.euler_axes[std::size_t(k)] != 'Y' && e[k] != 0) {
                if (x.off_plane_turns.empty() || x.off_plane_turns.back() != s) x.off_plane_turns.push_back(s);
            }
}

void no_children(const CaseXml& x, const Elem* s) { for_children(x.ctx, s, {}, [](const Elem*) {}); }

MotionSegment read_segment(CaseXml& x, const Elem* s, int& id, int& next) {
    MotionSegment seg;
    seg.kind = s->Name();
    if (seg.kind == "mvfile" || seg.kind == "mvpredef") seg.kind = "mvrectfile";  // older names
    id = attr_int(x.ctx, s, "id", -1);
    next = attr_int(x.ctx, s, "next", -1);
    seg.duration = attr_double(x.ctx, s, "duration", seg.kind == "mvnull" ? -1 : 0);
    auto vec_of = [&](const char* tag, const Vec3& def = Vec3::Zero()) {
        const Elem* k = child(s, tag);
        return k ? attr_vec3(x.ctx, k, def) : def;
    };
    const std::string& k = seg.kind;
    auto known = [&](std::initializer_list<const char*> tags) { for_children(x.ctx, s, tags, [](const Elem*) {}); };
    if (k == "mvnull" || k == "wait") {
        no_children(x, s);
    } else if (k == "mvrect") {
        known({"vel"});
        seg.velocity = vec_of("vel");
    } else if (k == "mvrectace") {
        // Without velini the segment starts at the previous one's velocity (DualSPHysics).
        known({"velini", "ace"});
        seg.vel_prev = !child(s, "velini");
        seg.velocity = vec_of("velini");
        seg.acceleration = vec_of("ace");
    } else if (k == "mvrot" || k == "mvcir") {
        k == "mvrot" ? known({"vel", "axisp1", "axisp2"}) : known({"vel", "ref", "axisp1", "axisp2"});
        read_turn(x, s, seg);
    } else if (k == "mvrotace" || k == "mvcirace") {
        k == "mvrotace" ? known({"ace", "velini", "axisp1", "axisp2"})
                        : known({"ace", "velini", "ref", "axisp1", "axisp2"});
        read_turn(x, s, seg);
    } else if (k == "mvrectsinu") {
        known({"freq", "ampl", "phase"});
        seg.freq = vec_of("freq");
        seg.ampl = vec_of("ampl");
        seg.phase_prev = !child(s, "phase");
        seg.phase = vec_of("phase");
        // Stored in radians.
        if (!radians(x, s)) seg.phase *= kPi / 180.0;
    } else if (k == "mvrotsinu" || k == "mvcirsinu") {
        k == "mvrotsinu" ? known({"freq", "ampl", "phase", "axisp1", "axisp2"})
                         : known({"freq", "ampl", "phase", "ref", "axisp1", "axisp2"});
        read_turn_sinu(x, s, seg);
    } else if (k == "mvrectfile") {
        known({"file"});
        read_rect_file(x, s, seg);
    } else if (k == "mvrotfile") {
        known({"file", "axisp1", "axisp2"});
        read_rot_file(x, s, seg);
    } else if (k == "mvrotadvfile") {
        known({"file", "center", "intrinsic", "axes"});
        read_euler_file(x, s, seg);
    } else if (k == "mvpathfile") {
        known({"file", "center", "movecenter", "intrinsic", "axes"});
        read_euler_file(x, s, seg);
    } else {
        fail(x.ctx, s, "unsupported motion");
    }
    return seg;
}

// begin@finish (DualSPHysics: the time the motion ends; the object then stays where it is):
// the chain of segments from the first, loops included, is written out in the order it runs
// up to `finish`, the segment running then cut there, and a final mvnull holds the object.
// The segments keep their running values (velprev, phaseprev) as the chain passes them, so
// up to `finish` the motion is the same. A chain that ends before `finish` is left as it is.
constexpr std::size_t kMaxUnrolled = 100000;

void end_motion_at(const CaseXml& x, const Elem* where, MotionGroup& g, double finish) {
    std::vector<MotionSegment> out;
    double t = 0;
    for (int i = g.first; i >= 0;) {
        MotionSegment s = g.segments[std::size_t(i)];
        const bool forever = s.duration <= 0;
        if (forever || t + s.duration >= finish) {
            s.duration = finish - t;
            out.push_back(s);
            MotionSegment hold;
            hold.kind = "mvnull";
            out.push_back(hold);
            for (std::size_t k = 0; k < out.size(); ++k) out[k].next = k + 1 < out.size() ? int(k + 1) : -1;
            g.segments = std::move(out);
            g.first = 0;
            return;
        }
        t += s.duration;
        out.push_back(s);
        if (out.size() > kMaxUnrolled)
            fail(x.ctx, where, "finish is more than " + std::to_string(kMaxUnrolled) +
                                   " motion segments away (expected a finish within the chain's first loops)");
        i = g.segments[std::size_t(i)].next;
    }
    // The chain ends (the object stops) before finish: nothing to cut.
}
}  // namespace

void read_motion(CaseXml& x, const Elem* e, CaseModel& m) {
    for_children(x.ctx, e, {"objreal"}, [&](const Elem* o) {
        MotionGroup g;
        if (!has_attr(o, "ref")) fail(x.ctx, o, "missing attribute ref (the mkbound it moves)");
        g.ref = attr_int(x.ctx, o, "ref", 0);
        g.mkbounds = {g.ref};
        int begin_id = -1;
        double start = 0, finish = -1;   // begin@finish: absolute time the motion ends (< 0: none)
        const Elem* finish_elem = nullptr;
        bool begun = false;
        std::map<int, int> index_of;  // segment id -> index
        std::vector<int> next_ids;
        // mvfile and mvpredef: DualSPHysics' older names of mvrectfile.
        for_children(x.ctx, o,
                     {"begin", "mvnull", "wait", "mvrect", "mvrectace", "mvrot", "mvrotace", "mvcir",
                      "mvcirace", "mvrectsinu", "mvrotsinu", "mvcirsinu", "mvrectfile", "mvfile",
                      "mvpredef", "mvrotfile", "mvrotadvfile", "mvpathfile"},
                     [&](const Elem* s) {
                         if (std::string(s->Name()) == "begin") {
                             // DualSPHysics lets an object begin several times; Surge runs one chain.
                             if (begun)
                                 fail(x.ctx, s, "a second <begin> in one objreal is not supported (expected one "
                                                "begin: Surge runs one chain from one start)");
                             begun = true;
                             begin_id = attr_int(x.ctx, s, "mov", -1);
                             start = attr_double(x.ctx, s, "start", 0);
                             // finish < 0 (DualSPHysics' default -1): no end.
                             finish = attr_double(x.ctx, s, "finish", -1);
                             if (finish >= 0) {
                                 if (!(finish > start))
                                     fail(x.ctx, s, "finish must be later than start (the time the motion ends, s; "
                                                    "a negative finish: none)");
                                 finish_elem = s;
                             }
                             return;
                         }
                         int id = -1, next = -1;
                         MotionSegment seg = read_segment(x, s, id, next);
                         if (id >= 0 && index_of.count(id)) fail(x.ctx, s, "duplicate motion id " + std::to_string(id));
                         if (id >= 0) index_of[id] = static_cast<int>(g.segments.size());
                         next_ids.push_back(next);
                         g.segments.push_back(seg);
                     });
        if (g.segments.empty()) fail(x.ctx, o, "an objreal needs at least one motion");
        // "next" absent means the following segment in the file, as in DualSPHysics.
        for (std::size_t i = 0; i < g.segments.size(); ++i) {
            const int nid = next_ids[i];
            if (nid >= 0) {
                if (!index_of.count(nid)) fail(x.ctx, o, "next=" + std::to_string(nid) + " names no motion id");
                g.segments[i].next = index_of[nid];
            } else {
                g.segments[i].next = i + 1 < g.segments.size() ? static_cast<int>(i + 1) : -1;
            }
        }
        g.first = 0;
        if (begin_id >= 0) {
            if (!index_of.count(begin_id)) fail(x.ctx, o, "begin@mov names no motion id");
            g.first = index_of[begin_id];
        }
        if (start > 0) {  // a leading wait of `start` seconds
            MotionSegment w;
            w.kind = "wait";
            w.duration = start;
            w.next = g.first + 1;
            for (auto& s : g.segments)
                if (s.next >= 0) ++s.next;
            g.segments.insert(g.segments.begin(), w);
            g.first = 0;
        }
        if (finish_elem) end_motion_at(x, finish_elem, g, finish);
        m.motions.push_back(g);
    });
}

}  // namespace surge::gencase
