#include "surge/core/errors.hpp"

namespace surge {
namespace {
std::string format_location(const std::string& file, int line, const std::string& element,
                            const std::string& message) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!element.empty()) s += "<" + shown(element, 40) + ">: ";
    return s + message;
}
}  // namespace

std::string shown(const std::string& text, std::size_t max) {
    std::string s = text.size() <= max ? text : text.substr(0, max);
    // Control characters (newlines, NUL) would break the one-line message.
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    if (text.size() > max) s += "... (" + std::to_string(text.size()) + " characters)";
    return s;
}

InputError::InputError(const std::string& file, int line, const std::string& element,
                       const std::string& message)
    : std::runtime_error(format_location(file, line, element, message)),
      file_(file),
      line_(line),
      element_(element) {}

}  // namespace surge

#include "surge/core/exit_codes.hpp"

namespace surge::exit_code {

int of(const std::exception& e) {
    if (dynamic_cast<const OutputError*>(&e)) return kOutput;
    if (dynamic_cast<const BusyError*>(&e)) return kBusy;
    if (const auto* i = dynamic_cast<const InterruptedError*>(&e)) return 128 + i->signal_number();
    return kError;
}

}  // namespace surge::exit_code
