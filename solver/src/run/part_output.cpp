#include "surge/solver/run/part_output.hpp"

#include "surge/core/errors.hpp"
#include "surge/core/h5.hpp"
#include "surge/core/vtk_io.hpp"

#include <cstdio>

namespace surge::solver {
namespace fs = std::filesystem;

std::string part_stem(int index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "part_%04d", index);
    return buf;
}

void write_part_h5(const fs::path& path, const Snapshot& s, const PartInfo& info) {
    const std::size_t n = s.size();
    if (s.pos.size() != 3 * n || s.vel.size() != 3 * n || s.rho.size() != n ||
        s.press.size() != n || s.type.size() != n || s.mk.size() != n)
        throw RunError(path.string() + ": snapshot arrays have different lengths (solver bug)");
    {
        h5::File f = h5::File::create(path.string());
        f.set_attr("/", "format", std::string(kPartFormat));
        f.set_attr("/", "version", static_cast<long long>(kPartFormatVersion));
        f.set_attr("/", "time", s.time);
        f.set_attr("/", "step", static_cast<long long>(info.step));
        f.set_attr("/", "index", static_cast<long long>(info.index));
        f.set_attr("/", "dim", static_cast<long long>(info.dim));
        f.set_attr("/", "case", info.case_name);
        f.set_attr("/", "count", static_cast<long long>(n));
        // core's h5 writes no object timestamps, so equal data give equal bytes.
        f.create_group("/particles");
        f.write("/particles/id", s.id);
        f.write("/particles/pos", s.pos, 3);
        f.write("/particles/vel", s.vel, 3);
        f.write("/particles/rho", s.rho);
        f.write("/particles/press", s.press);
        std::vector<std::uint8_t> type(n);
        for (std::size_t i = 0; i < n; ++i) type[i] = static_cast<std::uint8_t>(s.type[i]);
        f.write("/particles/type", type);
        f.write("/particles/mk", s.mk);
        f.save();   // atomic, with its checksum (core/h5.hpp)
    }
}

void write_part_vtu(const fs::path& path, const Snapshot& s) {
    const std::size_t n = s.size();
    std::vector<VtkField> fields;
    fields.push_back({"Vel", 3, s.vel, {}, false});
    fields.push_back({"Rhop", 1, s.rho, {}, false});
    fields.push_back({"Press", 1, s.press, {}, false});
    VtkField idf{"Idp", 1, {}, std::vector<std::int32_t>(n), true};
    VtkField typef{"Type", 1, {}, std::vector<std::int32_t>(n), true};
    VtkField mkf{"Mk", 1, {}, std::vector<std::int32_t>(n), true};
    for (std::size_t i = 0; i < n; ++i) {
        idf.i[i] = static_cast<std::int32_t>(s.id[i]);
        typef.i[i] = static_cast<std::int32_t>(s.type[i]);
        mkf.i[i] = static_cast<std::int32_t>(s.mk[i]);
    }
    fields.push_back(std::move(idf));
    fields.push_back(std::move(typef));
    fields.push_back(std::move(mkf));
    write_vtu(path.string(), s.pos, fields);   // atomic (core/vtk_io.hpp)
}

void PvdSeries::add(double time, const std::string& file) {
    entries_.emplace_back(time, file);
    rewrite();
}

void PvdSeries::rewrite() const { write_pvd(path_.string(), entries_); }  // atomic in core

}  // namespace surge::solver
