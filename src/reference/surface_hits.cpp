// Ray/mesh crossings for the reference (see surface_hits.hpp).
#include "reference/surface_hits.hpp"

#include <algorithm>

#include <volfuse/shading.hpp>

namespace volfuse::reference {
namespace {

// The crossing event of triangle `triangle` of `m` at t.
SurfaceHit surface_hit(const Ray& ray, const PreparedMesh& m, std::size_t triangle, double t) {
    const SceneMesh& mesh = *m.mesh;
    const glm::dvec3 rgb = shade(mesh.shading, mesh.color, m.normals[triangle], -ray.dir);
    return {t, glm::dvec4(mesh.opacity * (mesh.shading.enabled ? rgb : mesh.color), mesh.opacity)};
}

void sort_by_t(std::vector<SurfaceHit>& hits) {
    std::stable_sort(hits.begin(), hits.end(),
                     [](const SurfaceHit& x, const SurfaceHit& y) { return x.t < y.t; });
}

} // namespace

PreparedMesh prepare_mesh(const SceneMesh& mesh) {
    PreparedMesh p;
    p.mesh = &mesh;
    for (const glm::uvec3& t : mesh.mesh->triangles) {
        const glm::dvec3 a = mesh.world_position(t.x), b = mesh.world_position(t.y),
                         c = mesh.world_position(t.z);
        p.corners.insert(p.corners.end(), {a, b, c});
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double len = glm::length(n);
        p.normals.push_back(len > 0.0 ? n / len : glm::dvec3(0.0));
    }
    p.bvh = TriangleBvh(p.corners);
    return p;
}

std::vector<SurfaceHit> intersect_surfaces(const Ray& ray,
                                           const std::vector<PreparedMesh>& meshes) {
    std::vector<SurfaceHit> hits;
    std::vector<TriangleCrossing> crossings;
    for (const PreparedMesh& m : meshes) {
        m.bvh.intersect_all(ray, crossings); // sorted by (t, triangle)
        for (const TriangleCrossing& c : crossings)
            hits.push_back(surface_hit(ray, m, c.triangle, c.t));
    }
    // Stable: equal t keep mesh order, and triangle order within a mesh.
    sort_by_t(hits);
    return hits;
}

std::vector<SurfaceHit> intersect_surfaces_brute_force(const Ray& ray,
                                                       const std::vector<PreparedMesh>& meshes) {
    std::vector<SurfaceHit> hits;
    for (const PreparedMesh& m : meshes)
        for (std::size_t i = 0; i < m.normals.size(); ++i)
            if (const std::optional<double> t =
                    crossing_t(ray, m.corners[3 * i], m.corners[3 * i + 1], m.corners[3 * i + 2]))
                hits.push_back(surface_hit(ray, m, i, *t));
    sort_by_t(hits);
    return hits;
}

} // namespace volfuse::reference
