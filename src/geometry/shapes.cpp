// Closed convex shapes (see shapes.hpp).
#include "geometry/shapes.hpp"

#include <cassert>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace volfuse::geometry {

TriangleMesh make_box(const glm::dvec3& size) {
    assert(size.x > 0 && size.y > 0 && size.z > 0 && "make_box(): size must be positive");
    TriangleMesh m;
    const glm::dvec3 h = 0.5 * size;
    for (int c = 0; c < 8; ++c) // bit 0: +x, bit 1: +y, bit 2: +z
        m.positions.emplace_back((c & 1) ? h.x : -h.x, (c & 2) ? h.y : -h.y, (c & 4) ? h.z : -h.z);
    // Each face as a quad (a, b, c, d), counter-clockwise seen from outside.
    const unsigned quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads) {
        m.triangles.emplace_back(q[0], q[1], q[2]);
        m.triangles.emplace_back(q[0], q[2], q[3]);
    }
    return m;
}

TriangleMesh make_cylinder(double radius, double length, int segments) {
    assert(radius > 0 && length > 0 && segments >= 3 && "make_cylinder(): bad parameters");
    TriangleMesh m;
    const auto n = unsigned(segments);
    for (unsigned i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * double(i) / double(n);
        m.positions.emplace_back(radius * std::cos(a), radius * std::sin(a), -0.5 * length);
        m.positions.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.5 * length);
    }
    const unsigned bottom = 2 * n, top = 2 * n + 1;
    m.positions.emplace_back(0.0, 0.0, -0.5 * length);
    m.positions.emplace_back(0.0, 0.0, 0.5 * length);
    for (unsigned i = 0; i < n; ++i) {
        const unsigned j = (i + 1) % n;
        const unsigned b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
        m.triangles.emplace_back(b0, b1, t1);
        m.triangles.emplace_back(b0, t1, t0);
        m.triangles.emplace_back(bottom, b1, b0);
        m.triangles.emplace_back(top, t0, t1);
    }
    return m;
}

TriangleMesh make_sphere(double radius, int subdivisions) {
    assert(radius > 0 && subdivisions >= 0 && subdivisions <= 6 && "make_sphere(): bad parameters");
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleMesh m;
    for (const glm::dvec3& p :
         {glm::dvec3(-1, g, 0), glm::dvec3(1, g, 0), glm::dvec3(-1, -g, 0), glm::dvec3(1, -g, 0),
          glm::dvec3(0, -1, g), glm::dvec3(0, 1, g), glm::dvec3(0, -1, -g), glm::dvec3(0, 1, -g),
          glm::dvec3(g, 0, -1), glm::dvec3(g, 0, 1), glm::dvec3(-g, 0, -1), glm::dvec3(-g, 0, 1)})
        m.positions.push_back(glm::normalize(p));
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<unsigned, unsigned>, unsigned> midpoints;
        auto midpoint = [&](unsigned a, unsigned b) {
            const auto key = std::minmax(a, b);
            auto [it, inserted] = midpoints.try_emplace(key, unsigned(m.positions.size()));
            if (inserted)
                m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
            return it->second;
        };
        std::vector<glm::uvec3> finer;
        for (const glm::uvec3& t : m.triangles) {
            const unsigned ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z),
                           ca = midpoint(t.z, t.x);
            finer.insert(finer.end(), {{t.x, ab, ca}, {t.y, bc, ab}, {t.z, ca, bc}, {ab, bc, ca}});
        }
        m.triangles = std::move(finer);
    }
    for (glm::dvec3& p : m.positions)
        p *= radius;
    return m;
}

} // namespace volfuse::geometry
