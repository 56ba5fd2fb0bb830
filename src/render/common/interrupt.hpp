// Where a GL renderer's interruptible frame (Renderer::render_interruptible) may stop.
#pragma once

#include <epoxy/gl.h>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

// Between two parts of a frame: false without an interrupt; else waits for the GPU to
// finish what was issued (so that the time between two questions is one part's) and asks.
inline bool abandoned(const Interrupt& interrupted) {
    if (!interrupted)
        return false;
    glFinish();
    return interrupted();
}

} // namespace volfuse::render
