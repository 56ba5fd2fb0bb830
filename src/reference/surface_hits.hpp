// Where a ray crosses the scene's meshes (DESIGN.md §1 "Geometry"): every triangle
// crossing is an event with the mesh's shaded colour and opacity. Exact ray/triangle
// tests in double precision (crossing_t() of bvh.hpp), found through one BVH per mesh;
// intersect_surfaces_brute_force() tests every triangle and is the definition the BVH
// path is tested against (they return the same crossings, bit for bit).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/scene.hpp>

#include "reference/bvh.hpp"

namespace volfuse::reference {

// A mesh in world space: three vertices per triangle, its unit geometric normal, and the
// BVH over the triangles (triangle i of the BVH is triangle i of the mesh).
struct PreparedMesh {
    const SceneMesh* mesh = nullptr; // not owned; outlives this
    std::vector<glm::dvec3> corners; // 3 per triangle, world space
    std::vector<glm::dvec3> normals; // 1 per triangle (zero for degenerate ones)
    TriangleBvh bvh;
};

PreparedMesh prepare_mesh(const SceneMesh& mesh);

struct SurfaceHit {
    double t = 0.0;
    glm::dvec4 rgba{0.0}; // premultiplied: (opacity * shaded colour, opacity)
};

// Every crossing of the ray (t > 0) with a triangle of any mesh, sorted by t (ties keep
// mesh and triangle order). A ray through an edge or vertex shared by triangles counts
// once per triangle it meets under the inclusive edge test, so the reference may
// double a crossing exactly on an edge: a measure-zero set of rays. Rays within about
// 1e-7 radians of a triangle's plane do not cross it (kMinRelativeDeterminant).
std::vector<SurfaceHit> intersect_surfaces(const Ray& ray, const std::vector<PreparedMesh>& meshes);

// The same result by testing every triangle of every mesh (slow; for tests).
std::vector<SurfaceHit> intersect_surfaces_brute_force(const Ray& ray,
                                                       const std::vector<PreparedMesh>& meshes);

} // namespace volfuse::reference
