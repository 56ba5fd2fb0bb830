// The depth range and view-projection matrix the GL renderers rasterise with (one copy:
// the ray bounds, the cell raycaster and the A-buffer fill had three, with near planes
// that had drifted apart).
#pragma once

#include <glm/glm.hpp>

#include <volfuse/camera.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::render {

struct DepthRange {
    double near_plane = 0.0; // world units from the eye (0 for orthographic views)
    double far_plane = 1.0;
};

// A far plane past everything in `bounds` (world space) as seen from the camera,
// 2 |hi - lo| + 2 |centre - eye|, and a perspective near plane 1e-6 of it: near enough that
// a face in front of the eye is not clipped, far enough for the float depth the renderers
// do not test anyway (they order by t).
DepthRange depth_range(const Camera& camera, const Box3& bounds);

glm::mat4 view_projection(const Camera& camera, int width, int height, const DepthRange& range);

} // namespace volfuse::render
