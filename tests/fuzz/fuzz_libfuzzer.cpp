// libFuzzer entry for one target of fuzz_targets.hpp (built when SURGE_FUZZ=ON with clang;
// the target is chosen at build time with SURGE_FUZZ_TARGET). Run as
//   surge_libfuzz_xml CORPUS_DIR -max_total_time=600
// with CORPUS_DIR first filled by `surge_libfuzz_xml -seed_corpus=DIR` (see docs).
#include "fuzz_targets.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace {
const surge::fuzz::Target* g_target = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    g_target = surge::fuzz::find_target(SURGE_FUZZ_TARGET);
    // -seed_corpus=DIR: write the target's seeds into DIR and stop.
    for (int i = 1; i < *argc; ++i)
        if (std::strncmp((*argv)[i], "-seed_corpus=", 13) == 0) {
            const auto seeds = g_target->seed((*argv)[i] + 13);
            std::cout << seeds.size() << " seeds written to " << ((*argv)[i] + 13) << "\n";
            std::exit(0);
        }
    setenv("OMP_NUM_THREADS", "1", 1);
    surge::fuzz::limit_memory(std::size_t(3) << 30);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    g_target->run(data, size);
    return 0;
}
