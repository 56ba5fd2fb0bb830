// Where a GL renderer's interruptible frame (Renderer::render_interruptible) may stop.
#pragma once

#include <algorithm>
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

// The bands of rows a frame of `rows` rows (pixels or tiles) is drawn in: 8 (at most one a
// row) when it may be interrupted between them, else 1.
inline int interrupt_bands(const Interrupt& interrupted, int rows) {
    return interrupted ? std::clamp(rows, 1, 8) : 1;
}

} // namespace volfuse::render
