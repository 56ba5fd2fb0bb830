// The errors a user can act on, by the rule the CLI turns into exit codes (docs/errors.md):
// - InputError: a file, scene or flag the user gave is wrong, or the scene passes a limit of
//   a renderer or the driver (volumes, faces in a cell, fragments, bytes under a budget). The
//   message names the file, the line or JSON key, what was expected and the way around (the
//   CLI exits with 1).
// - GpuMemoryError: the GPU ran out of memory (GL_OUT_OF_MEMORY) allocating what the scene
//   needs: a limit of the scene too, so an InputError; the message says how many MiB, for what,
//   and which key lowers the need.
// - GlError: no OpenGL 4.5 context can be made, or the driver fails at what every GL 4.5
//   driver must do (the CLI exits with 3).
// Our own invariants are asserts, or std::logic_error naming the function where going on
// would be wrong (the CLI reports an internal error, exit 4).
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

class GpuMemoryError : public InputError {
public:
    using InputError::InputError;
};

class GlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace volfuse
