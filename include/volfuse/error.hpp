// The two kinds of error a user can act on. InputError: a file, scene or flag
// the user gave is wrong; the message names the file, the line or JSON key and
// what was expected (the CLI exits with 1). GlError: the OpenGL driver cannot do
// what volfuse needs (the CLI exits with 3). Our own invariants are asserts.
#pragma once

#include <stdexcept>
#include <string>

namespace volfuse {

class InputError : public std::runtime_error {
public:
    // `where` is the file, optionally with ":line" or a JSON path; may be empty.
    InputError(const std::string& where, const std::string& what)
        : std::runtime_error(where.empty() ? what : where + ": " + what) {}
};

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace volfuse
