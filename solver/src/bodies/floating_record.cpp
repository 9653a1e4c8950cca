// out/floating.csv writer (floating_record.hpp).
#include "surge/solver/bodies/floating_record.hpp"

#include "surge/core/errors.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace surge::solver {

std::string floating_csv_header(int dim) {
    // 2-D: the SPH sums are per metre of width, and so are mass, forces and torques.
    const std::string w = dim == 2 ? "/m" : "";
    const std::string kg = "[kg" + w + "]", n = "[N" + w + "]", nm = "[N*m" + w + "]";
    std::string h = "time [s],mk,mkbound,mass " + kg +
                    ",cx [m],cy [m],cz [m],vx [m/s],vy [m/s],vz [m/s],"
                    "wx [rad/s],wy [rad/s],wz [rad/s],roll [deg],pitch [deg],yaw [deg],qw,qx,qy,qz";
    for (const char* f : {"fluid", "contact"}) {
        for (const char* a : {"x", "y", "z"}) h += std::string(",") + f + "_f" + a + " " + n;
        for (const char* a : {"x", "y", "z"}) h += std::string(",") + f + "_t" + a + " " + nm;
    }
    return h;
}

Vec3 roll_pitch_yaw_deg(const Eigen::Quaterniond& q) {
    const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    constexpr double deg = 180.0 / 3.14159265358979323846;
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    return {roll * deg, pitch * deg, yaw * deg};
}

FloatingLog::FloatingLog(const std::filesystem::path& file, long long keep_bytes, int dim)
    : out_(file, keep_bytes) {
    if (keep_bytes < 0) out_.append(floating_csv_header(dim) + "\n");
}

void FloatingLog::append(double time, const std::vector<FloatingRecord>& bodies) {
    char buf[64];
    auto num = [&](std::ostringstream& os, double v) {
        std::snprintf(buf, sizeof buf, ",%.10g", v);
        os << buf;
    };
    std::string rows;
    for (const FloatingRecord& b : bodies) {
        std::ostringstream os;
        std::snprintf(buf, sizeof buf, "%.10g", time);
        os << buf << "," << b.mk << "," << b.mkbound;
        num(os, b.mass);
        for (const Vec3* v : {&b.center, &b.lin_vel, &b.ang_vel})
            for (int k = 0; k < 3; ++k) num(os, (*v)[k]);
        const Vec3 rpy = roll_pitch_yaw_deg(b.orientation);
        for (int k = 0; k < 3; ++k) num(os, rpy[k]);
        num(os, b.orientation.w());
        num(os, b.orientation.x());
        num(os, b.orientation.y());
        num(os, b.orientation.z());
        for (const Vec3* v : {&b.fluid_force, &b.fluid_torque, &b.contact_force, &b.contact_torque})
            for (int k = 0; k < 3; ++k) num(os, (*v)[k]);
        rows += os.str() + "\n";
    }
    out_.append(rows);
}

}  // namespace surge::solver
