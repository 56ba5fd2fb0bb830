// Atoms (geometry/atoms): sphere and stick meshes, bonds from covalent radii (water,
// benzene, far and overlapping atoms, a random cloud against all pairs) and the
// element tables.
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

#include "geometry/atoms.hpp"
#include "geometry/shapes.hpp"
#include "mesh_checks.hpp"

namespace volfuse::geometry {
namespace {

using volfuse::testing::has_unit_normals;
using volfuse::testing::is_closed;
using volfuse::testing::signed_volume;

constexpr double kPi = std::numbers::pi;
using Bonds = std::vector<std::pair<int, int>>;

TEST(Atoms, SpheresShareOneTemplateAndAddUpTheirVolumes) {
    const std::vector<glm::dvec3> centres = {{0, 0, 0}, {10, 0, 0}, {0, -7, 3}};
    const std::vector<double> radii = {1.0, 2.0, 0.5};
    const std::vector<glm::vec3> colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const TriangleMesh unit = make_sphere(1.0, 3);
    const TriangleMesh mesh = make_spheres(centres, radii, 3, colors);
    ASSERT_EQ(mesh.positions.size(), 3 * unit.positions.size());
    ASSERT_EQ(mesh.triangles.size(), 3 * unit.triangles.size());
    ASSERT_EQ(mesh.colors.size(), mesh.positions.size());
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const std::size_t s = v / unit.positions.size();
        const glm::dvec3 offset = mesh.positions[v] - centres[s];
        EXPECT_NEAR(glm::length(offset), radii[s], 1e-12);
        EXPECT_NEAR(glm::dot(mesh.normals[v], offset / radii[s]), 1.0, 1e-12);
        EXPECT_EQ(mesh.colors[v], colors[s]);
    }
    // Volume scales with r^3 (the translation does not change it) ...
    const double unit_volume = signed_volume(unit);
    EXPECT_NEAR(signed_volume(mesh), unit_volume * (1.0 + 8.0 + 0.125), 1e-9);
    // ... and the 1280-face icosphere, its vertices on the sphere and its faces inside,
    // holds a little less than the ball (measured 0.9914).
    EXPECT_GT(unit_volume / (4.0 / 3.0 * kPi), 0.99);
    EXPECT_LT(unit_volume / (4.0 / 3.0 * kPi), 1.0);
    EXPECT_TRUE(make_spheres({}, {}, 2).positions.empty());
}

TEST(Atoms, CylindersAreClosedTubesBetweenTheirEnds) {
    const std::vector<std::pair<glm::dvec3, glm::dvec3>> segments = {
        {{0, 0, 0}, {0, 0, 3}}, {{1, 1, 1}, {1, 1, 1}}, {{5, 0, 0}, {5, 4, 0}}};
    const std::vector<glm::vec3> colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const TriangleMesh mesh = make_cylinders(segments, 0.25, 16, colors);
    // The zero-length segment is left out: 2 cylinders of 2 rings and 2 cap centres.
    ASSERT_EQ(mesh.positions.size(), 2u * (2 * 16 + 2));
    ASSERT_EQ(mesh.colors.size(), mesh.positions.size());
    EXPECT_EQ(mesh.colors.front(), colors[0]);
    EXPECT_EQ(mesh.colors.back(), colors[2]);
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    const double polygon = 0.5 * 16 * 0.25 * 0.25 * std::sin(2.0 * kPi / 16);
    EXPECT_NEAR(signed_volume(mesh), polygon * (3.0 + 4.0), 1e-10);
}

TEST(Atoms, WaterHasTwoBonds) {
    // O-H 0.9572 A at 104.52 degrees; H-H 1.51 A is no bond (0.31 + 0.31 + 0.45 = 1.07).
    const double angle = 104.52 * kPi / 180.0, oh = 0.9572;
    const std::vector<glm::dvec3> atoms = {
        {0, 0, 0}, {oh, 0, 0}, {oh * std::cos(angle), oh * std::sin(angle), 0}};
    const std::vector<double> radii = {element_radius("O"), element_radius("H"),
                                       element_radius("H")};
    EXPECT_EQ(covalent_bonds(atoms, radii), (Bonds{{0, 1}, {0, 2}}));
}

TEST(Atoms, BenzeneHasSixRingAndSixHydrogenBonds) {
    // C-C 1.39 A (a regular hexagon: ring radius 1.39), C-H 1.09 A outward.
    std::vector<glm::dvec3> atoms;
    std::vector<double> radii;
    for (int i = 0; i < 6; ++i) {
        const glm::dvec3 u(std::cos(i * kPi / 3), std::sin(i * kPi / 3), 0.0);
        atoms.push_back(1.39 * u);
        radii.push_back(element_radius("C"));
    }
    for (int i = 0; i < 6; ++i) {
        const glm::dvec3 u(std::cos(i * kPi / 3), std::sin(i * kPi / 3), 0.0);
        atoms.push_back((1.39 + 1.09) * u);
        radii.push_back(element_radius("H"));
    }
    Bonds expected;
    for (int i = 0; i < 6; ++i) {
        expected.push_back(std::minmax(i, (i + 1) % 6)); // C-C
        expected.emplace_back(i, 6 + i);                 // C-H
    }
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(covalent_bonds(atoms, radii), expected);
}

TEST(Atoms, NoBondsBetweenFarOrCoincidentAtoms) {
    const double c = element_radius("C");
    EXPECT_TRUE(covalent_bonds({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}}, {c, c, c}).empty());
    EXPECT_TRUE(covalent_bonds({{0, 0, 0}, {0.2, 0, 0}}, {c, c}).empty());
    EXPECT_TRUE(covalent_bonds({{0, 0, 0}}, {c}).empty());
    // Just inside and just outside r_i + r_j + tolerance.
    EXPECT_EQ(covalent_bonds({{0, 0, 0}, {1.96, 0, 0}}, {c, c}).size(), 1u);
    EXPECT_TRUE(covalent_bonds({{0, 0, 0}, {1.98, 0, 0}}, {c, c}).empty());
    // Atoms far apart on one axis (the grid widens its cells) still bond with neighbours.
    EXPECT_EQ(
        covalent_bonds({{0, 0, 0}, {1.5, 0, 0}, {1e7, 0, 0}, {1e7 + 1.5, 0, 0}}, {c, c, c, c}),
        (Bonds{{0, 1}, {2, 3}}));
}

