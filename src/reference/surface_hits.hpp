// Where a ray crosses the scene's meshes (DESIGN.md §1 "Geometry"): every triangle
// crossing is an event with the mesh's shaded colour and opacity. Exact ray/triangle
// tests in double precision over every triangle (a BVH comes with the A-buffer work,
// when meshes grow large).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/scene.hpp>

namespace volfuse::reference {

// A mesh in world space: three vertices per triangle and its unit geometric normal.
struct PreparedMesh {
    const SceneMesh* mesh = nullptr; // not owned
    std::vector<glm::dvec3> corners; // 3 per triangle, world space
    std::vector<glm::dvec3> normals; // 1 per triangle (zero for degenerate ones)
};

PreparedMesh prepare_mesh(const SceneMesh& mesh);

struct SurfaceHit {
    double t = 0.0;
    glm::dvec4 rgba{0.0}; // premultiplied: (opacity * shaded colour, opacity)
};

// Every crossing of the ray (t > 0) with a triangle of any mesh, sorted by t (ties keep
// mesh and triangle order). A ray through an edge or vertex shared by triangles counts
// once per triangle it meets under the inclusive edge test, so the reference may
// double a crossing exactly on an edge: a measure-zero set of rays.
std::vector<SurfaceHit> intersect_surfaces(const Ray& ray, const std::vector<PreparedMesh>& meshes);

} // namespace volfuse::reference
