// The cases of a campaign and where each lives under the output folder DIR:
//   DIR/scale_S/base.xml                 the base case at scale S (surge scale; S = 1: a copy)
//   DIR/scale_S/breaking/                the breaking-point case (no floating bodies)
//   DIR/scale_S/<boulder>_r<ratio>/      a boulder case (_o<offset> with offsets)
//   DIR/study.md, DIR/study/             the results page and its figures (or <report page>)
// Each case folder holds case.xml, case/ (the gencase/run case folder), case.log, its post
// outputs and the state markers RUNNING, FAILED or DONE (docs/campaign.md).
#pragma once

#include "surge/campaign/study.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace surge::campaign {

struct CaseSpec {
    enum class Kind { Breaking, Boulder } kind = Kind::Breaking;
    std::string id;        // "scale_1/breaking", "scale_20/B111_r0.95": also the folder under DIR
    int scale_index = 0;   // into Study::scales
    int boulder_index = -1, position_index = -1;  // boulder cases
    double scale = 1;
    // A 2-D width twin's case (Boulder::width_twin_of): the id of the case whose result it
    // copies once that case is done; it runs no tool. Empty: a case of its own.
    std::string twin_of;
};

// Breaking cases first (one per scale), then every boulder x position, each at every scale.
std::vector<CaseSpec> plan_cases(const Study& s);
const CaseSpec& find_case(const std::vector<CaseSpec>& cases, const std::string& id);  // InputError if absent
std::string scale_folder(double scale);  // "scale_20"

// Markers of a case folder.
inline constexpr const char* kDone = "DONE";
inline constexpr const char* kFailed = "FAILED";
inline constexpr const char* kRunning = "RUNNING";
inline constexpr const char* kLog = "case.log";

}  // namespace surge::campaign