TEST(Atoms, GridFindsTheSameBondsAsAllPairs) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-15.0, 15.0);
    const char* symbols[] = {"H", "C", "N", "O", "S", "P"};
    std::vector<glm::dvec3> atoms;
    std::vector<double> radii;
    for (int i = 0; i < 3000; ++i) {
        atoms.emplace_back(coordinate(random), coordinate(random), coordinate(random));
        radii.push_back(element_radius(symbols[i % 6]));
    }
    Bonds expected;
    for (int i = 0; i < int(atoms.size()); ++i)
        for (int j = i + 1; j < int(atoms.size()); ++j) {
            const double d = glm::length(atoms[std::size_t(i)] - atoms[std::size_t(j)]);
            if (d >= 0.4 && d <= radii[std::size_t(i)] + radii[std::size_t(j)] + 0.45)
                expected.emplace_back(i, j);
        }
    ASSERT_GT(expected.size(), 100u); // the cloud is dense enough to mean something
    EXPECT_EQ(covalent_bonds(atoms, radii), expected);
}

TEST(Atoms, ElementTables) {
    EXPECT_DOUBLE_EQ(element_radius("H"), 0.31);
    EXPECT_DOUBLE_EQ(element_radius(" C"), 0.76);
    EXPECT_DOUBLE_EQ(element_radius("n"), 0.71);
    EXPECT_DOUBLE_EQ(element_radius("O "), 0.66);
    EXPECT_DOUBLE_EQ(element_radius("S"), 1.05);
    EXPECT_DOUBLE_EQ(element_radius("P"), 1.07);
    EXPECT_DOUBLE_EQ(element_radius("FE"), 0.77);
    EXPECT_DOUBLE_EQ(element_radius(""), 0.77);
    EXPECT_EQ(element_color("H"), glm::vec3(1.0f));
    EXPECT_EQ(element_color("o"), glm::vec3(1.0f, 13.0f / 255.0f, 13.0f / 255.0f));
    EXPECT_EQ(element_color("C"), glm::vec3(144.0f / 255.0f));
    EXPECT_GT(element_color("N").b, 0.9f);
    EXPECT_EQ(element_color("Xx"), element_color("Zn")); // the default
    EXPECT_NE(element_color("Xx"), element_color("C"));
}

} // namespace
} // namespace volfuse::geometry
