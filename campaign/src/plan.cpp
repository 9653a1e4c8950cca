#include "surge/campaign/plan.hpp"

#include "surge/core/errors.hpp"

namespace surge::campaign {

std::string scale_folder(double scale) { return "scale_" + format_number(scale); }

namespace {

std::string boulder_case_id(const Study& s, std::size_t k, std::size_t b, std::size_t p) {
    return scale_folder(s.scales[k]) + "/" + s.boulders[b].name + (s.use_offsets ? "_o" : "_r") +
           format_number(s.positions[p]);
}

}  // namespace

std::vector<CaseSpec> plan_cases(const Study& s) {
    std::vector<CaseSpec> out;
    for (std::size_t k = 0; k < s.scales.size(); ++k) {
        CaseSpec c;
        c.kind = CaseSpec::Kind::Breaking;
        c.scale_index = static_cast<int>(k);
        c.scale = s.scales[k];
        c.id = scale_folder(s.scales[k]) + "/breaking";
        out.push_back(c);
    }
    // Each boulder and position at every scale in turn, so that a campaign stopped halfway
    // has pairs of scales to compare.
    for (std::size_t b = 0; b < s.boulders.size(); ++b)
        for (std::size_t p = 0; p < s.positions.size(); ++p)
            for (std::size_t k = 0; k < s.scales.size(); ++k) {
                CaseSpec c;
                c.kind = CaseSpec::Kind::Boulder;
                c.scale_index = static_cast<int>(k);
                c.scale = s.scales[k];
                c.boulder_index = static_cast<int>(b);
                c.position_index = static_cast<int>(p);
                c.id = boulder_case_id(s, k, b, p);
                if (s.boulders[b].width_twin_of >= 0)
                    c.twin_of = boulder_case_id(s, k, static_cast<std::size_t>(s.boulders[b].width_twin_of), p);
                out.push_back(c);
            }
    return out;
}

const CaseSpec& find_case(const std::vector<CaseSpec>& cases, const std::string& id) {
    for (const CaseSpec& c : cases)
        if (c.id == id) return c;
    throw InputError("--case", 0, "", "no case " + id + " in this study (cases look like scale_1/breaking, scale_1/B111_r0.95)");
}

}  // namespace surge::campaign
