// surge_fuzz: a seeded mutation fuzzer for the targets of fuzz_targets.hpp, for compilers
// without libFuzzer (the default suite runs it for a few seconds per target).
//
//   surge_fuzz TARGET [--seconds S] [--seed N] [--timeout S] [--artifacts DIR]
//
// Each input is a seed (examples/*.xml, or a small file written by the target) changed by
// 1 to 8 random mutations: bit flips, interesting bytes, cut/duplicated/spliced ranges and,
// for text, numbers swapped for nan, inf, 1e308, -1, 0 or a thousand digits, elements
// repeated, quotes and brackets dropped. Each runs in a child process with a memory limit
// and a time limit: a signal (crash, abort) or the time limit (hang) is a finding, whose
// input is saved to the artifacts folder and reported; the run then exits 1.
#include "fuzz_targets.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;
using Bytes = std::string;

namespace {

Bytes slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}
    std::size_t below(std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_) : 0; }

    void mutate(Bytes& b, const std::vector<Bytes>& seeds, bool text) {
        const int n = 1 + static_cast<int>(below(8));
        for (int k = 0; k < n; ++k) one(b, seeds, text);
        if (b.size() > kMaxBytes) b.resize(kMaxBytes);
    }

private:
    static constexpr std::size_t kMaxBytes = 1 << 22;

    void one(Bytes& b, const std::vector<Bytes>& seeds, bool text) {
        static const char* numbers[] = {"nan", "inf", "-inf", "1e308", "-1e308", "1e-308", "-1", "0",
                                        "1e15", "2147483648", "-2147483649", "99999999999",
                                        "0.0000001", "1e9", "0x1p3", ""};
        static const unsigned char bytes[] = {0, 1, 0x7f, 0x80, 0xff, '<', '>', '"', '/', '&', '\n'};
        const std::size_t pick = below(text ? 12 : 7);
        if (b.empty()) {
            b = seeds[below(seeds.size())];
            return;
        }
        const std::size_t at = below(b.size());
        switch (pick) {
            case 0: b[at] = static_cast<char>(b[at] ^ (1 << below(8))); break;
            case 1: b[at] = static_cast<char>(bytes[below(sizeof bytes)]); break;
            case 2: b.erase(at, 1 + below(std::min<std::size_t>(64, b.size() - at))); break;
            case 3: {   // duplicate a range
                const std::size_t len = 1 + below(std::min<std::size_t>(256, b.size() - at));
                b.insert(below(b.size()), b.substr(at, len));
                break;
            }
            case 4: {   // splice a range of another seed
                const Bytes& o = seeds[below(seeds.size())];
                if (o.empty()) break;
                const std::size_t from = below(o.size()), len = 1 + below(std::min<std::size_t>(512, o.size() - from));
                b.replace(at, below(64), o.substr(from, len));
                break;
            }
            case 5: b.resize(below(b.size() + 1)); break;   // truncate
            case 6: {   // a little-endian integer at a random place: sizes, offsets
                const std::uint64_t v = below(2) ? ~std::uint64_t(0) >> below(64) : below(1 << 20);
                for (int k = 0; k < 8 && at + k < b.size(); ++k) b[at + k] = static_cast<char>(v >> (8 * k));
                break;
            }
            case 7: case 8: {   // a number -> an interesting one
                std::size_t s = b.find_first_of("-0123456789.", at);
                if (s == Bytes::npos) break;
                std::size_t e = b.find_first_not_of("-+0123456789.eE", s);
                if (e == Bytes::npos) e = b.size();
                const char* num = numbers[below(sizeof numbers / sizeof *numbers)];
                b.replace(s, e - s, below(20) == 0 ? std::string(1000, '9') : std::string(num));
                break;
            }
            case 9: {   // repeat an element (from a '<' to the next line end)
                const std::size_t s = b.rfind('<', at);
                if (s == Bytes::npos) break;
                std::size_t e = b.find('\n', s);
                if (e == Bytes::npos) e = b.size();
                b.insert(e, "\n" + b.substr(s, e - s));
                break;
            }
            case 10: {   // drop a quote or a bracket
                const std::size_t s = b.find_first_of("\"<>/=", at);
                if (s != Bytes::npos) b.erase(s, 1);
                break;
            }
            default: {   // a long attribute value
                const std::size_t s = b.find('"', at);
                if (s != Bytes::npos) b.insert(s + 1, std::string(1 + below(100000), 'x'));
                break;
            }
        }
    }

    std::mt19937_64 rng_;
};

