// Errors that reach the user as one line: where (file, line, element) and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace surge {

// Bad input: a file the user gave us is missing, malformed or inconsistent.
// what() reads "FILE:LINE: <element>: message" (line and element omitted when unknown).
class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, int line, const std::string& element,
               const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& element() const { return element_; }

private:
    std::string file_;
    int line_;
    std::string element_;
};

// A failure while running (I/O, numerical blow-up), already phrased for the user.
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writing an output failed (disk full, I/O error, read-only file system): the file named
// in what() was not changed (atomic writes) or was cut back to its last complete record.
class OutputError : public RunError {
public:
    OutputError(const std::string& what, int error_number) : RunError(what), errno_(error_number) {}
    int error_number() const { return errno_; }

private:
    int errno_;
};

// A case folder is in use by another surge process (its lock is held).
class BusyError : public RunError {
public:
    using RunError::RunError;
};

// SIGINT / SIGTERM asked a tool to stop; what() says what was left as it was.
class InterruptedError : public RunError {
public:
    InterruptedError(const std::string& what, int signal_number)
        : RunError(what), signal_(signal_number) {}
    int signal_number() const { return signal_; }

private:
    int signal_;
};

// Text the user gave (an attribute value, an option) as it may be quoted in a message:
// cut to `max` characters with the full length said, so a 20 MB value stays one short line.
std::string shown(const std::string& text, std::size_t max = 80);

}  // namespace surge
