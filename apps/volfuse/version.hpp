// What `volfuse --version` prints: the version and git revision fixed at build time, and the
// OpenGL device the GL renderers would draw on.
#pragma once

#include <string>

namespace volfuse::cli {

// CMake's project version ("0.1.0"); defined in the generated version_strings.cpp.
extern const char* const kVersion;
// `git describe --always --dirty` of the source tree at build time ("263994f-dirty"), or
// "unknown" when it was not built from a git checkout.
extern const char* const kGitRevision;

// Three lines joined by '\n' (none after the last): "volfuse VERSION", "git revision:
// REVISION" and "OpenGL: DEVICE" (gl_device()), or "OpenGL: no context (WHY)" when none can be
// made. Makes the process's GL context; a context that cannot be made throws nothing.
std::string version_text();

} // namespace volfuse::cli
