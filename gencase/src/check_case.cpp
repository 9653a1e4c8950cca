// `surge gencase --check CASE.xml`: every element and attribute of the file with what Surge
// makes of it. The reader itself runs (with a RecordUsage, xml_read.hpp) and records what it
// took, read and refused; the table of xml_schema.hpp says what is used differently or
// ignored, and why. A walk over the file then prints one line for each element and attribute:
//   used              the reader took it and uses it as GenCase does
//   used differently  the table's note says how
//   ignored           switched off (_), a comment, the table's note, or not read by Surge
//   refused           the reader refuses it (the message gencase would stop with)
//   unchecked         not reached by the reader because gencase stops first (an error that is
//                     not a refusal of one element, e.g. a bad value): fix that, then check
//                     again. The reader does not go through the file in its order (the
//                     mainlist comes after the execution section), so this holds for every
//                     element it did not reach, before the stop's line or after it
#include "surge/gencase/gencase.hpp"

#include "xml_read.hpp"
#include "xml_schema.hpp"

#include "surge/core/xml_load.hpp"

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

namespace surge::gencase {
using namespace xml;

namespace {
struct Walker {
    const Usage& u;
    std::map<Usage::Key, std::string> refused;
    int stop_line = 0;  // > 0: gencase stopped there (not a refused element), so what the
                        // reader did not reach is unchecked, wherever it stands in the file
    CheckResult& out;
    std::ostringstream os;

    void line(int ln, Use use, bool unchecked, const std::string& what, const std::string& note) {
        const char* status = unchecked ? "unchecked" : to_string(use);
        if (unchecked) ++out.unchecked;
        else if (use == Use::Used) ++out.used;
        else if (use == Use::Differs) ++out.differs;
        else if (use == Use::Ignored) ++out.ignored;
        else ++out.refused;
        char head[64];
        std::snprintf(head, sizeof head, "%5d  %-17s ", ln, status);
        os << head << what << (note.empty() ? "" : "  -- " + note) << "\n";
    }

    // inherited: the status and note of an ancestor that Surge replaces or ignores as a whole.
    void walk(const Elem* e, const Rule* inherited) {
        const std::string path = path_of(e);
        const int ln = e->GetLineNum();
        const Usage::Key key{ln, path};
        Use use = Use::Used;
        std::string note;
        const Rule* own = rule(path);
        const bool stopped = stop_line > 0;
        bool unchecked = false;
        if (e->Name()[0] == '_') {
            line(ln, Use::Ignored, false, path, "switched off (the name starts with _)");
            return;
        } else if (switched_off(e)) {
            line(ln, Use::Ignored, false, path, "switched off (active=\"false\")");
            return;
        } else if (refused.count(key)) {
            use = Use::Refused, note = refused[key];
        } else if (own) {
            use = own->use, note = own->note;
        } else if (inherited && inherited->use != Use::Differs) {
            use = inherited->use == Use::Refused ? Use::Refused : Use::Ignored;
            note = std::string("part of ") + inherited->path + ", which Surge " +
                   (inherited->use == Use::Refused ? "refuses" : "ignores");
        } else if (u.elems.count(key)) {
            use = Use::Used;
        } else if (inherited) {  // inside an element Surge reads its own way, and not read
            use = Use::Ignored;
            note = std::string("part of ") + inherited->path + ", which Surge replaces";
        } else if (stopped) {
            unchecked = true;
            note = "not reached: gencase stops at line " + std::to_string(stop_line) + " first";
        } else {
            use = Use::Ignored, note = "not read by Surge";
        }
        line(ln, use, unchecked, path.empty() ? "case" : path, note);
        // A refused or replaced element stands for what it holds.
        const Rule* pass = inherited;
        if (own && own->use != Use::Used) pass = own;
        if (use == Use::Refused && !own) return;  // an unknown element: its content is not Surge's concern
        for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
            const std::string an = a->Name();
            const std::string ap = path + "@" + an;
            std::string what = ap + "=\"" + shown(a->Value(), 40) + "\"";
            if (an == "comment" || an == "units_comment" || an == "_rem") {
                line(ln, Use::Ignored, false, what, "comment");
            } else if (const Rule* r = rule(ap)) {
                line(ln, r->use, false, what, r->note);
            } else if (use != Use::Used && !unchecked) {  // an attribute has its element's status
                line(ln, use, false, what, "with its element");
            } else if (u.attrs.count({ln, ap})) {
                line(ln, Use::Used, false, what, "");
            } else if (unchecked) {   // an element the reader did not reach: its attributes neither
                line(ln, Use::Used, true, what, "");
            } else {
                line(ln, Use::Ignored, false, what, "not read by Surge");
            }
        }
        for (const Elem* k = e->FirstChildElement(); k; k = k->NextSiblingElement()) walk(k, pass);
    }
};
}  // namespace

CheckResult check_case(const std::string& xml_path) {
    CheckResult res;
    Usage u;
    std::string stop, stop_elem;
    int stop_line = 0;
    {
        RecordUsage rec(u);
        try {
            Options opt;
            opt.quiet = true;
            generate_case(xml_path, opt);
        } catch (const InputError& e) {
            stop = e.what();
            stop_line = e.line() > 0 ? e.line() : 1;
            stop_elem = e.element();
        }
    }
    tinyxml2::XMLDocument doc;
    load_xml(doc, xml_path);  // generate_case read it, so it is well-formed
    Walker w{u, {}, 0, res, {}};
    for (const auto& [key, why] : u.refused) w.refused[key] = why;
    // The error gencase stopped with: a refusal of the element it names, when it names one.
    if (!stop.empty()) {
        w.stop_line = stop_line;
        res.stopped = stop;
    }
    w.os << "surge gencase --check " << xml_path << "\n"
         << " line  status            element or attribute  -- how / why\n";
    const Elem* root = doc.RootElement();
    // The element gencase stopped at (its line and name) is refused with the message.
    if (!stop.empty()) {
        std::function<void(const Elem*)> mark = [&](const Elem* e) {
            if (e->GetLineNum() == stop_line && (stop_elem.empty() || stop_elem == e->Name()) &&
                !w.refused.count({stop_line, path_of(e)})) {
                w.refused[{stop_line, path_of(e)}] = stop;
                return;
            }
            for (const Elem* k = e->FirstChildElement(); k; k = k->NextSiblingElement()) mark(k);
        };
        mark(root);
    }
    w.walk(root, nullptr);
    w.os << "summary: " << res.used << " used, " << res.differs << " used differently, " << res.ignored << " ignored, "
         << res.refused << " refused" << (res.unchecked ? ", " + std::to_string(res.unchecked) + " unchecked" : "") << "\n";
    if (!stop.empty()) w.os << "gencase stops with: " << stop << "\n";
    res.text = w.os.str();
    return res;
}

}  // namespace surge::gencase
