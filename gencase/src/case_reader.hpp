// Reading the non-geometry parts of a GenCase XML into the CaseModel (constants,
// mkconfig, definition, floatings, properties, motion, execution) and keeping what the
// geometry pass and the final resolution still need.
#pragma once

#include "xml_read.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace surge::gencase {

struct FloatingDecl {
    FloatingBody body;
    const xml::Elem* elem = nullptr;
    bool has_center = false, has_inertia = false, has_massbody = false;
    double massbody = 0;
    double relativeweight = 0;  // > 0: rhopbody = relativeweight * rhop0 (resolved after reading)
    bool from_list = false;     // one of several mks of a list: dropped when it has no particles
    std::string property;
};

// A <property>: what Surge's contact model uses (friction, restitution) and the elastic
// constants DualSPHysics' DEM / Chrono SMC contact would use (read, reported, not used).
struct Material {
    double kfric = -1, sfric = -1, restitution = -1;
    double young = -1, poisson = -1;
};

// One operation of casedef/initials (initials.hpp).
struct InitialOp {
    enum class Kind { Velocity, MoveRandom, Move, Density, DensityGradient, DensityDepth } kind = Kind::Velocity;
    const xml::Elem* elem = nullptr;
    bool fluid = true;                 // mkfluid (true) or mkbound (false)
    std::vector<int> mks;              // empty: every particle of that kind
    Vec3 posmin = Vec3::Constant(-1e300), posmax = Vec3::Constant(1e300);
    // Velocity: v(z) * dir; profile 0 vector, 1 uniform magnitude, 2 linear, 3 parabolic.
    int profile = 0;
    Vec3 vec{0, 0, 0}, dir{1, 0, 0};
    double a = 0, b = 0, c = 0;        // v(z) = a z^2 + b z + c
    // MoveRandom: each coordinate moved by a uniform value in [-d, d].
    unsigned seed = 0;
    Vec3 d{0, 0, 0};
    Vec3 shift{0, 0, 0};               // Move: the displacement, m
    double rho = 0;                    // Density (densityuniform): kg/m^3
    // DensityGradient: rho linear along pos1 -> pos2, rho1 at pos1 and rho2 at pos2.
    Vec3 pos1{0, 0, 0}, pos2{0, 0, 0};
    double rho1 = 0, rho2 = 0;
    // DensityDepth: hydrostatic below posswl (has_swl false: the highest selected particle)
    // for the gravity, rhop0, gamma and b given (has_* false: the case's constants).
    bool has_swl = false, has_gravity = false, has_rhop0 = false, has_gamma = false, has_b = false;
    Vec3 posswl{0, 0, 0}, gravity{0, 0, 0};
    double rhop0 = 0, gamma = 0, b_eos = 0;
    std::size_t applied = 0;           // particles changed (for the note)
};

// One axis of simulationdomain: "default", "default+0.1", "default-10%", or a number.
struct DomainLimit {
    bool is_default = true;
    double value = 0;      // absolute (is_default false) or offset
    bool percent = false;  // offset in % of the particle extent along the axis
};

struct CaseXml {
    std::unique_ptr<tinyxml2::XMLDocument> doc;
    xml::Ctx ctx;
    const xml::Elem* root = nullptr;
    const xml::Elem* mainlist = nullptr;
    const xml::Elem* definition = nullptr;
    int fluidcount = 9, boundcount = 240;
    std::vector<FloatingDecl> floatings;
    std::map<std::string, Material> properties;
    std::map<int, std::string> links;  // mkbound -> property name ("A+B" joined)
    std::map<int, Material> chrono_materials;  // Kfric... given on chrono bodies
    std::map<int, std::string> chrono_names;   // bodyfloating@id by mkbound
    bool has_simdomain = false;
    std::array<DomainLimit, 3> dom_min, dom_max;
    std::vector<std::string> warnings;
    // What Surge made of the case where it is not the plain default: given constants,
    // options it reads but does otherwise (printed as "note:" lines, kept in the summary).
    std::vector<std::string> notes;
    std::vector<InitialOp> initials;
    // execution/parameters Shifting, ShiftCoef, ShiftTFS where given (read_shifting, which
    // the special <shifting> section overrides, refuses or notes them).
    const xml::Elem* shifting_parameter = nullptr;
    const xml::Elem* shiftcoef_parameter = nullptr;
    const xml::Elem* shifttfs_parameter = nullptr;
    // mvrotadvfile / mvpathfile segments whose file turns the body about x or z, checked
    // against the case's dimension once the definition is read (2-D turns about y only).
    std::vector<const xml::Elem*> off_plane_turns;
    std::map<std::size_t, const xml::Elem*> force_targets;   // force gauge index -> its <target>
};

// Parses the file and reads everything except the drawing commands into model.
// dp_override > 0 replaces definition@dp.
CaseXml read_case_xml(const std::string& path, double dp_override, CaseModel& model);

// Reading units (read_casedef.cpp / read_execution.cpp / read_waves.cpp).
void read_constants(CaseXml& x, const xml::Elem* e, CaseModel& m);
void read_floatings(CaseXml& x, const xml::Elem* e, CaseModel& m);
void read_properties(CaseXml& x, const xml::Elem* e);
void read_motion(CaseXml& x, const xml::Elem* e, CaseModel& m);
void read_execution(CaseXml& x, const xml::Elem* e, CaseModel& m);
void read_wavepaddles(CaseXml& x, const xml::Elem* e, CaseModel& m);   // read_waves.cpp
void read_damping(CaseXml& x, const xml::Elem* e, CaseModel& m);
void read_normals(CaseXml& x, const xml::Elem* e);
void read_shifting(CaseXml& x, const xml::Elem* e, CaseModel& m);   // read_shifting.cpp, after the parameters

// "0,2-3" -> {0, 2, 3}: mk lists as DualSPHysics writes them (floating, links). Values at or
// above limit are left out (a range "1-1000" names whatever mks exist); anything else that
// is not a non-negative integer or an increasing range is an error on e.
std::vector<int> parse_mk_list(const CaseXml& x, const xml::Elem* e, const std::string& s, int limit);

// Type of a boundary mkbound value: moving (motion or wavemaker), floating or fixed.
ParticleType bound_type(const CaseModel& m, int mkbound);

}  // namespace surge::gencase
