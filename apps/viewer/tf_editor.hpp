// The transfer-function editor: the volume's value histogram over its window (log scale),
// the opacity curve through the control points on it, a colour strip below, and the presets.
// Drag a point to move it (s across, alpha up), double-click to add one, right-click to
// remove one; the selected point's colour and values are edited below the plot.
#pragma once

#include <string>
#include <vector>

#include <volfuse/volume.hpp>

#include "scene_state.hpp"

namespace volfuse::viewer {

struct Histogram {
    double lo = 0.0, hi = 0.0; // the window it was counted over
    std::vector<double> counts;
};

// Draws the editor for `edit` of `volume` (ImGui, inside a window); `histogram` is counted
// again when the window changed. Returns true when the edit changed.
bool transfer_function_editor(const char* id, VolumeEdit& edit, const Volume& volume,
                              Histogram& histogram);

} // namespace volfuse::viewer
