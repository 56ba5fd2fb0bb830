// OpenGL errors by name, and the checks that turn them into volfuse's errors: an allocation
// the driver refused for lack of memory is a GpuMemoryError (a limit of the scene, exit 1)
// that says how many MiB for what and the way around; any other GL error is a GlError
// (a driver failure, exit 3). Knows no scene: the caller names the file and the key.
#pragma once

#include <cstdint>
#include <epoxy/gl.h>
#include <string>

namespace volfuse::gl {

// "GL_OUT_OF_MEMORY", "GL_INVALID_VALUE", ...; "GL error 0x...." for codes GL 4.5 lacks.
std::string error_name(GLenum error);

// An allocation of GPU storage, named for the message its failure gets.
struct Allocation {
    std::string file; // the scene file; "" where the caller does not know it
    std::string key;  // the scene key that sets the size, e.g. "image.size"
    std::string what; // e.g. "the raycast renderer's colour target (512x512 RGBA32F)"
    std::uint64_t bytes = 0;
    std::string way_around; // e.g. "render a smaller image (image.size or --size)"
};

// Call right after allocating storage (glTextureStorage*, glNamedBufferStorage). Reads every
// pending GL error: GL_OUT_OF_MEMORY throws GpuMemoryError "FILE: KEY: the GPU ran out of
// memory allocating N MiB for WHAT; WAY_AROUND"; any other error a GlError naming it and
// `what`.
void check_allocation(const Allocation& allocation);

// Reads every pending GL error after `during` (e.g. "the raycast renderer's frame"):
// GL_OUT_OF_MEMORY throws GpuMemoryError "the GPU ran out of memory during DURING;
// WAY_AROUND", any other a GlError naming it.
void check_errors(const std::string& during, const std::string& way_around);

} // namespace volfuse::gl
