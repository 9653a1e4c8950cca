// One campaign case (docs/campaign.md "What a case does").
#include "surge/campaign/case_runner.hpp"

#include "surge/campaign/case_xml.hpp"
#include "surge/campaign/subprocess.hpp"
#include "surge/core/clock.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/exit_codes.hpp"
#include "surge/core/staging.hpp"
#include "resume.hpp"
#include "xml_util.hpp"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace surge::campaign {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw RunError(p.string() + ": cannot read");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

json read_json(const fs::path& p) {
    try {
        return json::parse(read_text(p));
    } catch (const json::exception& e) {
        throw RunError(p.string() + ": not valid JSON (" + e.what() + ")");
    }
}

double json_number(const json& j, const char* key, const fs::path& p) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number())
        throw RunError(p.string() + ": no number \"" + std::string(key) + "\"");
    return j[key].get<double>();
}

// FNV-1a, 64 bit: stable across builds (std::hash is not promised to be).
std::string fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void xml_load_for_case(tinyxml2::XMLDocument& doc, const fs::path& file) {
    if (!fs::exists(file)) throw RunError(file.string() + " is missing (made by the scale's breaking case)");
    xml::load(doc, file.string());
}

fs::path case_dir(const fs::path& outdir, const CaseSpec& c) { return outdir / c.id; }
fs::path base_xml(const fs::path& outdir, const CaseSpec& c) { return outdir / scale_folder(c.scale) / "base.xml"; }
fs::path breaking_dir(const fs::path& outdir, const CaseSpec& c) { return outdir / scale_folder(c.scale) / "breaking"; }

// The case a width twin copies (plan.hpp).
CaseSpec original_of(const Study& s, const CaseSpec& c) {
    CaseSpec o = c;
    o.boulder_index = s.boulders[c.boulder_index].width_twin_of;
    o.id = c.twin_of;
    o.twin_of.clear();
    return o;
}

CaseSpec breaking_of(const CaseSpec& c) {
    CaseSpec b = c;
    b.kind = CaseSpec::Kind::Breaking;
    b.boulder_index = b.position_index = -1;
    b.id = scale_folder(c.scale) + "/breaking";
    return b;
}

// The tool steps of a case, shared by run_case and describe_case.
std::vector<std::string> gencase_args(const Study& s, const CaseSpec& c, const fs::path& dir) {
    std::vector<std::string> a{"gencase", (dir / "case.xml").string(), (dir / "case").string()};
    if (s.dp > 0) {
        a.push_back("--dp");
        a.push_back(format_number(s.dp * c.scale));
    }
    return a;
}

// The tmax a case's first run is given (none: the case's own TimeMax).
std::optional<double> first_run_tmax(const Study& s, const CaseSpec& c) {
    const double t = case_tmax(s, c);
    return t > 0 ? std::optional<double>(t) : std::nullopt;
}

// `surge run` of the case to tmax (none: the case's TimeMax), afresh or on from its checkpoint.
std::vector<std::string> run_args(const fs::path& dir, int threads, const std::optional<double>& tmax, bool restart) {
    std::vector<std::string> a{"run", (dir / "case").string(), "--threads", std::to_string(threads), "--no-vtk"};
    if (restart) a.push_back("--restart");
    if (tmax) a.insert(a.end(), {"--tmax", format_number(*tmax)});
    return a;
}

std::vector<std::string> post_args(const CaseSpec& c, const fs::path& dir) {
    if (c.kind == CaseSpec::Kind::Breaking)
        return {"post", "breaking", (dir / "case").string(), "-o", (dir / "breaking.json").string()};
    return {"post", "floating", (dir / "case").string(), "-o", (dir / "floating_summary.csv").string()};
}

std::vector<std::string> scale_args(const Study& s, const CaseSpec& c, const fs::path& outdir) {
    return {"scale", s.basecase.string(), format_number(c.scale), "-o", base_xml(outdir, c).string()};
}

// A tool step that exited with a status other than 0.
struct StepFailed : RunError {
    StepFailed(const std::string& what, int s) : RunError(what), status(s) {}
    int status;
};

void step(const std::vector<std::string>& args) {
    const fs::path exe = tool_exe();
    std::cout << "campaign: $ " << command_line(exe, args) << std::endl;
    const int rc = run_and_wait(exe, args);
    if (rc != 0)
        throw StepFailed("surge " + args[0] + (args[0] == "post" ? " " + args[1] : std::string()) +
                             " exited with status " + std::to_string(rc),
                         rc);
}

