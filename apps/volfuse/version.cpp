// `volfuse --version` (see version.hpp).
#include "version.hpp"

#include <exception>

#include <volfuse/renderer.hpp>

namespace volfuse::cli {

std::string version_text() {
    std::string gl;
    try {
        gl = gl_device();
    } catch (const std::exception& e) { // GlError, or bad_alloc and the like from the driver
        gl = std::string("no context (") + e.what() + ")";
    }
    return std::string("volfuse ") + kVersion + "\ngit revision: " + kGitRevision +
           "\nOpenGL: " + gl;
}

} // namespace volfuse::cli
