// Protein ribbons: the secondary-structure rule on ideal geometry, and the ribbon mesh
// (closed, outward, flat where it should be).
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include "geometry/ribbon.hpp"
#include "mesh_checks.hpp"

namespace volfuse::testing {
namespace {

using geometry::BackboneResidue;
using geometry::Secondary;

// An ideal alpha helix: radius 2.3 Å, rise 1.5 Å and 100 degrees per residue.
std::vector<glm::dvec3> alpha_helix(int n) {
    std::vector<glm::dvec3> ca;
    for (int i = 0; i < n; ++i) {
        const double a = glm::radians(100.0 * i);
        ca.emplace_back(2.3 * std::cos(a), 2.3 * std::sin(a), 1.5 * i);
    }
    return ca;
}

// An extended strand: a zigzag with 3.8 Å between C-alphas, about 6.7 Å from i to i+2.
std::vector<glm::dvec3> strand(int n) {
    std::vector<glm::dvec3> ca;
    for (int i = 0; i < n; ++i)
        ca.emplace_back(3.35 * i, (i % 2) ? 1.0 : -1.0, 0.0);
    return ca;
}

TEST(Ribbon, GuessesHelixAndStrand) {
    for (Secondary s : geometry::guess_secondary(alpha_helix(12)))
        EXPECT_EQ(s, Secondary::Helix);
    const std::vector<Secondary> st = geometry::guess_secondary(strand(8));
    for (Secondary s : st)
        EXPECT_EQ(s, Secondary::Sheet);
    // A square walk, 3.8 Å sides, is neither: i to i+2 is 5.37 Å, i to i+3 is 3.8 Å.
    std::vector<glm::dvec3> square;
    for (int i = 0; i < 10; ++i) {
        const int k = i % 4;
        square.emplace_back((k == 1 || k == 2) ? 3.8 : 0.0, (k >= 2) ? 3.8 : 0.0, 0.1 * i);
    }
    for (Secondary s : geometry::guess_secondary(square))
        EXPECT_EQ(s, Secondary::Coil);
}

TEST(Ribbon, ClosedOutwardAndFlatInHelices) {
    std::vector<BackboneResidue> chain;
    const std::vector<glm::dvec3> ca = alpha_helix(16);
    for (std::size_t i = 0; i < ca.size(); ++i)
        chain.push_back({ca[i], std::nullopt, i < 3 ? Secondary::Coil : Secondary::Helix});
    const TriangleMesh m = geometry::make_ribbon(chain);
    ASSERT_FALSE(m.triangles.empty());
    EXPECT_TRUE(is_closed(m));
    EXPECT_GT(signed_volume(m), 0.0);
    EXPECT_TRUE(has_unit_normals(m));
    EXPECT_GT(mean_normal_agreement(m), 0.8);
    // Every vertex lies within the helix half-width (1.1 Å) of the C-alpha trace, plus
    // the spline's bulge off the chords (under 1 Å on this helix).
    double farthest = 0.0;
    for (const glm::dvec3& p : m.positions) {
        double nearest = 1e30;
        for (std::size_t i = 0; i + 1 < ca.size(); ++i) {
            const glm::dvec3 d = ca[i + 1] - ca[i];
            const double t = glm::clamp(glm::dot(p - ca[i], d) / glm::dot(d, d), 0.0, 1.0);
            nearest = std::min(nearest, glm::distance(p, ca[i] + t * d));
        }
        farthest = std::max(farthest, nearest);
    }
    EXPECT_LT(farthest, 2.1);
    EXPECT_GT(farthest, 1.0); // and it is wide: the flat side reaches out
}

TEST(Ribbon, FollowsCarbonylsWithoutFlipping) {
    // A straight strand whose carbonyls alternate sides, as in real strands: the flat
    // side keeps one orientation (sign-consistent), so the mesh stays closed and outward.
    std::vector<BackboneResidue> chain;
    const std::vector<glm::dvec3> ca = strand(10);
    for (std::size_t i = 0; i < ca.size(); ++i)
        chain.push_back({ca[i], ca[i] + glm::dvec3(0, 0, (i % 2) ? 1.2 : -1.2), Secondary::Sheet});
    const TriangleMesh m = geometry::make_ribbon(chain);
    EXPECT_TRUE(is_closed(m));
    EXPECT_GT(signed_volume(m), 0.0);
}

TEST(Ribbon, TooShortOrDegenerateGivesNothing) {
    EXPECT_TRUE(geometry::make_ribbon({}).triangles.empty());
    EXPECT_TRUE(geometry::make_ribbon({{glm::dvec3(1.0), std::nullopt, Secondary::Coil}})
                    .triangles.empty());
    EXPECT_TRUE(geometry::make_ribbon({{glm::dvec3(1.0), std::nullopt, Secondary::Coil},
                                       {glm::dvec3(1.0), std::nullopt, Secondary::Coil}})
                    .triangles.empty());
}

} // namespace
} // namespace volfuse::testing