// RESUME for a run of the case to tmax.
NotedRun run_note(const Study& s, const CaseSpec& c, std::optional<double> tmax) {
    return NotedRun{case_fingerprint(s, c), s.settle_tmax, RunTarget{tmax}};
}

// case.xml written, gencase, run to the case's time; or, when the case's last run was
// interrupted, that run continued from its checkpoint to where it was going (resume.hpp).
void make_and_run(const Study& s, const CaseSpec& c, const fs::path& dir, const tinyxml2::XMLDocument& doc, int threads) {
    tinyxml2::XMLPrinter printer;  // what XMLDocument::SaveFile writes
    doc.Print(&printer);
    const std::string xml(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
    const NotedRun first = run_note(s, c, first_run_tmax(s, c));
    if (const auto target = interrupted_run(dir, first, xml)) {
        std::cout << "campaign: its last run was interrupted: on from " << (dir / "case" / "out" / "checkpoint.h5").string()
                  << std::endl;
        step(run_args(dir, threads, target->tmax, true));
        return;
    }
    forget_run(dir);
    write_text_atomic(dir / "case.xml", xml);
    step(gencase_args(s, c, dir));
    note_run(dir, first);
    step(run_args(dir, threads, first.target.tmax, false));
}

// The run must have ended "finished" (an interrupted or blown-up run is no result).
json finished_run(const fs::path& casedir) {
    const fs::path p = casedir / "out" / "run_summary.json";
    if (!fs::exists(p)) throw RunError(p.string() + " is missing (the run did not end)");
    json j = read_json(p);
    const std::string status = j.value("status", std::string());
    if (status != "finished")
        throw RunError(p.string() + ": status \"" + status + "\", not \"finished\" (" + j.value("message", std::string()) + ")");
    return j;
}

// A breaking case's breaking.json, its xb checked.
json breaking_json(const fs::path& dir) {
    const fs::path p = dir / "breaking.json";
    if (!fs::exists(p)) throw RunError(p.string() + " is missing");
    json j = read_json(p);
    const double xb = json_number(j, "xb", p);
    if (!(xb > 0)) throw RunError(p.string() + ": xb = " + format_number(xb) + " m is not a breaking position");
    return j;
}

double breaking_xb(const fs::path& dir) { return breaking_json(dir)["xb"].get<double>(); }

}  // namespace

// The one body of floating_summary.csv (surge post floating).
FloatingRow read_floating_row(const fs::path& p) {
    std::ifstream in(p);
    if (!in) throw RunError(p.string() + ": cannot read");
    std::string header, line, extra;
    std::getline(in, header);
    if (!std::getline(in, line) || line.empty()) throw RunError(p.string() + ": no body (expected one row)");
    if (std::getline(in, extra) && !extra.empty()) throw RunError(p.string() + ": more than one body (expected one row)");
    auto split = [](const std::string& s) {
        std::vector<std::string> v;
        std::stringstream ss(s);
        std::string cell;
        while (std::getline(ss, cell, ',')) v.push_back(cell);
        return v;
    };
    const auto names = split(header), cells = split(line);
    if (cells.size() != names.size()) throw RunError(p.string() + ": the body's row and the header differ in length");
    auto cell = [&](const char* name) -> const std::string& {
        for (std::size_t k = 0; k < names.size(); ++k)
            if (names[k] == name) return cells[k];
        throw RunError(p.string() + ": no column '" + std::string(name) + "'");
    };
    auto number = [&](const char* name) {
        const std::string& v = cell(name);
        try {
            return std::stod(v);
        } catch (const std::exception&) {
            throw RunError(p.string() + ": " + name + " \"" + v + "\" is not a number");
        }
    };
    FloatingRow r;
    r.dx = number("dx [m]");
    r.final_speed = number("final_speed [m/s]");
    r.mode = cell("mode");
    const std::string& moving = cell("still_moving");
    if (moving != "yes" && moving != "no") throw RunError(p.string() + ": still_moving \"" + moving + "\" is not yes or no");
    r.still_moving = moving == "yes";
    return r;
}

