// Tubes (geometry/tubes): exact area and volume of a straight tube, closedness, lines
// left out, and frames that neither twist nor flip along a helix and round hairpins.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <numbers>

#include "geometry/tubes.hpp"
#include "mesh_checks.hpp"

namespace volfuse::geometry {
namespace {

using volfuse::testing::has_unit_normals;
using volfuse::testing::is_closed;

constexpr double kPi = std::numbers::pi;

// Distance from p to the polyline, and the nearest point on it.
glm::dvec3 nearest_on_line(const std::vector<glm::dvec3>& line, const glm::dvec3& p) {
    glm::dvec3 best = line.front();
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const glm::dvec3 d = line[i + 1] - line[i];
        const double t = glm::clamp(glm::dot(p - line[i], d) / glm::dot(d, d), 0.0, 1.0);
        const glm::dvec3 q = line[i] + t * d;
        if (glm::length(p - q) < glm::length(p - best))
            best = q;
    }
    return best;
}

// Lateral triangles (those not touching a cap centre, the last two vertices) whose face
// normal does not point away from the line.
int inward_lateral_faces(const TriangleMesh& mesh, const std::vector<glm::dvec3>& line) {
    const auto first_centre = unsigned(mesh.positions.size() - 2);
    int inward = 0;
    for (const glm::uvec3& t : mesh.triangles) {
        if (t.x >= first_centre || t.y >= first_centre || t.z >= first_centre)
            continue;
        const glm::dvec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        const glm::dvec3 centroid = (a + b + c) / 3.0;
        if (glm::dot(glm::cross(b - a, c - a), centroid - nearest_on_line(line, centroid)) <= 0)
            ++inward;
    }
    return inward;
}

// Every frame orthonormal, and each normal turned from the previous by no more than the
// tangent turned (a minimal rotation turns both by the same angle; a twist or a flip
// turns the normal further).
void expect_untwisted(const std::vector<LineFrame>& frames) {
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_NEAR(glm::length(frames[i].tangent), 1.0, 1e-12) << i;
        EXPECT_NEAR(glm::length(frames[i].normal), 1.0, 1e-12) << i;
        EXPECT_NEAR(glm::dot(frames[i].tangent, frames[i].normal), 0.0, 1e-12) << i;
        if (i > 0) {
            EXPECT_GE(glm::dot(frames[i - 1].normal, frames[i].normal),
                      glm::dot(frames[i - 1].tangent, frames[i].tangent) - 1e-9)
                << "frame " << i;
        }
    }
}

TEST(Tubes, StraightTubeHasExactAreaAndVolume) {
    const double radius = 0.7, length = 9.0;
    const int sides = 12;
    const glm::dvec3 start(1, 2, 3), direction = glm::normalize(glm::dvec3(1, -2, 0.5));
    // Duplicates at both ends and in the middle are skipped: 3 rings.
    const std::vector<glm::dvec3> line = {start,
                                          start,
                                          start + 0.5 * length * direction,
                                          start + 0.5 * length * direction,
                                          start + length * direction,
                                          start + length * direction};
    const TriangleMesh mesh = make_tubes({line}, radius, sides);
    ASSERT_EQ(mesh.positions.size(), 3u * sides + 2);
    ASSERT_EQ(mesh.triangles.size(), 2u * sides * 2 + 2u * sides);
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));

    // A regular polygon inscribed in the circle: side 2 r sin(pi / n), area n/2 r^2 sin(2 pi / n).
    const double side = 2.0 * radius * std::sin(kPi / sides);
    const double polygon_area = 0.5 * sides * radius * radius * std::sin(2.0 * kPi / sides);
    const double lateral = sides * side * length;
    EXPECT_NEAR(volfuse::testing::surface_area(mesh), lateral + 2.0 * polygon_area, 1e-10);
    EXPECT_NEAR(volfuse::testing::signed_volume(mesh), polygon_area * length, 1e-10);
    // About pi r^2 L for many sides.
    const TriangleMesh fine = make_tubes({line}, radius, 256);
    EXPECT_NEAR(volfuse::testing::signed_volume(fine) / (kPi * radius * radius * length), 1.0,
                1e-3);

    // Ring vertices at the radius, their normals radial and across the axis.
    for (std::size_t v = 0; v < 3u * sides; ++v) {
        const glm::dvec3 offset = mesh.positions[v] - start;
        const glm::dvec3 radial = offset - glm::dot(offset, direction) * direction;
        EXPECT_NEAR(glm::length(radial), radius, 1e-12);
        EXPECT_NEAR(glm::dot(mesh.normals[v], radial / radius), 1.0, 1e-12);
    }
    // Collinear points: every frame the same.
    const std::vector<LineFrame> frames = transport_frames(line);
    ASSERT_EQ(frames.size(), 3u);
    for (const LineFrame& f : frames) {
        EXPECT_NEAR(glm::dot(f.tangent, direction), 1.0, 1e-15);
        EXPECT_NEAR(glm::dot(f.normal, frames[0].normal), 1.0, 1e-15);
    }
}

TEST(Tubes, LinesWithFewerThanTwoDistinctPointsAreLeftOut) {
    const glm::dvec3 p(1, 1, 1);
    const std::vector<glm::dvec3> straight = {{0, 0, 0}, {0, 0, 5}};
    const TriangleMesh alone = make_tubes({straight}, 0.5, 6);
    const TriangleMesh mixed = make_tubes({{}, {p}, {p, p, p}, straight, {p}}, 0.5, 6);
    EXPECT_EQ(mixed.positions, alone.positions);
    ASSERT_EQ(mixed.triangles.size(), alone.triangles.size());
    EXPECT_TRUE(make_tubes({{p}, {p, p}}, 0.5, 6).triangles.empty());
    // Two tubes: closed together, volumes add up.
    const TriangleMesh two = make_tubes({straight, {{3, 0, 0}, {3, 4, 0}}}, 0.5, 6);
    EXPECT_TRUE(is_closed(two));
    const double hexagon = 1.5 * std::sqrt(3.0) * 0.25;
    EXPECT_NEAR(volfuse::testing::signed_volume(two), hexagon * 9.0, 1e-10);
}

