// OpenGL errors by name and the allocation checks (see errors.hpp).
#include "gl/errors.hpp"

#include <cstdio>

#include <volfuse/error.hpp>

namespace volfuse::gl {

namespace {

struct Pending {
    bool out_of_memory = false;
    std::string others; // the names of every other error, comma-separated
};

// Drains GL's error flags: one per kind of error at most, so a few reads; the bound keeps a
// lost context, which may answer GL_CONTEXT_LOST each time, from looping.
Pending pending_errors() {
    Pending p;
    for (int n = 0; n < 16; ++n) {
        const GLenum e = glGetError();
        if (e == GL_NO_ERROR)
            break;
        if (e == GL_OUT_OF_MEMORY)
            p.out_of_memory = true;
        else
            p.others += (p.others.empty() ? "" : ", ") + error_name(e);
    }
    return p;
}

std::string mib(std::uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f", double(bytes) / double(1 << 20));
    return text;
}

} // namespace

std::string error_name(GLenum error) {
    switch (error) {
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
        return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
        return "GL_STACK_OVERFLOW";
    case GL_CONTEXT_LOST:
        return "GL_CONTEXT_LOST";
    default: {
        char text[32];
        std::snprintf(text, sizeof(text), "GL error 0x%04x", unsigned(error));
        return text;
    }
    }
}

void check_allocation(const Allocation& a) {
    const Pending p = pending_errors();
    const std::string what = mib(a.bytes) + " MiB for " + a.what;
    if (p.out_of_memory) {
        const std::string where = a.file.empty() ? a.key : a.file + ": " + a.key;
        throw GpuMemoryError(where,
                             "the GPU ran out of memory allocating " + what + "; " + a.way_around);
    }
    if (!p.others.empty())
        throw GlError(p.others + " allocating " + what);
}

void check_errors(const std::string& during, const std::string& way_around) {
    const Pending p = pending_errors();
    if (p.out_of_memory)
        throw GpuMemoryError("", "the GPU ran out of memory during " + during + "; " + way_around);
    if (!p.others.empty())
        throw GlError(p.others + " during " + during);
}

} // namespace volfuse::gl
