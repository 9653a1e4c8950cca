#include "surge/post/vtk_export.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/vtk_io.hpp"
#include "surge/post/body_surfaces.hpp"
#include "surge/post/vorticity.hpp"
#include "surge/solver/run/part_output.hpp"

#include <algorithm>
#include <unordered_map>

namespace surge::post {
namespace fs = std::filesystem;

bool ParticleFilter::keep(const Part& p, std::size_t i) const {
    const ParticleType t = p.type[i];
    if (only_type == "fluid" && t != ParticleType::Fluid) return false;
    if (only_type == "floating" && t != ParticleType::Floating) return false;
    if (only_type == "bound" && t != ParticleType::Fixed && t != ParticleType::Moving) return false;
    if (!only_mk.empty() && std::find(only_mk.begin(), only_mk.end(), int(p.mk[i])) == only_mk.end())
        return false;
    if (box) {
        const auto& b = *box;
        for (int k = 0; k < 3; ++k)
            if (p.pos[3 * i + k] < b[k] || p.pos[3 * i + k] > b[k + 3]) return false;
    }
    return true;
}

const std::vector<std::string>& vtk_field_names() {
    static const std::vector<std::string> names{"vel", "press", "rho", "vorticity", "type", "mk", "id"};
    return names;
}

void check_vtk_fields(const std::vector<std::string>& vars) {
    for (const auto& v : vars) {
        const auto& all = vtk_field_names();
        if (std::find(all.begin(), all.end(), v) != all.end()) continue;
        std::string list;
        for (const auto& a : all) list += (list.empty() ? "" : ", ") + a;
        throw InputError("--vars", 0, v, "unknown field (expected some of " + list + ")");
    }
}

namespace {

void check_filter(const ParticleFilter& f) {
    if (!f.only_type.empty() && f.only_type != "fluid" && f.only_type != "bound" && f.only_type != "floating")
        throw InputError("--only-type", 0, f.only_type, "expected fluid, bound or floating");
    if (f.box)
        for (int k = 0; k < 3; ++k)
            if ((*f.box)[k] > (*f.box)[k + 3])
                throw InputError("--box", 0, "", "min greater than max along " + std::string(1, "xyz"[k]) +
                                                     " (expected xmin,ymin,zmin,xmax,ymax,zmax)");
}

bool wants(const std::vector<std::string>& vars, const char* name) {
    return std::find(vars.begin(), vars.end(), name) != vars.end();
}

}  // namespace

VtkExportResult export_vtk(const RunFolder& run, const VtkExportOptions& o) {
    std::vector<std::string> vars = o.vars;
    if (vars.empty()) vars = {"vel", "press", "rho", "type", "mk", "id"};
    check_vtk_fields(vars);
    check_filter(o.filter);
    VtkExportResult res;
    res.outdir = o.outdir.empty() ? run.dir() / "post" / "vtk" : o.outdir;
    std::error_code ec;
    fs::create_directories(res.outdir, ec);
    if (ec) throw RunError(res.outdir.string() + ": cannot create folder: " + ec.message());

    const bool need_particles = wants(vars, "vorticity") || (o.bodies && !run.config().floatings.empty());
    CaseModel model = need_particles ? read_case_file((run.dir() / kCaseFileName).string()) : run.config();
    std::unordered_map<std::uint32_t, float> mass_of_id;
    if (wants(vars, "vorticity"))
        for (std::size_t i = 0; i < model.particles.size(); ++i)
            mass_of_id[model.particles.id[i]] = model.particles.mass[i];
    const std::vector<BodySurface> bodies =
        o.bodies && !model.floatings.empty() ? body_surfaces(model) : std::vector<BodySurface>{};
    res.bodies_written = !bodies.empty();

    solver::PvdSeries parts(res.outdir / "parts.pvd"), body_series(res.outdir / "bodies.pvd");
    for (std::size_t k = 0; k < run.part_files().size(); ++k) {
        const Part p = run.read(k);
        std::vector<float> vor;
        if (wants(vars, "vorticity")) {
            std::vector<float> mass(p.size());
            for (std::size_t i = 0; i < p.size(); ++i) {
                const auto it = mass_of_id.find(p.id[i]);
                if (it == mass_of_id.end())
                    throw RunError(p.file.string() + ": particle id " + std::to_string(p.id[i]) + " is not in case.h5");
                mass[i] = it->second;
            }
            vor = vorticity(p, mass, model.constants.h, model.parameters.kernel);
        }
        std::vector<std::size_t> sel;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (o.filter.keep(p, i)) sel.push_back(i);
        std::vector<double> pts;
        pts.reserve(3 * sel.size());
        for (std::size_t i : sel) pts.insert(pts.end(), {p.pos[3 * i], p.pos[3 * i + 1], p.pos[3 * i + 2]});
        std::vector<VtkField> fields;
        auto vec3 = [&](const char* name, const std::vector<float>& src) {
            VtkField f{name, 3, {}, {}, false};
            for (std::size_t i : sel) f.f.insert(f.f.end(), {src[3 * i], src[3 * i + 1], src[3 * i + 2]});
            fields.push_back(std::move(f));
        };
        auto scalar = [&](const char* name, const std::vector<float>& src) {
            VtkField f{name, 1, {}, {}, false};
            for (std::size_t i : sel) f.f.push_back(src[i]);
            fields.push_back(std::move(f));
        };
        auto integer = [&](const char* name, auto get) {
            VtkField f{name, 1, {}, {}, true};
            for (std::size_t i : sel) f.i.push_back(static_cast<std::int32_t>(get(i)));
            fields.push_back(std::move(f));
        };
        for (const auto& v : vars) {
            if (v == "vel") vec3("Vel", p.vel);
            else if (v == "press") scalar("Press", p.press);
            else if (v == "rho") scalar("Rhop", p.rho);
            else if (v == "vorticity") vec3("Vor", vor);
            else if (v == "type") integer("Type", [&](std::size_t i) { return int(p.type[i]); });
            else if (v == "mk") integer("Mk", [&](std::size_t i) { return int(p.mk[i]); });
            else if (v == "id") integer("Idp", [&](std::size_t i) { return p.id[i]; });
        }
        const std::string stem = solver::part_stem(p.index);
        const fs::path vtu = res.outdir / (stem + ".vtu");
        write_vtu(vtu.string(), pts, fields);   // atomic (core/vtk_io.hpp)
        parts.add(p.time, vtu.filename().string());
        res.counts.push_back(sel.size());
        if (!bodies.empty()) {
            const fs::path vtp = res.outdir / ("bodies_" + stem.substr(5) + ".vtp");
            write_vtp(vtp.string(), bodies_at(bodies, p));
            body_series.add(p.time, vtp.filename().string());
        }
    }
    return res;
}

}  // namespace surge::post
