// Camera rays and matrices; camera_ray is the definition, the matrices agree with it.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include <volfuse/camera.hpp>

namespace volfuse {

CameraBasis camera_basis(const Camera& camera) {
    glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
    glm::dvec3 up = glm::cross(right, forward);
    return {right, up, forward};
}

Ray camera_ray(const Camera& camera, int width, int height, double px, double py) {
    const CameraBasis b = camera_basis(camera);
    const double aspect = double(width) / double(height);
    const double nx = px / width * 2.0 - 1.0;  // -1 at the left edge
    const double ny = 1.0 - py / height * 2.0; // +1 at the top edge
    Ray ray;
    if (camera.projection == Projection::Perspective) {
        const double t = std::tan(glm::radians(camera.fov_y_deg) * 0.5);
        ray.origin = camera.eye;
        ray.dir = glm::normalize(b.forward + nx * t * aspect * b.right + ny * t * b.up);
    } else {
        const double half = camera.height * 0.5;
        ray.origin = camera.eye + nx * half * aspect * b.right + ny * half * b.up;
        ray.dir = b.forward;
    }
    return ray;
}

glm::dmat4 view_matrix(const Camera& camera) {
    const CameraBasis b = camera_basis(camera);
    return glm::lookAt(camera.eye, camera.eye + b.forward, b.up);
}

glm::dmat4 projection_matrix(const Camera& camera, int width, int height, double near_plane,
                             double far_plane) {
    const double aspect = double(width) / double(height);
    if (camera.projection == Projection::Perspective)
        return glm::perspective(glm::radians(camera.fov_y_deg), aspect, near_plane, far_plane);
    const double half = camera.height * 0.5;
    return glm::ortho(-half * aspect, half * aspect, -half, half, near_plane, far_plane);
}

Camera orbit(const Camera& camera, double degrees) {
    Camera out = camera;
    const CameraBasis b = camera_basis(camera);
    glm::dmat4 r = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), b.up);
    out.eye = camera.target + glm::dvec3(r * glm::dvec4(camera.eye - camera.target, 0.0));
    out.up = b.up;
    return out;
}

} // namespace volfuse
