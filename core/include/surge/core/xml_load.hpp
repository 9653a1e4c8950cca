// Loading an XML file with tinyxml2, its errors in our words: "FILE:LINE: malformed XML:
// <what is wrong>" (tinyxml2's own texts, "Error=XML_ERROR_PARSING ErrorID=15 ...", never
// reach the user).
#pragma once

#include <tinyxml2.h>

#include <string>

namespace surge {

// What tinyxml2's error means, in a few words.
std::string xml_error_phrase(tinyxml2::XMLError id);

// Loads path into doc; InputError naming the file (and the line) when it cannot be read,
// is not well-formed XML or holds no element.
void load_xml(tinyxml2::XMLDocument& doc, const std::string& path);

}  // namespace surge
