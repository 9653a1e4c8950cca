#include "resume.hpp"

#include "surge/core/exit_codes.hpp"
#include "surge/core/staging.hpp"

#include <nlohmann/json.hpp>

#include <csignal>
#include <fstream>
#include <sstream>

namespace surge::campaign {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::optional<std::string> text_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

void note_run(const fs::path& dir, const NotedRun& run) {
    json j{{"fingerprint", run.fingerprint}, {"settle_tmax", nullptr}, {"tmax", nullptr}};
    if (run.settle_tmax) j["settle_tmax"] = *run.settle_tmax;
    if (run.target.tmax) j["tmax"] = *run.target.tmax;
    write_text_atomic(dir / kResume, j.dump() + "\n");
}

std::optional<NotedRun> noted_run(const fs::path& dir) {
    const auto text = text_of(dir / kResume);
    if (!text) return std::nullopt;
    const json j = json::parse(*text, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("fingerprint") || !j["fingerprint"].is_string() || !j.contains("tmax"))
        return std::nullopt;
    NotedRun n;
    n.fingerprint = j["fingerprint"].get<std::string>();
    if (j["tmax"].is_number()) n.target.tmax = j["tmax"].get<double>();
    else if (!j["tmax"].is_null()) return std::nullopt;
    if (j.contains("settle_tmax") && j["settle_tmax"].is_number()) n.settle_tmax = j["settle_tmax"].get<double>();
    return n;
}

std::optional<RunTarget> interrupted_run(const fs::path& dir, const NotedRun& first, const std::string& case_xml) {
    const auto noted = noted_run(dir);
    if (!noted || noted->fingerprint != first.fingerprint) return std::nullopt;
    // The first run does not depend on settle_tmax; a later one was going where it took it.
    if (noted->target.tmax != first.target.tmax && noted->settle_tmax != first.settle_tmax) return std::nullopt;
    // The run's folder as `surge gencase` and `surge run` leave it (solver/run/checkpoint.hpp).
    if (!fs::exists(dir / "case" / "case.h5") || !fs::exists(dir / "case" / "out" / "checkpoint.h5"))
        return std::nullopt;
    if (text_of(dir / "case.xml") != case_xml) return std::nullopt;
    return noted->target;
}

void forget_run(const fs::path& dir) {
    std::error_code ec;
    fs::remove(dir / kResume, ec);
}

bool run_can_go_on(int exit_status) {
    if (exit_status == exit_code::kOutput || exit_status == exit_code::kBusy) return true;
    for (int sig : {SIGHUP, SIGINT, SIGKILL, SIGTERM, SIGXCPU})
        if (exit_status == 128 + sig) return true;
    return false;
}

}  // namespace surge::campaign