namespace {

double position_xb0(const Study& s, const CaseSpec& c, double xb) {
    const double v = s.positions[c.position_index];
    return s.use_offsets ? xb + v * c.scale : v * xb;
}

// The breaking case whose X_b places the boulder: its own scale's, or with place="similar"
// scale 1's (the X_b then used is S times that one).
bool placed_from_scale1(const Study& s, const CaseSpec& c) { return s.place_similar && c.scale != 1; }
CaseSpec placing_breaking(const Study& s, const CaseSpec& c) {
    CaseSpec b = breaking_of(c);
    if (placed_from_scale1(s, c)) {
        b.scale = 1;
        b.scale_index = static_cast<int>(std::find(s.scales.begin(), s.scales.end(), 1.0) - s.scales.begin());
        b.id = scale_folder(1) + "/breaking";
    }
    return b;
}
double placing_xb(const Study& s, const fs::path& outdir, const CaseSpec& c) {
    return breaking_xb(case_dir(outdir, placing_breaking(s, c))) * (placed_from_scale1(s, c) ? c.scale : 1.0);
}

void run_breaking(const Study& s, const fs::path& outdir, const CaseSpec& c, int threads) {
    const fs::path dir = case_dir(outdir, c), base = base_xml(outdir, c);
    if (c.scale == 1) {
        std::cout << "campaign: copy " << s.basecase.string() << " to " << base.string() << std::endl;
        fs::copy_file(s.basecase, base, fs::copy_options::overwrite_existing);
    } else {
        step(scale_args(s, c, outdir));
    }
    fs::path breaking_base = base;  // the base case less its bodies, or <breaking basecase>
    if (!s.breaking_basecase.empty()) {
        breaking_base = outdir / scale_folder(c.scale) / "breaking_base.xml";
        if (c.scale == 1) fs::copy_file(s.breaking_basecase, breaking_base, fs::copy_options::overwrite_existing);
        else step({"scale", s.breaking_basecase.string(), format_number(c.scale), "-o", breaking_base.string()});
    }
    tinyxml2::XMLDocument doc;
    xml_load_for_case(doc, breaking_base);
    const auto removed = strip_floating_bodies(doc, breaking_base.string());
    std::cout << "campaign: " << removed.size() << " floating bodies removed for the breaking-point case" << std::endl;
    make_and_run(s, c, dir, doc, threads);
    finished_run(dir / "case");
    step(post_args(c, dir));
    std::cout << "campaign: X_b = " << format_number(breaking_xb(dir)) << " m" << std::endl;
}

void run_boulder(const Study& s, const fs::path& outdir, const CaseSpec& c, int threads) {
    const fs::path dir = case_dir(outdir, c), base = base_xml(outdir, c);
    std::string why;
    if (!case_done(s, outdir, breaking_of(c), &why))
        throw RunError("its breaking case " + breaking_of(c).id + " is not done (" + why + ")");
    if (placed_from_scale1(s, c) && !case_done(s, outdir, placing_breaking(s, c), &why))
        throw RunError("the breaking case that places it, " + placing_breaking(s, c).id + ", is not done (" + why + ")");
    const double xb = breaking_xb(breaking_dir(outdir, c));
    const double xb0 = position_xb0(s, c, placing_xb(s, outdir, c));

    tinyxml2::XMLDocument doc;
    xml_load_for_case(doc, base);
    const auto free_mk = strip_floating_bodies(doc, base.string());
    Placement p;
    p.boulder = s.boulders[c.boulder_index];
    p.scale = c.scale;
    p.xb0 = xb0;
    p.toex = s.toex * c.scale;
    p.toez = s.toez * c.scale;
    p.gradient = s.gradient;
    p.dim = s.basecase_dim;
    p.ymid = s.ymid * c.scale;
    p.dp = s.dp > 0 ? s.dp * c.scale : case_dp(doc, base.string());
    const int mk = add_boulder(doc, base.string(), p, free_mk);
    if (placed_from_scale1(s, c))
        std::cout << "campaign: placed at " << format_number(c.scale) << " times its scale-1 position (place=\"similar\")"
                  << std::endl;
    std::cout << "campaign: X_b = " << format_number(xb) << " m, X_B0 = " << format_number(xb0) << " m, boulder "
              << p.boulder.name << " as mkbound " << mk << ", mass " << format_number(boulder_pose(p).mass)
              << (p.dim == 2 ? " kg/m" : " kg") << std::endl;
    make_and_run(s, c, dir, doc, threads);
    json summary = finished_run(dir / "case");
    step(post_args(c, dir));
    FloatingRow row = read_floating_row(dir / "floating_summary.csv");
    // A boulder still moving has no final displacement yet: run on from the checkpoint
    // (bit-identical to one longer run), 1 s x sqrt(S) at a time, up to settle_tmax (to the
    // 10 digits --tmax is written with).
    const double settle = s.settle_tmax > 0 ? s.settle_tmax * std::sqrt(c.scale) : -1;
    for (double t = summary.value("simulated_seconds", 0.0); row.still_moving && t < settle * (1 - 1e-9);) {
        t = std::min(settle, t + std::sqrt(c.scale));
        std::cout << "campaign: the boulder still moves (" << format_number(row.final_speed) << " m/s): on to t = "
                  << format_number(t) << " s" << std::endl;
        note_run(dir, run_note(s, c, t));
        step(run_args(dir, threads, t, true));
        summary = finished_run(dir / "case");
        step(post_args(c, dir));
        row = read_floating_row(dir / "floating_summary.csv");
    }
    const std::string& mode = row.mode;
    // Shoreward positive: the slope rises towards the shore.
    const double displacement = s.gradient > 0 ? row.dx : -row.dx;
    json r;
    r["boulder"] = p.boulder.name;
    r["scale"] = c.scale;
    r["xb0_over_xb"] = xb0 / xb;
    r["xb0"] = xb0;
    r["displacement"] = displacement;
    r["displacement_over_S"] = displacement / c.scale;
    r["mode"] = mode;
    r["wall_time"] = summary.value("wall_seconds_total", summary.value("wall_seconds", 0.0));
    write_text_atomic(dir / "result.json", r.dump(2) + "\n");
    std::cout << "campaign: displacement " << format_number(displacement) << " m (" << mode << ")" << std::endl;
}

// A width twin: the original case's floating summary and result, under this boulder's name.
void run_twin(const Study& s, const fs::path& outdir, const CaseSpec& c) {
    const CaseSpec o = original_of(s, c);
    std::string why;
    if (!case_done(s, outdir, o, &why))
        throw RunError("its width twin " + o.id + " is not done (" + why + ")");
    const fs::path dir = case_dir(outdir, c), from = case_dir(outdir, o);
    std::cout << "campaign: " << s.boulders[c.boulder_index].name << " differs from " << s.boulders[o.boulder_index].name
              << " only in W, which a 2-D case cannot resolve: copying the result of " << o.id << std::endl;
    write_text_atomic(dir / "floating_summary.csv", read_text(from / "floating_summary.csv"));
    json r = read_json(from / "result.json");
    r["boulder"] = s.boulders[c.boulder_index].name;
    r["run"] = o.id;
    write_text_atomic(dir / "result.json", r.dump(2) + "\n");
}

}  // namespace

