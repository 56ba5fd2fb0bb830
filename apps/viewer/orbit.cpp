// Orbit, pan and zoom about the camera's target (orbit.hpp).
#include "orbit.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace volfuse::viewer {

Camera orbit_camera(const Camera& camera, double yaw_deg, double pitch_deg) {
    const CameraBasis basis = camera_basis(camera);
    const glm::dmat4 yaw = glm::rotate(glm::dmat4(1.0), glm::radians(-yaw_deg), basis.up);
    const glm::dmat4 pitch = glm::rotate(glm::dmat4(1.0), glm::radians(-pitch_deg), basis.right);
    const glm::dmat3 turn = glm::dmat3(yaw * pitch);
    Camera out = camera;
    out.eye = camera.target + turn * (camera.eye - camera.target);
    out.up = glm::normalize(turn * basis.up);
    return out;
}

double view_height_at_target(const Camera& camera) {
    if (camera.projection == Projection::Orthographic)
        return camera.height;
    const double distance = glm::length(camera.target - camera.eye);
    return 2.0 * distance * std::tan(glm::radians(camera.fov_y_deg) / 2.0);
}

Camera pan_camera(const Camera& camera, double dx, double dy) {
    const CameraBasis basis = camera_basis(camera);
    const double h = view_height_at_target(camera);
    const glm::dvec3 shift = (basis.right * dx + basis.up * dy) * h;
    Camera out = camera;
    out.eye -= shift;
    out.target -= shift;
    return out;
}

Camera zoom_camera(const Camera& camera, double factor) {
    Camera out = camera;
    if (camera.projection == Projection::Orthographic)
        out.height = camera.height * factor;
    else
        out.eye = camera.target + (camera.eye - camera.target) * factor;
    return out;
}

} // namespace volfuse::viewer
