// An oriented plane in world space, n . x = offset with |n| = 1. The positive side
// (signed distance > 0) is the "front"; a polyhedron face's plane has its normal
// pointing out of the polyhedron, so the polyhedron lies behind its own faces.
#pragma once

#include <glm/glm.hpp>

namespace volfuse::fusion {

struct Plane {
    glm::dvec3 normal{0.0, 0.0, 1.0}; // unit length
    double offset = 0.0;              // world units: normal . x on the plane

    // Signed distance of `p` from the plane, world units, positive in front.
    double distance(const glm::dvec3& p) const { return glm::dot(normal, p) - offset; }

    Plane flipped() const { return {-normal, -offset}; }

    // The plane through `point` with (not necessarily unit) normal `n`; n must not be zero.
    static Plane through(const glm::dvec3& point, const glm::dvec3& n) {
        const glm::dvec3 u = glm::normalize(n);
        return {u, glm::dot(u, point)};
    }
};

} // namespace volfuse::fusion
