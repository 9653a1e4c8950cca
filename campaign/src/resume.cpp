#include "resume.hpp"

#include "surge/core/exit_codes.hpp"
#include "surge/core/staging.hpp"

#include <nlohmann/json.hpp>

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

void note_run_target(const fs::path& dir, const std::string& fingerprint, const RunTarget& t) {
    json j{{"fingerprint", fingerprint}, {"tmax", nullptr}};
    if (t.tmax) j["tmax"] = *t.tmax;
    write_text_atomic(dir / kResume, j.dump() + "\n");
}

std::optional<RunTarget> interrupted_run(const fs::path& dir, const std::string& fingerprint,
                                         const std::string& case_xml) {
    const auto marker = text_of(dir / kResume);
    // The run's folder as `surge gencase` and `surge run` leave it (solver/run/checkpoint.hpp).
    if (!marker || !fs::exists(dir / "case" / "case.h5") || !fs::exists(dir / "case" / "out" / "checkpoint.h5"))
        return std::nullopt;
    if (text_of(dir / "case.xml") != case_xml) return std::nullopt;
    const json j = json::parse(*marker, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || j.value("fingerprint", std::string()) != fingerprint || !j.contains("tmax"))
        return std::nullopt;
    RunTarget t;
    if (j["tmax"].is_number()) t.tmax = j["tmax"].get<double>();
    else if (!j["tmax"].is_null()) return std::nullopt;
    return t;
}

void forget_run(const fs::path& dir) {
    std::error_code ec;
    fs::remove(dir / kResume, ec);
}

bool run_can_go_on(int exit_status) {
    return exit_status > 128 || exit_status == exit_code::kOutput || exit_status == exit_code::kBusy;
}

}  // namespace surge::campaign
