#include "surge/core/case_file.hpp"

#include "surge/core/errors.hpp"

namespace surge {

void write_particles(h5::File& f, const std::string& group, const ParticleArrays& p) {
    f.create_group(group);
    f.write(group + "/id", p.id);
    f.write(group + "/pos", p.pos, 3);
    f.write(group + "/vel", p.vel, 3);
    f.write(group + "/rho", p.rho);
    f.write(group + "/mass", p.mass);
    f.write(group + "/type", p.type);
    f.write(group + "/mk", p.mk);
    f.write(group + "/normal", p.normal, 3);
}

ParticleArrays read_particles(const h5::File& f, const std::string& group) {
    ParticleArrays p;
    p.id = f.read<std::uint32_t>(group + "/id");
    p.pos = f.read<double>(group + "/pos", 3);
    p.vel = f.read<float>(group + "/vel", 3);
    p.rho = f.read<float>(group + "/rho");
    p.mass = f.read<float>(group + "/mass");
    p.type = f.read<ParticleType>(group + "/type");
    p.mk = f.read<std::uint16_t>(group + "/mk");
    p.normal = f.read<float>(group + "/normal", 3);
    const std::size_t n = p.id.size();
    if (p.pos.size() != 3 * n || p.vel.size() != 3 * n || p.rho.size() != n ||
        p.mass.size() != n || p.type.size() != n || p.mk.size() != n || p.normal.size() != 3 * n)
        throw RunError(f.path() + ": " + group + ": particle arrays have different lengths");
    for (std::size_t i = 0; i < n; ++i)
        if (static_cast<unsigned>(p.type[i]) > 3)
            throw RunError(f.path() + ": " + group + "/type: invalid particle type " +
                           std::to_string(static_cast<unsigned>(p.type[i])));
    return p;
}

namespace {
// Plain scalar attributes so that h5py users see the numbers without parsing JSON.
void write_scalar_attrs(h5::File& f, const std::string& group, const nlohmann::json& obj) {
    f.create_group(group);
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        if (it->is_number_integer() || it->is_boolean())
            f.set_attr(group, it.key(), static_cast<long long>(it->get<long long>()));
        else if (it->is_number())
            f.set_attr(group, it.key(), it->get<double>());
    }
}
}  // namespace

void write_case_file(const std::string& path, const CaseModel& model) {
    h5::File f = h5::File::create(path);
    f.set_attr("/", "format", std::string("surge-case"));
    f.set_attr("/", "version", static_cast<long long>(kCaseFormatVersion));
    write_particles(f, "/particles", model.particles);
    const nlohmann::json cfg = config_to_json(model);
    f.create_group("/config");
    f.set_attr("/config", "json", cfg.dump());
    write_scalar_attrs(f, "/constants", cfg["constants"]);
    write_scalar_attrs(f, "/parameters", cfg["parameters"]);
    f.save();
}

namespace {
CaseModel read_config(const h5::File& f) {
    const std::string& path = f.path();
    if (!f.has_attr("/", "format") || f.attr_string("/", "format") != "surge-case")
        throw RunError(path + ": not a Surge case file (no format=\"surge-case\" attribute)");
    const long long version = f.attr_int("/", "version");
    if (version != kCaseFormatVersion)
        throw RunError(path + ": case file version " + std::to_string(version) +
                       ", this surge reads version " + std::to_string(kCaseFormatVersion));
    CaseModel model;
    try {
        config_from_json(nlohmann::json::parse(f.attr_string("/config", "json")), model);
    } catch (const nlohmann::json::exception& e) {
        throw RunError(path + ": /config@json is corrupt: " + e.what());
    }
    return model;
}
}  // namespace

CaseModel read_case_config(const std::string& path) { return read_config(h5::File::open_read(path)); }

CaseModel read_case_file(const std::string& path) {
    h5::File f = h5::File::open_read(path);
    CaseModel model = read_config(f);
    model.particles = read_particles(f, "/particles");
    return model;
}

}  // namespace surge
