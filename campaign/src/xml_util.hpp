// tinyxml2 helpers of the campaign: every reading problem becomes one InputError line
// "FILE:LINE: <element>: message".
#pragma once

#include <tinyxml2.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace surge::campaign::xml {

using Elem = tinyxml2::XMLElement;

[[noreturn]] void fail(const std::string& file, const Elem* e, const std::string& msg);

// Loads FILE into doc (InputError naming the file and tinyxml2's line on a parse error).
void load(tinyxml2::XMLDocument& doc, const std::string& file);

// Refuses attributes of e not in known (a misspelt attribute would otherwise be ignored).
void check_attributes(const std::string& file, const Elem* e, std::initializer_list<const char*> known);

bool has(const Elem* e, const char* name);
double req_number(const std::string& file, const Elem* e, const char* name);
double opt_number(const std::string& file, const Elem* e, const char* name, double def);
// A whitespace-separated list of numbers ("0.95 0.975 1.0"), at least one.
std::vector<double> req_numbers(const std::string& file, const Elem* e, const char* name);

// Parses a whole string as a finite number; false when it is not one.
bool parse_number(const std::string& text, double& out);

}  // namespace surge::campaign::xml