std::vector<std::string> case_prerequisites(const Study& s, const CaseSpec& c) {
    if (c.kind == CaseSpec::Kind::Breaking) return {};
    if (!c.twin_of.empty()) return {c.twin_of};
    std::vector<std::string> ids{breaking_of(c).id};
    if (placed_from_scale1(s, c)) ids.push_back(placing_breaking(s, c).id);
    return ids;
}

double case_tmax(const Study& s, const CaseSpec& c) {
    const double t1 = c.kind == CaseSpec::Kind::Breaking ? s.breaking_tmax : s.boulder_tmax;
    return t1 > 0 ? t1 * std::sqrt(c.scale) : -1;
}

std::string case_fingerprint(const Study& s, const CaseSpec& c) {
    std::ostringstream f;
    f.precision(17);
    if (!c.twin_of.empty()) {
        const Boulder& b = s.boulders[c.boulder_index];
        f << "width twin " << b.name << " " << b.width << " of " << case_fingerprint(s, original_of(s, c));
        return fnv1a(f.str());
    }
    f << "base " << read_text(s.basecase) << "\nbreaking base "
      << (s.breaking_basecase.empty() ? std::string() : read_text(s.breaking_basecase)) << "\nscale " << c.scale << " dp " << s.dp << " tmax " << case_tmax(s, c);
    if (c.kind == CaseSpec::Kind::Boulder) {
        const Boulder& b = s.boulders[c.boulder_index];
        f << "\nbreaking " << case_fingerprint(s, breaking_of(c)) << "\nboulder " << b.name << " " << b.length << " "
          << b.width << " " << b.height << " " << b.density << " " << b.kfric << " " << b.restitution << "\nposition "
          << (s.use_offsets ? "offset " : "ratio ") << s.positions[c.position_index] << "\nslope " << s.toex << " "
          << s.toez << " " << s.gradient << " ymid " << s.ymid << " dim " << s.basecase_dim;
        // Absent unless used: the cases placed as before keep their fingerprints.
        if (placed_from_scale1(s, c)) f << "\nplaced similar to " << case_fingerprint(s, placing_breaking(s, c));
    }
    return fnv1a(f.str());
}

