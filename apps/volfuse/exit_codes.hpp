// The one rule that turns what went wrong into the CLI's exit code and message (docs/errors.md):
// 1 bad input or a limit of the scene (InputError, GpuMemoryError, a file the system refuses,
// host memory exhausted), 2 usage (the command line itself), 3 OpenGL: no context or a driver
// failure (GlError), 4 an internal error (a bug in volfuse: std::logic_error and anything
// else). Every message begins with "volfuse: ".
#pragma once

#include <ostream>
#include <stdexcept>

namespace volfuse::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitInput = 1,
    kExitUsage = 2,
    kExitOpenGl = 3,
    kExitInternal = 4,
};

// A command line that parsed but does not make sense (exit 2), e.g. neither SCENE nor --demo.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writes the message for the exception being handled to `err` and returns its exit code.
// Call only inside a catch block.
int report_current_exception(std::ostream& err);

} // namespace volfuse::cli
