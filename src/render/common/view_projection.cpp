// Depth range and view-projection (see view_projection.hpp).
#include "render/common/view_projection.hpp"

namespace volfuse::render {

DepthRange depth_range(const Camera& camera, const Box3& bounds) {
    DepthRange r;
    r.far_plane = 2.0 * glm::length(bounds.hi - bounds.lo) +
                  2.0 * glm::length(0.5 * (bounds.hi + bounds.lo) - camera.eye);
    r.near_plane = camera.projection == Projection::Perspective ? r.far_plane * 1e-6 : 0.0;
    return r;
}

glm::mat4 view_projection(const Camera& camera, int width, int height, const DepthRange& range) {
    return glm::mat4(projection_matrix(camera, width, height, range.near_plane, range.far_plane) *
                     view_matrix(camera));
}

} // namespace volfuse::render
