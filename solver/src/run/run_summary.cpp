#include "surge/solver/run/run_summary.hpp"

#include "surge/core/staging.hpp"

#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <ctime>

namespace surge::solver {

std::size_t peak_rss_bytes() {
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    return static_cast<std::size_t>(ru.ru_maxrss) * 1024u;  // Linux reports KiB
}

void RunSummary::derive() {
    if (wall_seconds > 0) {
        particle_steps_per_second =
            static_cast<double>(particles) * static_cast<double>(steps_this_run) / wall_seconds;
        pair_interactions_per_second =
            static_cast<double>(pair_interactions_this_run) / wall_seconds;
    }
    if (particles > 0) {
        memory_per_particle_bytes =
            static_cast<double>(solver_memory_bytes) / static_cast<double>(particles);
        peak_memory_per_particle_bytes =
            static_cast<double>(peak_memory_bytes) / static_cast<double>(particles);
    }
}

std::string RunSummary::to_json() const {
    nlohmann::ordered_json j;
    j["case"] = case_name;
    j["status"] = status;
    j["message"] = message;
    j["restarted"] = restarted;
    j["threads"] = threads;
    j["particles"] = particles;
    j["particles_final"] = particles_final;
    j["fluid_final"] = fluid_final;
    j["steps"] = steps;
    j["steps_this_run"] = steps_this_run;
    j["time_start"] = time_start;
    j["simulated_seconds"] = simulated_seconds;
    j["wall_seconds"] = wall_seconds;
    j["wall_seconds_total"] = wall_seconds_total;
    j["wall_seconds_per_simulated_second"] =
        simulated_seconds > time_start ? wall_seconds / (simulated_seconds - time_start) : 0.0;
    j["particle_steps_per_second"] = particle_steps_per_second;
    j["pair_interactions_per_second"] = pair_interactions_per_second;
    j["pair_interactions_this_run"] = pair_interactions_this_run;
    j["dtmin_steps"] = dtmin_steps;
    j["excluded"] = excluded;
    j["parts_written"] = parts_written;
    j["peak_memory_bytes"] = peak_memory_bytes;
    j["solver_memory_bytes"] = solver_memory_bytes;
    j["memory_per_particle_bytes"] = memory_per_particle_bytes;
    j["peak_memory_per_particle_bytes"] = peak_memory_per_particle_bytes;
    // Wall seconds per phase of the steps and their share of the steps' total: the phases
    // that do not speed up with threads (bench/README.md) bound the many-core speed.
    nlohmann::ordered_json ph, share;
    double sum = 0;
    for (int p = 0; p < int(Phase::Count); ++p) sum += phases.seconds[p];
    for (int p = 0; p < int(Phase::Count); ++p) {
        ph[to_string(Phase(p))] = phases.seconds[p];
        share[to_string(Phase(p))] = sum > 0 ? phases.seconds[p] / sum : 0.0;
    }
    j["phase_seconds"] = ph;
    j["phase_share"] = share;
    j["started_utc"] = started_utc;
    j["finished_utc"] = finished_utc;
    return j.dump(2) + "\n";
}

void RunSummary::write(const std::filesystem::path& path) const {
    write_text_atomic(path, to_json());
}

}  // namespace surge::solver
