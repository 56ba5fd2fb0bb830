// Simple closed shapes as triangle meshes, for scenes (instruments, probes, test
// objects) and tests. All are convex, closed and wound counter-clockwise seen from
// outside, centred on the origin in model space.
#pragma once

#include <glm/glm.hpp>

#include <volfuse/mesh.hpp>

namespace volfuse::geometry {

// The box [-size/2, size/2]: 8 vertices, 12 triangles. size > 0 componentwise.
TriangleMesh make_box(const glm::dvec3& size);

// A cylinder along z from -length/2 to length/2, its circle approximated by a regular
// `segments`-gon (>= 3) inscribed in the radius: 2 segments + 2 vertices.
TriangleMesh make_cylinder(double radius, double length, int segments);

// An icosphere: the icosahedron subdivided `subdivisions` times (0..6), vertices on the
// sphere of `radius`: 20 * 4^subdivisions triangles.
TriangleMesh make_sphere(double radius, int subdivisions);

} // namespace volfuse::geometry
