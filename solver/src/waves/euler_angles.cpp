#include "surge/solver/waves/euler_angles.hpp"

namespace surge::solver {
namespace {
Vec3 unit(char axis) { return axis == 'X' ? Vec3::UnitX() : axis == 'Y' ? Vec3::UnitY() : Vec3::UnitZ(); }
Eigen::Matrix3d turn(char axis, double angle) { return Eigen::AngleAxisd(angle, unit(axis)).toRotationMatrix(); }
}  // namespace

Eigen::Matrix3d euler_rotation(const std::string& axes, bool intrinsic, const Vec3& a) {
    const Eigen::Matrix3d r1 = turn(axes[0], a[0]), r2 = turn(axes[1], a[1]), r3 = turn(axes[2], a[2]);
    return intrinsic ? Eigen::Matrix3d(r1 * r2 * r3) : Eigen::Matrix3d(r3 * r2 * r1);
}

Vec3 euler_angular_velocity(const std::string& axes, bool intrinsic, const Vec3& a, const Vec3& rate) {
    const Vec3 e1 = unit(axes[0]), e2 = unit(axes[1]), e3 = unit(axes[2]);
    if (intrinsic) {
        const Eigen::Matrix3d r1 = turn(axes[0], a[0]), r2 = turn(axes[1], a[1]);
        return rate[0] * e1 + rate[1] * (r1 * e2) + rate[2] * (r1 * r2 * e3);
    }
    const Eigen::Matrix3d r3 = turn(axes[2], a[2]), r2 = turn(axes[1], a[1]);
    return rate[2] * e3 + rate[1] * (r3 * e2) + rate[0] * (r3 * r2 * e1);
}

}  // namespace surge::solver
