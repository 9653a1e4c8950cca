// `surge post floating` (floating.hpp).
#include "surge/post/floating.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/post/csv_table.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <ostream>

namespace surge::post {

std::string transport_mode(double distance, double max_rotation_deg, double dp) {
    if (max_rotation_deg >= 45) return "rolling/overturned";
    if (distance < 0.5 * dp && max_rotation_deg < 5) return "none";
    return "sliding";
}

std::vector<FloatingSummary> summarize_floating_csv(const std::filesystem::path& csv, double dp,
                                                    double moving_speed,
                                                    const std::map<int, std::string>& names) {
    if (!std::filesystem::exists(csv))
        throw RunError(csv.string() + ": cannot read (run the case first: `surge run CASEDIR`)");
    const CsvTable t = read_csv_table(csv);
    const char* need[] = {"time", "mk", "mkbound", "cx", "cy", "cz", "vx", "vy", "vz", "qw", "qx", "qy", "qz"};
    std::size_t idx[13];
    for (int k = 0; k < 13; ++k) idx[k] = t.column(need[k]);
    struct Acc {
        FloatingSummary s;
        Eigen::Quaterniond q0;
        bool started = false;
    };
    std::map<int, Acc> bodies;
    std::vector<int> order;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        double v[13];
        for (int k = 0; k < 13; ++k) {
            if (!t.rows[r][idx[k]])
                throw InputError(csv.string(), t.lines[r], "column " + t.header[idx[k]], "empty cell");
            v[k] = *t.rows[r][idx[k]];
        }
        const int mk = int(v[1]);
        if (!bodies.count(mk)) order.push_back(mk);
        Acc& a = bodies[mk];
        const Eigen::Quaterniond q(v[9], v[10], v[11], v[12]);
        if (!a.started) {
            a.started = true;
            a.s.mk = mk;
            a.s.mkbound = int(v[2]);
            a.s.t0 = v[0];
            for (int k = 0; k < 3; ++k) a.s.c0[k] = v[3 + k];
            a.q0 = q.normalized();
        }
        a.s.t1 = v[0];
        for (int k = 0; k < 3; ++k) a.s.c1[k] = v[3 + k];
        const double speed = std::sqrt(v[6] * v[6] + v[7] * v[7] + v[8] * v[8]);
        a.s.max_speed = std::max(a.s.max_speed, speed);
        a.s.final_speed = speed;
        const Eigen::Quaterniond dq = a.q0.conjugate() * q.normalized();
        const double ang = 2 * std::acos(std::min(1.0, std::fabs(dq.w()))) * 180 / 3.14159265358979323846;
        a.s.max_rotation_deg = std::max(a.s.max_rotation_deg, ang);
    }
    if (order.empty())
        throw RunError(csv.string() + ": no body rows (expected one row per floating body and "
                       "output; the run wrote none)");
    std::vector<FloatingSummary> out;
    for (int mk : order) {
        FloatingSummary s = bodies[mk].s;
        s.dx = s.c1[0] - s.c0[0];
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += (s.c1[k] - s.c0[k]) * (s.c1[k] - s.c0[k]);
        s.distance = std::sqrt(d2);
        s.mode = transport_mode(s.distance, s.max_rotation_deg, dp);
        s.still_moving = s.final_speed > moving_speed;
        const auto it = names.find(s.mkbound);
        if (it != names.end()) s.name = it->second;
        out.push_back(s);
    }
    return out;
}

std::vector<FloatingSummary> summarize_floating(const std::filesystem::path& casedir, double dp,
                                                double moving_speed) {
    const auto file = casedir / kCaseFileName;
    const CaseModel model = read_case_file(file.string());
    if (model.floatings.empty())
        throw RunError(file.string() + ": the case has no floating bodies (casedef/floatings); "
                       "nothing to summarise");
    if (!(dp > 0)) dp = model.dp;
    std::map<int, std::string> names;
    for (const auto& f : model.floatings) names[f.mkbound] = f.name;
    return summarize_floating_csv(casedir / "out" / "floating.csv", dp, moving_speed, names);
}

std::string body_label(const FloatingSummary& b) {
    const std::string mk = "mkbound " + std::to_string(b.mkbound);
    return b.name.empty() ? mk : b.name + " (" + mk + ")";
}

std::vector<std::string> still_moving_warnings(const std::vector<FloatingSummary>& s,
                                               double moving_speed) {
    std::vector<std::string> out;
    char buf[256];
    for (const FloatingSummary& b : s) {
        if (!b.still_moving) continue;
        std::snprintf(buf, sizeof buf,
                      "%s still moves at the last output (t = %.6g s): %.3g m/s > %.3g m/s; its "
                      "displacement is not final (run longer: surge run CASEDIR --restart --tmax T)",
                      body_label(b).c_str(), b.t1, b.final_speed, moving_speed);
        out.push_back(buf);
    }
    return out;
}

void write_floating_summary(std::ostream& os, const std::vector<FloatingSummary>& s) {
    os << "body,mkbound,mk,t0 [s],t1 [s],x0 [m],y0 [m],z0 [m],x1 [m],y1 [m],z1 [m],dx [m],"
          "displacement [m],max_speed [m/s],max_rotation [deg],final_speed [m/s],mode,still_moving\n";
    char buf[64];
    for (const FloatingSummary& b : s) {
        os << (b.name.empty() ? "mkbound " + std::to_string(b.mkbound) : b.name) << "," << b.mkbound
           << "," << b.mk;
        for (double v : {b.t0, b.t1, b.c0[0], b.c0[1], b.c0[2], b.c1[0], b.c1[1], b.c1[2], b.dx,
                         b.distance, b.max_speed, b.max_rotation_deg, b.final_speed}) {
            std::snprintf(buf, sizeof buf, ",%.8g", v);
            os << buf;
        }
        os << "," << b.mode << "," << (b.still_moving ? "yes" : "no") << "\n";
    }
}

}  // namespace surge::post
