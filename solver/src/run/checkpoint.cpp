#include "surge/solver/run/checkpoint.hpp"

#include "surge/core/errors.hpp"
#include "surge/core/h5.hpp"

#include <nlohmann/json.hpp>

namespace surge::solver {
namespace fs = std::filesystem;

void write_checkpoint(const fs::path& path, const Simulation& sim, const LoopState& loop) {
    {
        h5::File f = h5::File::create(path.string());
        f.set_attr("/", "format", std::string(kCheckpointFormat));
        f.set_attr("/", "version", static_cast<long long>(kCheckpointFormatVersion));
        f.set_attr("/", "time", sim.time());
        f.set_attr("/", "step", static_cast<long long>(sim.counters().steps));
        f.create_group("/sim");
        sim.save_state(f, "/sim");
        f.create_group("/runloop");
        f.set_attr("/runloop", "next_out_index", static_cast<long long>(loop.next_out_index));
        f.set_attr("/runloop", "next_out_k", loop.next_out_k);
        f.set_attr("/runloop", "tout", loop.tout);
        f.set_attr("/runloop", "excluded_bytes", loop.excluded_bytes);
        f.set_attr("/runloop", "last_part_index", static_cast<long long>(loop.last_part_index));
        f.set_attr("/runloop", "last_part_time", loop.last_part_time);
        f.set_attr("/runloop", "case_config", loop.case_config);
        f.set_attr("/runloop", "wall_seconds_before", loop.wall_seconds_before);
        nlohmann::json logs{{"floating_bytes", loop.floating_bytes}, {"gauges", nlohmann::json::object()}};
        for (const auto& [name, mark] : loop.gauges)
            logs["gauges"][name] = {{"bytes", mark.bytes}, {"next_k", mark.next_k}};
        f.set_attr("/runloop", "logs", logs.dump());
        std::vector<double> times;
        std::vector<std::int32_t> index;
        for (const auto& [t, i] : loop.pvd) {
            times.push_back(t);
            index.push_back(i);
        }
        f.write("/runloop/pvd_time", times);
        f.write("/runloop/pvd_index", index);
        f.save();   // atomic: a failed write keeps the previous checkpoint
    }
}

LoopState read_checkpoint(const fs::path& path, Simulation& sim) {
    if (!fs::exists(path))
        throw RunError(path.string() +
                       ": no checkpoint to restart from (run without --restart to start fresh)");
    h5::File f = h5::File::open_read(path.string());
    if (!f.has_attr("/", "format") || f.attr_string("/", "format") != kCheckpointFormat)
        throw RunError(path.string() + ": not a Surge checkpoint (no format=\"" +
                       std::string(kCheckpointFormat) + "\" attribute)");
    const long long version = f.attr_int("/", "version");
    if (version != kCheckpointFormatVersion)
        throw RunError(path.string() + ": checkpoint version " + std::to_string(version) +
                       ", this surge reads version " + std::to_string(kCheckpointFormatVersion));
    LoopState loop;
    loop.next_out_index = static_cast<int>(f.attr_int("/runloop", "next_out_index"));
    loop.next_out_k = f.attr_int("/runloop", "next_out_k");
    loop.tout = f.attr_double("/runloop", "tout");
    loop.excluded_bytes = f.attr_int("/runloop", "excluded_bytes");
    loop.last_part_index = static_cast<int>(f.attr_int("/runloop", "last_part_index"));
    loop.last_part_time = f.attr_double("/runloop", "last_part_time");
    loop.case_config = f.attr_string("/runloop", "case_config");
    loop.wall_seconds_before = f.attr_double("/runloop", "wall_seconds_before");
    try {
        const auto logs = nlohmann::json::parse(f.attr_string("/runloop", "logs"));
        loop.floating_bytes = logs.at("floating_bytes").get<long long>();
        for (const auto& [name, mark] : logs.at("gauges").items())
            loop.gauges[name] = GaugeMark{mark.at("bytes").get<long long>(), mark.at("next_k").get<long long>()};
    } catch (const nlohmann::json::exception& e) {
        throw RunError(path.string() + ": /runloop@logs is corrupt: " + e.what());
    }
    const auto times = f.read<double>("/runloop/pvd_time");
    const auto index = f.read<std::int32_t>("/runloop/pvd_index");
    if (times.size() != index.size())
        throw RunError(path.string() + ": /runloop/pvd_time and pvd_index differ in length");
    for (std::size_t k = 0; k < times.size(); ++k) loop.pvd.emplace_back(times[k], index[k]);
    const std::string bad = f.first_non_finite("/sim");
    if (!bad.empty())
        throw RunError(path.string() + ": " + bad + " is not a finite number (NaN or infinite): the "
                       "state cannot be continued; run without --restart to start fresh");
    try {
        sim.load_state(f, "/sim");
    } catch (const RunError&) {
        throw;
    } catch (const std::exception& e) {
        throw RunError(path.string() + ": /sim: cannot restore the solver state: " + e.what());
    }
    return loop;
}

}  // namespace surge::solver
