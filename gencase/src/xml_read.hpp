// Small helpers over tinyxml2 that turn every reading problem into a one-line
// surge::InputError "FILE:LINE: <element>: what was expected".
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/core/errors.hpp"

#include <tinyxml2.h>

#include <functional>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace surge::gencase::xml {

using Elem = tinyxml2::XMLElement;

struct Ctx {
    std::string file;  // as the user wrote it, for messages
    std::string dir;   // folder of the XML, for relative file names (STL)
};

[[noreturn]] void fail(const Ctx& c, const Elem* e, const std::string& msg);

// What the reader looked at, for `surge gencase --check`: the elements it reached, the
// attributes it read, and the children it refused (unknown, or refused by the table in
// xml_schema.hpp) with the message it would have stopped with. While a RecordUsage is
// alive on this thread the helpers below record into it, and for_children records a
// refused child and goes on instead of stopping, so that one pass lists them all.
// Elements are keyed by (line, path below <case>), attributes by (line, path@name): the
// reader's document is gone when --check walks its own copy of the file.
struct Usage {
    using Key = std::pair<int, std::string>;
    std::set<Key> elems;
    std::set<Key> attrs;
    std::vector<std::pair<Key, std::string>> refused;  // with the message
};
class RecordUsage {
public:
    explicit RecordUsage(Usage& u);
    ~RecordUsage();
    RecordUsage(const RecordUsage&) = delete;
    RecordUsage& operator=(const RecordUsage&) = delete;

private:
    Usage* previous_;
};
void mark_used(const Elem* e);  // an element the reader takes (records when recording)

// `_`-prefixed elements are switched off, as in DualSPHysics.
inline bool ignored(const Elem* e) { return e->Name()[0] == '_'; }
// active="false" (or "0") switches an element off in DualSPHysics' special sections: such
// an element is never refused, whatever it is (the readers of known ones skip it).
bool switched_off(const Elem* e);

// Every number read from a case XML is finite and at most this in size (a coordinate of
// 1e308 m, or one that overflows h or the lattice, is a typo, not a case).
inline constexpr double kMaxMagnitude = 1e15;

// `attribute NAME="VALUE"` for messages, the value cut to 80 characters.
std::string quoted(const char* name, const char* value);

bool has_attr(const Elem* e, const char* name);
std::string attr_str(const Elem* e, const char* name, const std::string& def = "");
double attr_double(const Ctx& c, const Elem* e, const char* name, double def);
double req_double(const Ctx& c, const Elem* e, const char* name);
int attr_int(const Ctx& c, const Elem* e, const char* name, int def);
bool attr_bool(const Ctx& c, const Elem* e, const char* name, bool def);
// x, y, z attributes (each defaulting to def's component).
Vec3 attr_vec3(const Ctx& c, const Elem* e, const Vec3& def = Vec3::Zero());
Vec3 req_vec3(const Ctx& c, const Elem* e);
// <tag value="..."/> as used throughout constantsdef and the special sections.
double value_of(const Ctx& c, const Elem* e);

// v itself when lo <= v <= hi, else an error on e: "WHAT must be in [lo, hi] (got v)".
double in_range(const Ctx& c, const Elem* e, const char* what, double v, double lo, double hi);

// First child called name that is not `_`-prefixed (nullptr if none / required version).
const Elem* child(const Elem* e, const char* name);
const Elem* req_child(const Ctx& c, const Elem* e, const char* name);
// An error on the second (non-ignored) child of any of these names: elements that the
// format allows once (GenCase reads the first and silently ignores the rest).
void at_most_once(const Ctx& c, const Elem* e, std::initializer_list<const char*> names);

// Calls f for every non-ignored child; a child whose name is not in known is an error
// naming it ("unknown element"), and so is one the table (xml_schema.hpp) refuses, with the
// table's reason. An empty known list accepts everything else.
void for_children(const Ctx& c, const Elem* e, std::initializer_list<const char*> known,
                  const std::function<void(const Elem*)>& f);
// The same with the known names built at run time (elements that share most children).
void for_children(const Ctx& c, const Elem* e, const std::vector<std::string>& known,
                  const std::function<void(const Elem*)>& f);

// Whitespace-trimmed text of an element ("bottom | left" -> "bottom | left").
std::string text_of(const Elem* e);
// Splits "a | b|c" on '|' and trims the pieces.
std::vector<std::string> split_bars(const std::string& s);

}  // namespace surge::gencase::xml
