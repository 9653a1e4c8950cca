// One floating body's state at an output time (out/floating.csv, `surge post floating`).
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/core/staging.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace surge::solver {

// One body's state for output (floating.csv) and post-processing.
struct FloatingRecord {
    int mk = 0;                  // absolute mk of its particles
    int mkbound = 0;
    double mass = 0;
    Vec3 center{0, 0, 0};
    Vec3 lin_vel{0, 0, 0};
    Vec3 ang_vel{0, 0, 0};       // rad/s
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Vec3 fluid_force{0, 0, 0};   // from the SPH particles, N (per metre of width in 2-D)
    Vec3 fluid_torque{0, 0, 0};  // about the centre, N m
    Vec3 contact_force{0, 0, 0}; // from ODE contacts (bed, walls, other bodies)
    Vec3 contact_torque{0, 0, 0};
};

// Roll, pitch, yaw in degrees of a rotation R = Rz(yaw) Ry(pitch) Rx(roll) (aerospace
// Tait-Bryan, z-y-x), pitch in [-90, 90].
Vec3 roll_pitch_yaw_deg(const Eigen::Quaterniond& q);

// out/floating.csv: one row per body per output time. Columns (SI units):
//   time, mk, mkbound, mass, cx cy cz (centre), vx vy vz, wx wy wz (rad/s),
//   roll pitch yaw (deg), qw qx qy qz, fluid_fx.. fluid_tz (SPH force/torque about the
//   centre), contact_fx.. contact_tz (ODE contacts: bed, walls, other bodies).
// In 2-D cases forces and masses are per metre of width (the SPH sums are), and the
// header says so: mass [kg/m], fluid_fx [N/m], fluid_tx [N*m/m].
class FloatingLog {
public:
    // Fresh (keep_bytes < 0): writes the header. Restart: cuts the file back to the length
    // the checkpoint recorded (the rows written up to it, exactly) and goes on from there;
    // the rows after it are written again by the rerun.
    FloatingLog(const std::filesystem::path& file, long long keep_bytes, int dim = 3);
    // One row per body, all of them or none (a failed write is cut back).
    void append(double time, const std::vector<FloatingRecord>& bodies);
    long long bytes() const { return out_.bytes(); }
    void sync() { out_.sync(); }

private:
    AppendFile out_;
};

// The header line (no newline) for a case of dimension dim.
std::string floating_csv_header(int dim);

}  // namespace surge::solver