// 0: fine; otherwise the signal that ended the child (SIGALRM: it hung).
int run_in_child(const surge::fuzz::Target& t, const Bytes& input, unsigned timeout_s) {
    const pid_t pid = fork();
    if (pid < 0) {
        std::perror("fork");
        std::exit(2);
    }
    if (pid == 0) {
        alarm(timeout_s);
        t.run(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) return WTERMSIG(status);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : -WEXITSTATUS(status);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: surge_fuzz TARGET [--seconds S] [--seed N] [--timeout S] [--artifacts DIR]\n  targets:";
        for (const auto& t : surge::fuzz::targets()) std::cerr << " " << t.name;
        std::cerr << "\n";
        return 2;
    }
    const surge::fuzz::Target* target = surge::fuzz::find_target(argv[1]);
    if (!target) {
        std::cerr << "surge_fuzz: unknown target '" << argv[1] << "'\n";
        return 2;
    }
    double seconds = 10;
    std::uint64_t seed = 17;
    unsigned timeout = 20;
    fs::path artifacts = fs::current_path();
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "--seconds") seconds = std::stod(v);
        else if (k == "--seed") seed = std::stoull(v);
        else if (k == "--timeout") timeout = static_cast<unsigned>(std::stoul(v));
        else if (k == "--artifacts") artifacts = v;
        else {
            std::cerr << "surge_fuzz: unknown option " << k << "\n";
            return 2;
        }
    }
    setenv("OMP_NUM_THREADS", "1", 1);
    const fs::path work = fs::temp_directory_path() / ("surge-fuzz-" + std::to_string(getpid()));
    fs::create_directories(work);
    surge::fuzz::set_scratch_dir(work);
    std::vector<Bytes> seeds;
    for (const fs::path& p : target->seed(work)) seeds.push_back(slurp(p));
    // Seeds are written with the full memory; the inputs run with 1 GiB of address space.
    surge::fuzz::limit_memory(std::size_t(1) << 30);
    const bool text = std::string(target->name) == "xml";
    Mutator mut(seed);
    const auto t0 = std::chrono::steady_clock::now();
    std::uint64_t inputs = 0, findings = 0;
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    for (const Bytes& s : seeds) {   // the seeds themselves must pass
        ++inputs;
        if (const int sig = run_in_child(*target, s, timeout)) {
            std::cerr << "surge_fuzz " << target->name << ": a seed fails (" << sig << ")\n";
            return 1;
        }
    }
    while (elapsed() < seconds) {
        Bytes in = seeds[mut.below(seeds.size())];
        mut.mutate(in, seeds, text);
        ++inputs;
        const int sig = run_in_child(*target, in, timeout);
        if (sig == 0) continue;
        ++findings;
        const fs::path out = artifacts / ("surge_fuzz-" + std::string(target->name) + "-" + std::to_string(seed) + "-" +
                                          std::to_string(inputs) + ".bin");
        std::ofstream(out, std::ios::binary) << in;
        std::cerr << "surge_fuzz " << target->name << ": input " << inputs << " "
                  << (sig == SIGALRM ? "hung (over " + std::to_string(timeout) + " s)"
                      : sig > 0      ? std::string("crashed with signal ") + strsignal(sig)
                                     : "exited with status " + std::to_string(-sig))
                  << "; saved as " << out << "\n";
        break;
    }
    fs::remove_all(work);
    std::cout << "surge_fuzz " << target->name << ": " << inputs << " inputs in " << static_cast<int>(elapsed())
              << " s (seed " << seed << "), " << findings << " crashes or hangs\n";
    return findings ? 1 : 0;
}
