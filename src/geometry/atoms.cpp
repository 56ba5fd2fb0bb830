// Spheres, sticks, bonds and element tables for molecules (see atoms.hpp).
#include "geometry/atoms.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "geometry/shapes.hpp"
#include "geometry/tubes.hpp"

namespace volfuse::geometry {
namespace {

struct Element {
    const char* symbol;
    double covalent_radius; // angstroms
    unsigned rgb;           // 0xRRGGBB
};

constexpr Element kElements[] = {
    {"H", 0.31, 0xFFFFFF}, {"C", 0.76, 0x909090}, {"N", 0.71, 0x3050F8},
    {"O", 0.66, 0xFF0D0D}, {"P", 1.07, 0xFF8000}, {"S", 1.05, 0xFFFF30},
};
constexpr Element kOther = {"", 0.77, 0xFF1493};

const Element& find_element(std::string_view symbol) {
    std::string key;
    for (char c : symbol)
        if (!std::isspace(static_cast<unsigned char>(c)))
            key += char(std::toupper(static_cast<unsigned char>(c)));
    for (const Element& e : kElements)
        if (key == e.symbol)
            return e;
    return kOther;
}

constexpr double kMinBondLength = 0.4; // angstroms; closer pairs are not bonds

} // namespace

TriangleMesh make_spheres(const std::vector<glm::dvec3>& centres, const std::vector<double>& radii,
                          int subdivisions, const std::vector<glm::vec3>& colors) {
    assert(radii.size() == centres.size() && "make_spheres(): one radius per centre");
    assert((colors.empty() || colors.size() == centres.size()) &&
           "make_spheres(): one colour per centre or none");
    const TriangleMesh unit = make_sphere(1.0, subdivisions);
    const std::size_t nv = unit.positions.size(), nt = unit.triangles.size();
    TriangleMesh mesh;
    mesh.positions.reserve(nv * centres.size());
    mesh.normals.reserve(nv * centres.size());
    mesh.triangles.reserve(nt * centres.size());
    for (std::size_t s = 0; s < centres.size(); ++s) {
        assert(radii[s] > 0 && "make_spheres(): radius must be positive");
        const auto base = unsigned(mesh.positions.size());
        for (const glm::dvec3& p : unit.positions) {
            mesh.positions.push_back(centres[s] + radii[s] * p);
            mesh.normals.push_back(glm::normalize(p));
        }
        for (const glm::uvec3& t : unit.triangles)
            mesh.triangles.push_back(t + base);
        if (!colors.empty())
            mesh.colors.insert(mesh.colors.end(), nv, colors[s]);
    }
    return mesh;
}

TriangleMesh make_cylinders(const std::vector<std::pair<glm::dvec3, glm::dvec3>>& segments,
                            double radius, int sides, const std::vector<glm::vec3>& colors) {
    assert((colors.empty() || colors.size() == segments.size()) &&
           "make_cylinders(): one colour per segment or none");
    TriangleMesh mesh;
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const std::size_t before = mesh.positions.size();
        if (append_tube(mesh, {segments[s].first, segments[s].second}, radius, sides) &&
            !colors.empty())
            mesh.colors.insert(mesh.colors.end(), mesh.positions.size() - before, colors[s]);
    }
    return mesh;
}

std::vector<std::pair<int, int>> covalent_bonds(const std::vector<glm::dvec3>& positions,
                                                const std::vector<double>& covalent_radii,
                                                double tolerance) {
    assert(covalent_radii.size() == positions.size() &&
           "covalent_bonds(): one radius per position");
    std::vector<std::pair<int, int>> bonds;
    if (positions.size() < 2)
        return bonds;
    glm::dvec3 lo = positions.front(), hi = positions.front();
    double max_radius = 0.0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        lo = glm::min(lo, positions[i]);
        hi = glm::max(hi, positions[i]);
        max_radius = std::max(max_radius, covalent_radii[i]);
    }
    // Cells at least as wide as the longest bond, so bonded atoms lie in neighbouring
    // cells; widened when the molecule spans more than 2^20 cells on an axis, so that
    // cell coordinates pack into 21 bits each.
    const glm::dvec3 extent = hi - lo;
    const double longest = std::max({extent.x, extent.y, extent.z});
    const double cell = std::max({2.0 * max_radius + tolerance, longest / double(1 << 20), 1e-6});
    auto cell_of = [&](const glm::dvec3& p) { return glm::ivec3(glm::floor((p - lo) / cell)); };
    auto key_of = [](const glm::ivec3& c) {
        return std::uint64_t(c.x) | std::uint64_t(c.y) << 21 | std::uint64_t(c.z) << 42;
    };

    std::unordered_map<std::uint64_t, std::vector<int>> cells;
    cells.reserve(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
        cells[key_of(cell_of(positions[i]))].push_back(int(i));

    for (std::size_t i = 0; i < positions.size(); ++i) {
        const glm::ivec3 c = cell_of(positions[i]);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const glm::ivec3 n = c + glm::ivec3(dx, dy, dz);
                    if (glm::any(glm::lessThan(n, glm::ivec3(0))))
                        continue;
                    const auto it = cells.find(key_of(n));
                    if (it == cells.end())
                        continue;
                    for (int j : it->second) {
                        if (std::size_t(j) <= i)
                            continue;
                        const double d = glm::length(positions[std::size_t(j)] - positions[i]);
                        if (d >= kMinBondLength &&
                            d <= covalent_radii[i] + covalent_radii[std::size_t(j)] + tolerance)
                            bonds.emplace_back(int(i), j);
                    }
                }
    }
    std::sort(bonds.begin(), bonds.end());
    return bonds;
}

double element_radius(std::string_view symbol) {
    return find_element(symbol).covalent_radius;
}

glm::vec3 element_color(std::string_view symbol) {
    const unsigned rgb = find_element(symbol).rgb;
    return glm::vec3(float((rgb >> 16) & 0xFF), float((rgb >> 8) & 0xFF), float(rgb & 0xFF)) /
           255.0f;
}

} // namespace volfuse::geometry
