#include "surge/campaign/plan.hpp"

#include "surge/core/errors.hpp"

namespace surge::campaign {

std::string scale_folder(double scale) { return "scale_" + format_number(scale); }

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
    for (std::size_t k = 0; k < s.scales.size(); ++k)
        for (std::size_t b = 0; b < s.boulders.size(); ++b)
            for (std::size_t p = 0; p < s.positions.size(); ++p) {
                CaseSpec c;
                c.kind = CaseSpec::Kind::Boulder;
                c.scale_index = static_cast<int>(k);
                c.scale = s.scales[k];
                c.boulder_index = static_cast<int>(b);
                c.position_index = static_cast<int>(p);
                c.id = scale_folder(s.scales[k]) + "/" + s.boulders[b].name + (s.use_offsets ? "_o" : "_r") +
                       format_number(s.positions[p]);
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
