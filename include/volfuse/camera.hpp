// The camera and the rays it shoots (DESIGN.md §1, Compositing).
//
// Pixel (x, y) has its centre at (x + 0.5, y + 0.5), y counted from the top of
// the image. Perspective rays start at the eye; orthographic rays start on the
// plane through the eye perpendicular to the view direction. In both, the ray
// parameter t is the distance from that start in world units, so t is the
// coordinate of the one global sampling grid (samples at t = (k + 0.5) step).
#pragma once

#include <glm/glm.hpp>

namespace volfuse {

enum class Projection { Perspective, Orthographic };

struct Camera {
    Projection projection = Projection::Perspective;
    glm::dvec3 eye{0.0, 0.0, 1.0};
    glm::dvec3 target{0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fov_y_deg = 30.0; // perspective: full vertical field of view
    double height = 1.0;     // orthographic: full vertical extent in world units
};

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 dir{0.0, 0.0, -1.0}; // unit length
};

// An orthonormal frame: right, up, forward (forward points from eye to target).
struct CameraBasis {
    glm::dvec3 right, up, forward;
};
CameraBasis camera_basis(const Camera& camera);

// The ray through image position (px, py) in pixels (top-left origin) of a
// width x height image; pass (x + 0.5, y + 0.5) for a pixel centre.
Ray camera_ray(const Camera& camera, int width, int height, double px, double py);

// GL-style matrices consistent with camera_ray (right-handed view, clip z in [-1, 1]).
glm::dmat4 view_matrix(const Camera& camera);
glm::dmat4 projection_matrix(const Camera& camera, int width, int height, double near_plane,
                             double far_plane);

// Rotates the eye about `target` around the camera's up axis by `degrees` (orbits for benchmarks).
Camera orbit(const Camera& camera, double degrees);

} // namespace volfuse