bool case_done(const Study& s, const fs::path& outdir, const CaseSpec& c, std::string* why) {
    const fs::path dir = case_dir(outdir, c);
    auto no = [&](const std::string& w) {
        if (why) *why = w;
        return false;
    };
    if (!fs::exists(dir / kDone)) return no("no DONE marker");
    try {
        const json done = read_json(dir / kDone);
        if (done.value("fingerprint", std::string()) != case_fingerprint(s, c))
            return no("DONE was written for other inputs (the study or base case changed)");
        // Everything the tables will read, read now: a case done is one they can use.
        if (c.kind == CaseSpec::Kind::Breaking) {
            read_breaking_result(dir);
        } else {
            json run;  // the run's summary; a twin has none of its own (its original's is read if needed)
            if (c.twin_of.empty()) run = finished_run(dir / "case");
            if (!fs::exists(dir / "floating_summary.csv")) return no("floating_summary.csv is missing");
            const BoulderResult r = read_case_result(dir, c.id);
            // The boulder was placed from its breaking case's X_b: if that changed since
            // (breaking.json written again), so did the case. Without breaking.json the
            // breaking case runs again first, and the boulder case is checked after it.
            const fs::path bdir = case_dir(outdir, placing_breaking(s, c));
            const double xb0 = fs::exists(bdir / "breaking.json") ? position_xb0(s, c, placing_xb(s, outdir, c)) : r.xb0;
            if (std::abs(r.xb0 - xb0) > 1e-9 * std::max(1.0, std::abs(xb0)))
                return no("its boulder was placed at X_B0 = " + format_number(r.xb0) + " m, but its breaking case now gives " +
                          format_number(xb0) + " m");
            // settle_tmax is not in the fingerprint: a boulder that stopped is done whatever
            // it is; one still moving before it is not (the case runs again, to it).
            if (s.settle_tmax > 0 && r.still_moving) {
                if (run.is_null()) run = finished_run(case_dir(outdir, original_of(s, c)) / "case");
                if (run.value("simulated_seconds", 0.0) < s.settle_tmax * std::sqrt(c.scale) * (1 - 1e-9))
                    return no("its boulder still moved at the end, before settle_tmax");
            }
        }
    } catch (const std::exception& e) {
        return no(e.what());
    }
    return true;
}

int run_case(const Study& s, const fs::path& outdir, const CaseSpec& c, int threads) {
    const fs::path dir = case_dir(outdir, c);
    fs::create_directories(dir);
    std::error_code ec;
    fs::remove(dir / kDone, ec);
    fs::remove(dir / kFailed, ec);
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    write_text_atomic(dir / kRunning, json{{"host", host}, {"pid", static_cast<long>(getpid())}, {"started_utc", utc_now()}}.dump() + "\n");
    std::cout << "campaign: case " << c.id << " of study " << s.name << " (" << s.file.string() << "), "
              << threads << " threads, started " << utc_now() << std::endl;
    try {
        if (c.kind == CaseSpec::Kind::Breaking) run_breaking(s, outdir, c, threads);
        else if (!c.twin_of.empty()) run_twin(s, outdir, c);
        else run_boulder(s, outdir, c, threads);
        // Last: DONE says everything above finished and checked out.
        write_text_atomic(dir / kDone, json{{"fingerprint", case_fingerprint(s, c)}, {"finished_utc", utc_now()}}.dump() + "\n");
        forget_run(dir);
        fs::remove(dir / kRunning, ec);
        std::cout << "campaign: case " << c.id << " done " << utc_now() << std::endl;
        return 0;
    } catch (const std::exception& e) {
        // An interruption or a full disk: the next attempt goes on from the checkpoint.
        // Any other failure (a blow-up, bad input): it starts afresh.
        const auto* failed = dynamic_cast<const StepFailed*>(&e);
        if (!run_can_go_on(failed ? failed->status : exit_code::of(e))) forget_run(dir);
        write_text_atomic(dir / kFailed, std::string(e.what()) + "\n");
        fs::remove(dir / kRunning, ec);
        std::cout << "campaign: case " << c.id << " failed: " << e.what() << std::endl;
        return 1;
    }
}

