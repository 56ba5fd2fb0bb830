// Mesh checks for the geometry tests (see mesh_checks.hpp).
#include "mesh_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace volfuse::testing {

::testing::AssertionResult is_closed(const TriangleMesh& mesh) {
    // Directed edges as sorted keys a << 32 | b; the mesh is closed exactly when they
    // hold no repeats and equal, as a set, the same edges reversed.
    std::vector<std::uint64_t> forward, backward;
    forward.reserve(3 * mesh.triangles.size());
    backward.reserve(3 * mesh.triangles.size());
    for (const glm::uvec3& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) {
            const std::uint64_t a = t[e], b = t[(e + 1) % 3];
            forward.push_back(a << 32 | b);
            backward.push_back(b << 32 | a);
        }
    std::sort(forward.begin(), forward.end());
    std::sort(backward.begin(), backward.end());
    auto name = [](std::uint64_t k) {
        return std::to_string(k >> 32) + " -> " + std::to_string(k & 0xFFFFFFFFu);
    };
    const auto repeat = std::adjacent_find(forward.begin(), forward.end());
    if (repeat != forward.end())
        return ::testing::AssertionFailure() << "edge " << name(*repeat) << " used twice (of "
                                             << mesh.triangles.size() << " triangles)";
    const auto [f, b] = std::mismatch(forward.begin(), forward.end(), backward.begin());
    if (f != forward.end())
        return ::testing::AssertionFailure()
               << "edge " << name(std::min(*f, *b)) << " has no reverse (of "
               << mesh.triangles.size() << " triangles)";
    return ::testing::AssertionSuccess();
}

double signed_volume(const TriangleMesh& mesh) {
    double six_v = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        six_v +=
            glm::dot(mesh.positions[t.x], glm::cross(mesh.positions[t.y], mesh.positions[t.z]));
    return six_v / 6.0;
}

double surface_area(const TriangleMesh& mesh) {
    double area = 0.0;
    for (const glm::uvec3& t : mesh.triangles)
        area += 0.5 * glm::length(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                             mesh.positions[t.z] - mesh.positions[t.x]));
    return area;
}

double mean_normal_agreement(const TriangleMesh& mesh) {
    double sum = 0.0;
    std::size_t count = 0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                        mesh.positions[t.z] - mesh.positions[t.x]);
        const double length = glm::length(n);
        if (!(length > 0.0))
            continue;
        for (int v = 0; v < 3; ++v)
            sum += glm::dot(n / length, mesh.normals[t[v]]);
        count += 3;
    }
    return count ? sum / double(count) : 0.0;
}

::testing::AssertionResult has_unit_normals(const TriangleMesh& mesh) {
    if (mesh.normals.size() != mesh.positions.size())
        return ::testing::AssertionFailure()
               << mesh.normals.size() << " normals for " << mesh.positions.size() << " positions";
    for (std::size_t v = 0; v < mesh.normals.size(); ++v)
        if (!(std::abs(glm::length(mesh.normals[v]) - 1.0) <= 1e-9))
            return ::testing::AssertionFailure()
                   << "normal " << v << " has length " << glm::length(mesh.normals[v]);
    return ::testing::AssertionSuccess();
}

} // namespace volfuse::testing
