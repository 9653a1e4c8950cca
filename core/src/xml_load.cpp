#include "surge/core/xml_load.hpp"

#include "surge/core/errors.hpp"

namespace surge {

std::string xml_error_phrase(tinyxml2::XMLError id) {
    using namespace tinyxml2;
    switch (id) {
        case XML_SUCCESS: return "no error";
        case XML_ERROR_FILE_NOT_FOUND: return "file not found";
        case XML_ERROR_FILE_COULD_NOT_BE_OPENED:
        case XML_ERROR_FILE_READ_ERROR: return "cannot read the file";
        case XML_ERROR_PARSING_ELEMENT: return "an element is malformed or never closed";
        case XML_ERROR_PARSING_ATTRIBUTE: return "an attribute is malformed (expected name=\"value\")";
        case XML_ERROR_PARSING_TEXT: return "malformed text (a stray '<' or '&'?)";
        case XML_ERROR_PARSING_CDATA: return "a malformed CDATA section";
        case XML_ERROR_PARSING_COMMENT: return "a malformed or unclosed comment";
        case XML_ERROR_PARSING_DECLARATION: return "a malformed <?xml ...?> declaration";
        case XML_ERROR_PARSING_UNKNOWN: return "a malformed <!...> construct";
        case XML_ERROR_EMPTY_DOCUMENT: return "the file holds no XML element";
        case XML_ERROR_MISMATCHED_ELEMENT: return "a closing tag does not match the element it closes";
        case XML_ELEMENT_DEPTH_EXCEEDED: return "elements nested too deeply";
        default: return "the XML is not well-formed";
    }
}

void load_xml(tinyxml2::XMLDocument& doc, const std::string& path) {
    const tinyxml2::XMLError rc = doc.LoadFile(path.c_str());
    if (rc == tinyxml2::XML_ERROR_FILE_NOT_FOUND) throw InputError(path, 0, "", "file not found");
    if (rc == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED || rc == tinyxml2::XML_ERROR_FILE_READ_ERROR)
        throw InputError(path, 0, "", "cannot read the file");
    if (rc != tinyxml2::XML_SUCCESS)
        throw InputError(path, doc.ErrorLineNum(), "", "malformed XML: " + xml_error_phrase(rc));
    if (!doc.RootElement()) throw InputError(path, 0, "", "malformed XML: " + xml_error_phrase(tinyxml2::XML_ERROR_EMPTY_DOCUMENT));
}

}  // namespace surge
