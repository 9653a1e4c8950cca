#include "surge/post/parts.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/h5.hpp"

#include <algorithm>
#include <regex>

namespace surge::post {
namespace fs = std::filesystem;

RunFolder::RunFolder(const fs::path& casedir) : dir_(casedir) {
    if (!fs::is_directory(casedir))
        throw RunError(casedir.string() + ": no such case folder");
    const fs::path casefile = casedir / kCaseFileName;
    if (!fs::exists(casefile))
        throw RunError(casedir.string() + ": not a case folder (no " + kCaseFileName +
                       "; make one with `surge gencase`)");
    config_ = read_case_config(casefile.string());
    const fs::path out = casedir / "out";
    const std::regex name(R"(part_(\d{4,})\.h5)");
    if (fs::is_directory(out)) {
        std::vector<std::pair<int, fs::path>> found;
        for (const auto& e : fs::directory_iterator(out)) {
            std::smatch m;
            const std::string fn = e.path().filename().string();
            // Numbers beyond an int are no names `surge run` writes (part_%04d): a stray
            // file, left out like any other that is not a part file.
            long long index = -1;
            if (std::regex_match(fn, m, name) && m[1].length() <= 9) index = std::stoll(m[1]);
            if (index >= 0) found.emplace_back(static_cast<int>(index), e.path());
        }
        std::sort(found.begin(), found.end());
        for (auto& f : found) parts_.push_back(f.second);
    }
    if (parts_.empty())
        throw RunError(out.string() + ": no part files (part_NNNN.h5); run `surge run " +
                       casedir.string() + "` first");
}

Part RunFolder::read(std::size_t k) const { return read_part_file(parts_.at(k)); }

Part read_part_file(const fs::path& file) {
    h5::File f = h5::File::open_read(file.string());
    if (!f.has_attr("/", "format") || f.attr_string("/", "format") != "surge-part")
        throw RunError(file.string() + ": not a Surge part file");
    Part p;
    p.file = file;
    p.index = static_cast<int>(f.attr_int("/", "index"));
    p.time = f.attr_double("/", "time");
    p.dim = static_cast<int>(f.attr_int("/", "dim"));
    p.id = f.read<std::uint32_t>("/particles/id");
    p.pos = f.read<double>("/particles/pos", 3);
    p.vel = f.read<float>("/particles/vel", 3);
    p.rho = f.read<float>("/particles/rho");
    p.press = f.read<float>("/particles/press");
    const auto type = f.read<std::uint8_t>("/particles/type");
    p.mk = f.read<std::uint16_t>("/particles/mk");
    const std::size_t n = p.id.size();
    if (p.pos.size() != 3 * n || p.vel.size() != 3 * n || p.rho.size() != n ||
        p.press.size() != n || type.size() != n || p.mk.size() != n)
        throw RunError(file.string() + ": particle arrays have different lengths (corrupt)");
    p.type.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (type[i] > 3) throw RunError(file.string() + ": invalid particle type (corrupt)");
        p.type[i] = static_cast<ParticleType>(type[i]);
    }
    return p;
}

FluidOnly fluid_of(const Part& p) {
    FluidOnly f;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] != ParticleType::Fluid) continue;
        f.pos.insert(f.pos.end(), {p.pos[3 * i], p.pos[3 * i + 1], p.pos[3 * i + 2]});
        f.vel.insert(f.vel.end(), {p.vel[3 * i], p.vel[3 * i + 1], p.vel[3 * i + 2]});
        f.rho.push_back(p.rho[i]);
        f.press.push_back(p.press[i]);
    }
    return f;
}

}  // namespace surge::post