TEST(Tubes, HelixFramesFollowParallelTransport) {
    // p(u) = (a cos u, a sin u, c u) over 4 turns. Against the Frenet frame (N, B) a
    // parallel-transported normal turns by minus the torsion: phi(s) = phi0 - tau s,
    // tau = c / (a^2 + c^2), s = u sqrt(a^2 + c^2).
    const double a = 5.0, c = 0.6;
    const int n = 400;
    const double turns = 4.0, du = 2.0 * kPi * turns / n;
    std::vector<glm::dvec3> line;
    for (int i = 0; i <= n; ++i)
        line.emplace_back(a * std::cos(i * du), a * std::sin(i * du), c * i * du);
    const std::vector<LineFrame> frames = transport_frames(line);
    ASSERT_EQ(frames.size(), line.size());
    expect_untwisted(frames);

    const double w = std::sqrt(a * a + c * c);
    auto phi = [&](int i) {
        const double u = i * du;
        const glm::dvec3 normal(-std::cos(u), -std::sin(u), 0.0);
        const glm::dvec3 binormal(c * std::sin(u) / w, -c * std::cos(u) / w, a / w);
        return std::atan2(glm::dot(frames[std::size_t(i)].normal, binormal),
                          glm::dot(frames[std::size_t(i)].normal, normal));
    };
    double turned = 0.0; // unwrapped
    for (int i = 2; i < n; ++i)
        turned += std::remainder(phi(i) - phi(i - 1), 2.0 * kPi);
    const double expected = -(c / w) * (n - 3) * du; // -tau * arc length from 1 to n-1
    // The polyline's bisector tangents lean from the helix's by O(du^2): 1% covers it.
    EXPECT_NEAR(turned / expected, 1.0, 0.01) << "turned " << turned << " expected " << expected;

    const TriangleMesh mesh = make_tubes({line}, 0.4, 8);
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    EXPECT_EQ(inward_lateral_faces(mesh, line), 0);
    EXPECT_GT(volfuse::testing::signed_volume(mesh), 0.0);
}

TEST(Tubes, RoundHairpinTurnsTheNormalByHalfATurnAboutThePlaneNormal) {
    // Straight, a semicircle of radius 3 in 32 segments, straight back; tilted so that
    // the first normal is not the plane's normal. In a plane every step is a rotation
    // about the plane normal, so the last normal is the first rotated by 180 degrees.
    const glm::dmat4 tilt = glm::rotate(glm::rotate(glm::dmat4(1.0), 0.5, glm::dvec3(1, 0, 0)), 0.3,
                                        glm::dvec3(0, 1, 0));
    std::vector<glm::dvec3> planar = {{-10, -3, 0}, {-5, -3, 0}};
    for (int i = 0; i <= 32; ++i) {
        const double angle = -0.5 * kPi + kPi * i / 32.0;
        planar.emplace_back(3.0 * std::cos(angle), 3.0 * std::sin(angle), 0.0);
    }
    planar.insert(planar.end(), {{-5, 3, 0}, {-10, 3, 0}});
    std::vector<glm::dvec3> line;
    for (const glm::dvec3& p : planar)
        line.push_back(glm::dvec3(tilt * glm::dvec4(p, 1.0)));
    const glm::dvec3 axis = glm::dvec3(tilt * glm::dvec4(0, 0, 1, 0));

    const std::vector<LineFrame> frames = transport_frames(line);
    ASSERT_EQ(frames.size(), line.size());
    expect_untwisted(frames);
    const glm::dvec3 first = frames.front().normal, last = frames.back().normal;
    ASSERT_LT(std::abs(glm::dot(first, axis)), 0.99); // the test means something
    const glm::dvec3 expected = 2.0 * glm::dot(first, axis) * axis - first;
    EXPECT_NEAR(glm::length(last - expected), 0.0, 1e-9);
    EXPECT_NEAR(glm::dot(frames.back().tangent, -frames.front().tangent), 1.0, 1e-12);

    const TriangleMesh mesh = make_tubes({line}, 0.5, 10);
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    EXPECT_EQ(inward_lateral_faces(mesh, line), 0);
}

TEST(Tubes, SharpReversalTurnsAboutTheNormalWithoutFlipping) {
    // Out along +x and straight back: the turn is half a turn about the normal itself,
    // so the normal stays as it is and the tip's tangent is at right angles to the line.
    const std::vector<glm::dvec3> line = {{0, 0, 0}, {2.5, 0, 0}, {5, 0, 0}, {2, 0, 0}, {1, 0, 0}};
    const std::vector<LineFrame> frames = transport_frames(line);
    ASSERT_EQ(frames.size(), 5u);
    expect_untwisted(frames);
    for (const LineFrame& f : frames)
        EXPECT_NEAR(glm::dot(f.normal, frames[0].normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(frames[2].tangent, glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    EXPECT_NEAR(frames[3].tangent.x, -1.0, 1e-12);
    EXPECT_NEAR(frames[4].tangent.x, -1.0, 1e-12);

    const TriangleMesh mesh = make_tubes({line}, 0.3, 8);
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    for (const glm::dvec3& p : mesh.positions)
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    EXPECT_GT(volfuse::testing::signed_volume(mesh), 0.0);
}

} // namespace
} // namespace volfuse::geometry
