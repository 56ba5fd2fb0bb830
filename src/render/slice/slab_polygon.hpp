// The proxy geometry of cell-based texture slicing (thesis 002 Algorithm 4): per BSP cell
// and slab of the view's global slab grid, the one convex polygon, on the slab's centre
// plane, that covers exactly the pixels whose rays cross the cell inside that slab.
//
// The grid: depth z(p) = dot(p - eye, forward) (world units, from the eye for perspective,
// from the eye plane for orthographic); slab k is z in [k d, (k + 1) d) and its slice
// plane is z = (k + 0.5) d, so the slices of neighbouring cells lie on the same planes and
// meet edge to edge. The polygon is the projection (central from the eye for perspective,
// along forward for orthographic) of hull ∩ slab onto the slice plane: larger than
// hull ∩ plane where the cell's silhouette moves within the slab, so that rays entering
// or leaving the cell inside the slab are drawn too (the fragment shader weights them by
// the share of the slab inside the cell).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "fusion/convex_polyhedron.hpp"

namespace volfuse::render {

struct SlabView {
    glm::dvec3 eye{0.0};
    glm::dvec3 right{1.0, 0.0, 0.0}, up{0.0, 1.0, 0.0}, forward{0.0, 0.0, -1.0}; // orthonormal
    bool perspective = true;

    double depth(const glm::dvec3& p) const { return glm::dot(p - eye, forward); }
};

// The smallest and largest depth of the hull's vertices.
void depth_range(const fusion::ConvexPolyhedron& hull, const SlabView& view, double& lo,
                 double& hi);

// The polygon on the plane z = z_plane covering the rays that cross `hull` at depths in
// [z0, z1] (z0 < z1; perspective: 0 < z0 and z_plane > 0), world space, convex, counter-
// clockwise seen from the eye, each vertex pushed `grow` world units (measured on the plane)
// away from the polygon's centre so that no pixel on its boundary is lost. Empty when the
// hull does not reach into [z0, z1] or its part there projects to less than a triangle.
std::vector<glm::dvec3> slab_polygon(const fusion::ConvexPolyhedron& hull, const SlabView& view,
                                     double z0, double z1, double z_plane, double grow = 0.0);

} // namespace volfuse::render