std::vector<std::string> describe_case(const Study& s, const fs::path& outdir, const CaseSpec& c, int threads) {
    const fs::path dir = case_dir(outdir, c);
    const fs::path exe = tool_exe();
    std::vector<std::string> out;
    if (!c.twin_of.empty()) {
        out.push_back("(copies the result of " + c.twin_of + " once it is done: in 2-D " +
                      s.boulders[c.boulder_index].name + " differs from it only in W)");
        return out;
    }
    if (const auto noted = noted_run(dir))
        out.push_back("(" + (dir / kResume).string() + " is there: if case.xml and the inputs are as then, " +
                      command_line(exe, run_args(dir, threads, noted->target.tmax, true)) +
                      " goes on from its checkpoint instead of gencase and run)");
    if (c.kind == CaseSpec::Kind::Breaking) {
        out.push_back(c.scale == 1 ? "cp " + shell_quote(s.basecase.string()) + " " + shell_quote(base_xml(outdir, c).string())
                                   : command_line(exe, scale_args(s, c, outdir)));
        out.push_back("(" + (dir / "case.xml").string() + ": base.xml without its floating bodies)");
    } else {
        const Boulder& b = s.boulders[c.boulder_index];
        const double v = s.positions[c.position_index];
        const std::string xb = placed_from_scale1(s, c) ? format_number(c.scale) + " X_b(scale 1)" : std::string("X_b");
        out.push_back("(" + (dir / "case.xml").string() + ": base.xml with " + b.name + " at X_B0 = " +
                      (s.use_offsets ? xb + " + " + format_number(v * c.scale) + " m" : format_number(v) + " " + xb) +
                      ", X_b from " + (case_dir(outdir, placing_breaking(s, c)) / "breaking.json").string() + ")");
    }
    out.push_back(command_line(exe, gencase_args(s, c, dir)));
    out.push_back(command_line(exe, run_args(dir, threads, first_run_tmax(s, c), false)));
    out.push_back(command_line(exe, post_args(c, dir)));
    if (c.kind == CaseSpec::Kind::Boulder && s.settle_tmax > 0)
        out.push_back("(while the boulder still moves: run --restart, " + format_number(std::sqrt(c.scale)) +
                      " s more at a time, and post again, up to t = " + format_number(s.settle_tmax * std::sqrt(c.scale)) +
                      " s)");
    return out;
}

BoulderResult read_result(const fs::path& p) {
    const json j = read_json(p);
    BoulderResult r;
    if (!j.contains("boulder") || !j["boulder"].is_string() || !j.contains("mode") || !j["mode"].is_string())
        throw RunError(p.string() + ": no boulder or mode");
    r.boulder = j["boulder"].get<std::string>();
    r.mode = j["mode"].get<std::string>();
    r.scale = json_number(j, "scale", p);
    r.xb0_over_xb = json_number(j, "xb0_over_xb", p);
    r.xb0 = json_number(j, "xb0", p);
    r.displacement = json_number(j, "displacement", p);
    r.displacement_over_s = json_number(j, "displacement_over_S", p);
    r.wall_time = json_number(j, "wall_time", p);
    r.run = j.value("run", std::string());
    return r;
}

BreakingResult read_breaking_result(const fs::path& dir) {
    const fs::path p = dir / "breaking.json";
    const json j = breaking_json(dir);
    BreakingResult b;
    b.xb = j["xb"].get<double>();
    b.tb = json_number(j, "tb", p);
    const json run = finished_run(dir / "case");
    b.wall_time = run.value("wall_seconds_total", run.value("wall_seconds", 0.0));
    return b;
}

BoulderResult read_case_result(const fs::path& dir, const std::string& id) {
    BoulderResult r = read_result(dir / "result.json");
    const FloatingRow f = read_floating_row(dir / "floating_summary.csv");
    r.final_speed = f.final_speed;
    r.still_moving = f.still_moving;
    if (r.run.empty()) r.run = id;
    return r;
}

}  // namespace surge::campaign
