// Solver throughput on a case built in code (no gencase needed).
//
//   surge_bench [dambreak|tank|tank3d] [--dp DP] [--tmax T] [--threads N] [--steps S]
//
// dambreak (default): the benchmark of issue 3 / bench/README.md, column 1 m x 2 m in a
// 4 m x 3 m tank, dp 0.005 (80,000 fluid particles), Wendland, symplectic, artificial
// viscosity 0.01, DensityDT 3 (0.1), DBC, coefh 1.2, cflnumber 0.2, coefsound 20.
// Prints particles, steps, wall time, particle-steps/s, steps per simulated second and
// bytes per particle.
#include "surge/solver/simulation.hpp"
#include "test_cases.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
    std::string which = "dambreak";
    double dp = 0.005, tmax = 0.05;
    long max_steps = -1;
    int threads = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() { return i + 1 < argc ? argv[++i] : (char*)"0"; };
        if (a == "--dp") dp = std::atof(next());
        else if (a == "--tmax") tmax = std::atof(next());
        else if (a == "--threads") threads = std::atoi(next());
        else if (a == "--steps") max_steps = std::atol(next());
        else which = a;
    }
    if (threads > 0) omp_set_num_threads(threads);
    surge::CaseModel m;
    if (which == "dambreak") m = surge::test::dam_break_2d(1.0, 4.0, 3.0, dp);
    else if (which == "tank") m = surge::test::still_tank_2d(1.0, 1.0, dp, 2);
    else if (which == "tank3d") m = surge::test::still_tank_3d(0.3, 0.3, dp, 2);
    else {
        std::fprintf(stderr, "unknown case %s\n", which.c_str());
        return 2;
    }
    auto sim = surge::solver::Simulation::create(m);
    std::printf("case %s: %zu particles (%zu fluid), %d threads\n", which.c_str(),
                sim->particle_count(), sim->fluid_count(), omp_get_max_threads());
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t psteps = 0;
    while (sim->time() < tmax && (max_steps < 0 || long(sim->counters().steps) < max_steps)) {
        psteps += sim->particle_count();
        sim->advance();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& c = sim->counters();
    std::printf("steps %llu  simulated %.5f s  wall %.2f s  dtmin-steps %llu  excluded %llu\n",
                (unsigned long long)c.steps, sim->time(), wall,
                (unsigned long long)c.dtmin_steps, (unsigned long long)c.excluded);
    std::printf("particle-steps/s %.4g  pairs/s %.4g  steps per simulated s %.0f  "
                "wall s per simulated s %.0f  bytes/particle %.0f\n",
                double(psteps) / wall, double(c.pair_interactions) / wall,
                double(c.steps) / sim->time(), wall / sim->time(),
                double(sim->memory_bytes()) / double(sim->particle_count()));
    std::printf("phases (wall s):");
    for (int p = 0; p < int(surge::solver::Phase::Count); ++p)
        std::printf(" %s %.3f", surge::solver::to_string(surge::solver::Phase(p)), c.phases.seconds[p]);
    std::printf("\n");
    return 0;
}
