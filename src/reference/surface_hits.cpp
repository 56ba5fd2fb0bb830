// Ray/mesh crossings for the reference (see surface_hits.hpp).
#include "reference/surface_hits.hpp"

#include <algorithm>
#include <cmath>

#include <volfuse/shading.hpp>

namespace volfuse::reference {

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
    return p;
}

std::vector<SurfaceHit> intersect_surfaces(const Ray& ray,
                                           const std::vector<PreparedMesh>& meshes) {
    std::vector<SurfaceHit> hits;
    for (const PreparedMesh& m : meshes) {
        const SceneMesh& mesh = *m.mesh;
        for (std::size_t i = 0; i < m.normals.size(); ++i) {
            // Moller-Trumbore, edges inclusive.
            const glm::dvec3& a = m.corners[3 * i];
            const glm::dvec3 e1 = m.corners[3 * i + 1] - a, e2 = m.corners[3 * i + 2] - a;
            const glm::dvec3 p = glm::cross(ray.dir, e2);
            const double det = glm::dot(e1, p);
            if (det == 0.0 || !std::isfinite(det))
                continue;
            const glm::dvec3 s = ray.origin - a;
            const double u = glm::dot(s, p) / det;
            if (u < 0.0 || u > 1.0)
                continue;
            const glm::dvec3 q = glm::cross(s, e1);
            const double v = glm::dot(ray.dir, q) / det;
            if (v < 0.0 || u + v > 1.0)
                continue;
            const double t = glm::dot(e2, q) / det;
            if (!(t > 0.0))
                continue;
            const glm::dvec3 rgb = shade(mesh.shading, mesh.color, m.normals[i], -ray.dir);
            hits.push_back({t, glm::dvec4(mesh.opacity * (mesh.shading.enabled ? rgb : mesh.color),
                                          mesh.opacity)});
        }
    }
    std::stable_sort(hits.begin(), hits.end(),
                     [](const SurfaceHit& x, const SurfaceHit& y) { return x.t < y.t; });
    return hits;
}

} // namespace volfuse::reference
