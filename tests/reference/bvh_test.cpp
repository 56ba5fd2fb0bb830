// The reference's triangle BVH against testing every triangle: on random triangle soups,
// grazing rays, shared edges and vertices, degenerate triangles, empty scenes and the
// Stanford bunny (data/cgal), the BVH finds the same crossings (count, t to the bit,
// order) as brute force, and intersect_surfaces() the same events (t and rgba) as
// intersect_surfaces_brute_force(). The bunny test prints the time per ray of both.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <volfuse/mesh.hpp>

#include "reference/bvh.hpp"
#include "reference/surface_hits.hpp"
#include "testing.hpp"

namespace volfuse::reference {
namespace {

using Corners = std::vector<glm::dvec3>;

// Every triangle tested in order, sorted by (t, triangle): what the BVH must return.
std::vector<TriangleCrossing> brute_force(const Ray& ray, const Corners& corners) {
    std::vector<TriangleCrossing> out;
    for (std::size_t i = 0; i < corners.size() / 3; ++i)
        if (const std::optional<double> t =
                crossing_t(ray, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]))
            out.push_back({*t, std::uint32_t(i)});
    std::stable_sort(
        out.begin(), out.end(),
        [](const TriangleCrossing& x, const TriangleCrossing& y) { return x.t < y.t; });
    return out;
}

// Moller-Trumbore as the reference had it before the BVH (only det == 0 rejected).
std::optional<double> plain_moller_trumbore(const Ray& ray, const glm::dvec3& a,
                                            const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(ray.dir, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0 || !std::isfinite(det))
        return std::nullopt;
    const glm::dvec3 s = ray.origin - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0.0 || u > 1.0)
        return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.dir, q) / det;
    if (v < 0.0 || u + v > 1.0)
        return std::nullopt;
    const double t = glm::dot(e2, q) / det;
    if (!(t > 0.0))
        return std::nullopt;
    return t;
}

// Asserts that the BVH returns exactly the brute force's crossings; returns their count.
std::size_t expect_same(const TriangleBvh& bvh, const Corners& corners, const Ray& ray) {
    const std::vector<TriangleCrossing> expected = brute_force(ray, corners);
    const std::vector<TriangleCrossing> actual = bvh.intersect_all(ray);
    EXPECT_EQ(actual.size(), expected.size())
        << "ray origin (" << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z
        << ") dir (" << ray.dir.x << ", " << ray.dir.y << ", " << ray.dir.z << ")";
    for (std::size_t i = 0; i < std::min(actual.size(), expected.size()); ++i) {
        EXPECT_EQ(actual[i].t, expected[i].t) << "crossing " << i; // == on finite t > 0: same bits
        EXPECT_EQ(actual[i].triangle, expected[i].triangle) << "crossing " << i;
    }
    return expected.size();
}

class Random {
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<>(lo, hi)(engine_);
    }
    glm::dvec3 point(double lo, double hi) {
        return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
    }
    glm::dvec3 unit() {
        for (;;) {
            const glm::dvec3 v = point(-1.0, 1.0);
            const double len = glm::length(v);
            if (len > 1e-3 && len <= 1.0)
                return v / len;
        }
    }
    // A point of triangle i of `corners` (barycentric coordinates in [-margin, 1 + margin]).
    glm::dvec3 on_triangle(const Corners& corners, std::size_t i, double margin = 0.0) {
        double u = uniform(-margin, 1.0 + margin), v = uniform(-margin, 1.0 + margin);
        if (u + v > 1.0) {
            u = 1.0 - u;
            v = 1.0 - v;
        }
        return corners[3 * i] + u * (corners[3 * i + 1] - corners[3 * i]) +
               v * (corners[3 * i + 2] - corners[3 * i]);
    }
    std::size_t index(std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(engine_);
    }

private:
    std::mt19937_64 engine_;
};

Ray ray_towards(const glm::dvec3& origin, const glm::dvec3& target) {
    return {origin, glm::normalize(target - origin)};
}

// n triangles with corners in [-1, 1]^3, edge lengths spread over three decades.
Corners random_soup(Random& random, std::size_t n) {
    Corners corners;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 centre = random.point(-1.0, 1.0);
        const double size = std::pow(10.0, random.uniform(-3.0, 0.0));
        for (int k = 0; k < 3; ++k)
            corners.push_back(centre + size * random.point(-0.5, 0.5));
    }
    return corners;
}

TEST(TriangleBvh, RandomSoupsGiveTheBruteForceCrossings) {
    Random random(1);
    for (const std::size_t n : {1u, 5u, 37u, 2000u}) {
        const Corners corners = random_soup(random, n);
        const TriangleBvh bvh(corners);
        EXPECT_EQ(bvh.triangle_count(), n);
        EXPECT_LE(bvh.largest_leaf(), TriangleBvh::kMaxLeafTriangles);
        std::size_t found = 0;
        for (int r = 0; r < 2000; ++r) {
            // Half from outside the soup's box, half from inside; half aimed at a triangle.
            const glm::dvec3 origin = r % 2 ? 3.0 * random.unit() : random.point(-1.0, 1.0);
            const Ray ray =
                r % 4 < 2 ? Ray{origin, random.unit()}
                          : ray_towards(origin, random.on_triangle(corners, random.index(n), 0.05));
            found += expect_same(bvh, corners, ray);
        }
        // Most of the 1000 aimed rays find their triangle (the soup is not empty of hits).
        EXPECT_GT(found, 700u) << n << " triangles";
    }
}

TEST(TriangleBvh, AxisParallelRaysGiveTheBruteForceCrossings) {
    Random random(2);
    const Corners corners = random_soup(random, 500);
    const TriangleBvh bvh(corners);
    std::size_t found = 0;
    for (int r = 0; r < 1500; ++r) {
        // Directions with one or two zero components, through triangle points.
        glm::dvec3 dir = random.unit();
        dir[r % 3] = 0.0;
        if (r % 2)
            dir[(r + 1) % 3] = 0.0;
        dir = glm::normalize(dir);
        const glm::dvec3 target = random.on_triangle(corners, random.index(500), 0.05);
        found += expect_same(bvh, corners, {target - 2.5 * dir, dir});
    }
    EXPECT_GT(found, 1000u);
}

TEST(TriangleBvh, CrossingTestAgreesWithPlainMollerTrumboreOnGenericRays) {
    // The determinant threshold only drops rays within ~1e-7 radians of a plane: on
    // random rays crossing_t() is the reference's old test, to the bit.
    Random random(3);
    const Corners corners = random_soup(random, 300);
    std::size_t hits = 0;
    for (int r = 0; r < 3000; ++r) {
        const Ray ray = ray_towards(3.0 * random.unit(), random.on_triangle(corners, r % 300, 0.1));
        for (std::size_t i = 0; i < 300; ++i) {
            const std::optional<double> a =
                crossing_t(ray, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]);
            const std::optional<double> b =
                plain_moller_trumbore(ray, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2]);
            ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r << " triangle " << i;
            if (a) {
                EXPECT_EQ(*a, *b);
                ++hits;
            }
        }
    }
    EXPECT_GT(hits, 2000u);
}

TEST(TriangleBvh, GrazingRaysGiveTheBruteForceCrossings) {
    // Rays within 1e-20 .. 1e-2 radians of a triangle's plane, passing within 1e-20 .. 1e-4
    // of it, near the triangle or (a quarter) in its plane beside it: where Moller-Trumbore's
    // rounding is largest. Without the determinant threshold, plain Moller-Trumbore accepts
    // some of these far from the triangle, and no box padding would find them.
    Random random(4);
    const Corners corners = random_soup(random, 400);
    const TriangleBvh bvh(corners);
    std::size_t found = 0;
    for (int r = 0; r < 8000; ++r) {
        const std::size_t i = random.index(400);
        const glm::dvec3 a = corners[3 * i], b = corners[3 * i + 1], c = corners[3 * i + 2];
        const glm::dvec3 normal = glm::normalize(glm::cross(b - a, c - a));
        const glm::dvec3 in_plane = glm::normalize(glm::cross(normal, random.unit()));
        const double angle = std::pow(10.0, random.uniform(-20.0, -2.0));
        const double height = std::pow(10.0, random.uniform(-20.0, -4.0));
        const double side = r % 2 ? 1.0 : -1.0;
        const glm::dvec3 dir =
            glm::normalize(std::cos(angle) * in_plane + side * std::sin(angle) * normal);
        const glm::dvec3 target =
            random.on_triangle(corners, i, r % 4 == 0 ? 3.0 : 0.01) + side * height * normal;
        found += expect_same(bvh, corners, {target - random.uniform(0.1, 3.0) * dir, dir});
    }
    EXPECT_GT(found, 1000u);
}

TEST(TriangleBvh, SharedEdgesAndVerticesCountOncePerTriangle) {
    // A 4 x 4 vertex grid at z = 0, each unit square cut along its (i, j)-(i+1, j+1)
    // diagonal. Straight down the arithmetic is exact, so the inclusive edge test gives an
    // interior vertex to its 6 triangles, an edge point to its 2, an inner point to 1.
    Corners corners;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            const glm::dvec3 p00(i, j, 0), p10(i + 1, j, 0), p01(i, j + 1, 0), p11(i + 1, j + 1, 0);
            corners.insert(corners.end(), {p00, p10, p11, p00, p11, p01});
        }
    const TriangleBvh bvh(corners);
    const glm::dvec3 down(0.0, 0.0, -1.0);
    EXPECT_EQ(expect_same(bvh, corners, {{1.0, 1.0, 5.0}, down}), 6u);
    EXPECT_EQ(expect_same(bvh, corners, {{2.0, 1.0, 5.0}, down}), 6u);
    EXPECT_EQ(expect_same(bvh, corners, {{1.5, 1.0, 5.0}, down}), 2u); // horizontal edge
    EXPECT_EQ(expect_same(bvh, corners, {{1.0, 1.5, 5.0}, down}), 2u); // vertical edge
    EXPECT_EQ(expect_same(bvh, corners, {{1.5, 1.5, 5.0}, down}), 2u); // diagonal
    EXPECT_EQ(expect_same(bvh, corners, {{1.75, 1.25, 5.0}, down}), 1u);
    EXPECT_EQ(expect_same(bvh, corners, {{0.0, 0.0, 5.0}, down}), 2u); // grid corner, on the cut
    EXPECT_EQ(expect_same(bvh, corners, {{3.0, 0.0, 5.0}, down}), 1u); // grid corner
    EXPECT_EQ(expect_same(bvh, corners, {{3.5, 0.5, 5.0}, down}), 0u); // beside the grid
    EXPECT_EQ(bvh.intersect_all({{1.0, 1.0, 5.0}, down}).front().t, 5.0);
    // The same grid turned and moved (inexact arithmetic): every vertex and edge midpoint
    // from oblique rays gives what brute force gives (rounding decides, the same way).
    const glm::dmat4 m = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, -2.0, 7.0)),
                                     0.7, glm::normalize(glm::dvec3(1.0, 2.0, 3.0)));
    Corners turned;
    for (const glm::dvec3& p : corners)
        turned.push_back(glm::dvec3(m * glm::dvec4(p, 1.0)));
    const TriangleBvh turned_bvh(turned);
    Random random(5);
    std::size_t found = 0;
    for (std::size_t k = 0; k < turned.size(); ++k) {
        const glm::dvec3 target = k % 3 == 2 ? turned[k] : 0.5 * (turned[k] + turned[k + 1]);
        for (int r = 0; r < 4; ++r)
            found += expect_same(
                turned_bvh, turned,
                ray_towards(glm::dvec3(m * glm::dvec4(1.5, 1.5, 0.0, 1.0)) + 4.0 * random.unit(),
                            target));
    }
    EXPECT_GT(found, turned.size() * 4); // vertices and edges meet several triangles
}

// The triangles a ray crosses, in the order returned.
std::vector<std::uint32_t> triangles_crossed(const TriangleBvh& bvh, const Ray& ray) {
    std::vector<std::uint32_t> ids;
    for (const TriangleCrossing& c : bvh.intersect_all(ray))
        ids.push_back(c.triangle);
    return ids;
}

TEST(TriangleBvh, DegenerateTrianglesAreLeftOutOrGiveTheBruteForceCrossings) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const glm::dvec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0), c(0.0, 1.0, 0.0);
    const std::vector<std::array<glm::dvec3, 3>> triangles = {
        {a, b, c},                                                     // 0: fine, z = 0
        {a, a, c},                                                     // 1: e1 = 0
        {a, b, a},                                                     // 2: e2 = 0
        {a, a, a},                                                     // 3: a point
        {a, b, glm::dvec3(2.0, 0.0, 0.0)},                             // 4: collinear, exact
        {glm::dvec3(0.1, 0.2, 0.3), {0.4, 0.5, 0.6}, {0.7, 0.8, 0.9}}, // 5: collinear, rounded
        {a, glm::dvec3(inf, 0.0, 0.0), c},                             // 6: infinite corner
        {glm::dvec3(nan, 0.0, 0.0), b, c},                             // 7: NaN corner
        {glm::dvec3(-1e308, 0.0, 0.0), {1e308, 0.0, 0.0}, c},          // 8: e1 overflows
        // 9: a needle, angle 1e-12 at a: crossing_t() rejects every ray (too ill-conditioned)
        {glm::dvec3(0.0, 0.0, 1.0), {1.0, 0.0, 1.0}, {1.0, 1e-12, 1.0}},
        // 10: as thin, but a right angle at a: crossed like any other triangle
        {glm::dvec3(0.0, 0.0, 2.0), {1.0, 0.0, 2.0}, {0.0, 1e-12, 2.0}},
    };
    Corners corners;
    for (const auto& t : triangles)
        corners.insert(corners.end(), t.begin(), t.end());
    const TriangleBvh bvh(corners);
    EXPECT_EQ(bvh.triangle_count(), 5u); // 1, 2, 3, 6, 7, 8 can never cross a ray
    const glm::dvec3 down(0.0, 0.0, -1.0);
    EXPECT_EQ(expect_same(bvh, corners, {{0.2, 0.2, 5.0}, down}), 1u);
    EXPECT_EQ(bvh.intersect_all({{0.2, 0.2, 5.0}, down}).front().t, 5.0);
    // Along the x axis at y = 0: the edges of 0, 9 and 10; 4 lies on it too, with no area.
    EXPECT_EQ(expect_same(bvh, corners, {{0.5, 0.0, 5.0}, down}), 2u);
    EXPECT_EQ(triangles_crossed(bvh, {{0.5, 0.0, 5.0}, down}), (std::vector<std::uint32_t>{10, 0}));
    // Through a point of the rounded collinear triangle 5, then through 0.
    EXPECT_EQ(expect_same(bvh, corners, ray_towards({0.3, 0.7, 2.0}, {0.4, 0.5, 0.6})), 1u);
    EXPECT_EQ(triangles_crossed(bvh, ray_towards({0.3, 0.7, 2.0}, {0.4, 0.5, 0.6})),
              std::vector<std::uint32_t>{0});
    Random random(6);
    for (int r = 0; r < 500; ++r)
        expect_same(bvh, corners, ray_towards(2.0 * random.unit(), random.point(-0.1, 1.1)));
}

TEST(TriangleBvh, EmptyScenesFindNothing) {
    const Ray ray{{0.0, 0.0, 5.0}, {0.0, 0.0, -1.0}};
    EXPECT_TRUE(TriangleBvh().intersect_all(ray).empty());
    const TriangleBvh empty{Corners{}};
    EXPECT_EQ(empty.node_count(), 0u);
    EXPECT_EQ(empty.depth(), 0u);
    EXPECT_TRUE(empty.intersect_all(ray).empty());
    EXPECT_TRUE(intersect_surfaces(ray, {}).empty());
    SceneMesh mesh;
    mesh.mesh = std::make_shared<TriangleMesh>();
    const std::vector<PreparedMesh> meshes = {prepare_mesh(mesh)};
    EXPECT_TRUE(intersect_surfaces(ray, meshes).empty());
}

TEST(TriangleBvh, CoincidentAndExponentiallySpacedTrianglesStayShallow) {
    // 100 copies of one triangle (no centroid spread) and 600 triangles at x = 1.05^k:
    // the build halves or falls back to median splits; the traversal stack holds.
    Corners corners;
    for (int i = 0; i < 100; ++i)
        corners.insert(corners.end(), {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}});
    for (int k = 0; k < 600; ++k) {
        const double x = std::pow(1.05, k);
        corners.insert(corners.end(), {{x, 0.0, 0.0}, {x, 1.0, 0.0}, {x, 0.0, 1.0}});
    }
    const TriangleBvh bvh(corners);
    EXPECT_LE(bvh.largest_leaf(), TriangleBvh::kMaxLeafTriangles);
    EXPECT_LT(bvh.depth(), 60u);
    EXPECT_EQ(expect_same(bvh, corners, {{0.2, 0.2, 5.0}, {0.0, 0.0, -1.0}}), 100u);
    EXPECT_EQ(expect_same(bvh, corners, {{-1.0, 0.2, 0.2}, {1.0, 0.0, 0.0}}), 600u);
    Random random(7);
    for (int r = 0; r < 300; ++r)
        expect_same(bvh, corners, ray_towards(random.point(-2.0, 2.0), random.point(-1.0, 3.0)));
}

// intersect_surfaces() against intersect_surfaces_brute_force(): t and rgba, exactly.
std::size_t expect_same_surfaces(const std::vector<PreparedMesh>& meshes, const Ray& ray) {
    const std::vector<SurfaceHit> expected = intersect_surfaces_brute_force(ray, meshes);
    const std::vector<SurfaceHit> actual = intersect_surfaces(ray, meshes);
    EXPECT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < std::min(actual.size(), expected.size()); ++i) {
        EXPECT_EQ(actual[i].t, expected[i].t) << "crossing " << i;
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(actual[i].rgba[c], expected[i].rgba[c]) << "crossing " << i;
    }
    return expected.size();
}

TEST(SurfaceHits, TiesBetweenMeshesKeepMeshOrder) {
    // Two meshes with the same triangle, red and green: every crossing comes twice at the
    // same t, red (mesh 0) first, then the second mesh's own later crossing.
    auto triangle = std::make_shared<TriangleMesh>();
    triangle->positions = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
    triangle->triangles = {{0, 1, 2}};
    SceneMesh red{"red", triangle, glm::dmat4(1.0), {1.0, 0.0, 0.0}, 0.5, Shading{false}};
    SceneMesh green{"green", triangle, glm::dmat4(1.0), {0.0, 1.0, 0.0}, 0.25, Shading{false}};
    SceneMesh far_green = green;
    far_green.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -1.0));
    auto both = std::make_shared<TriangleMesh>(*triangle);
    both->positions.push_back({0.0, 0.0, -1.0});
    both->positions.push_back({1.0, 0.0, -1.0});
    both->positions.push_back({0.0, 1.0, -1.0});
    both->triangles = {{3, 4, 5}, {0, 1, 2}};
    green.mesh = both;
    std::vector<PreparedMesh> meshes;
    meshes.push_back(prepare_mesh(red));
    meshes.push_back(prepare_mesh(green));
    const Ray ray{{0.25, 0.25, 2.0}, {0.0, 0.0, -1.0}};
    const std::vector<SurfaceHit> hits = intersect_surfaces(ray, meshes);
    ASSERT_EQ(expect_same_surfaces(meshes, ray), 3u);
    EXPECT_EQ(hits[0].t, 2.0);
    EXPECT_EQ(hits[0].rgba, glm::dvec4(0.5, 0.0, 0.0, 0.5));
    EXPECT_EQ(hits[1].t, 2.0);
    EXPECT_EQ(hits[1].rgba, glm::dvec4(0.0, 0.25, 0.0, 0.25));
    EXPECT_EQ(hits[2].t, 3.0);
}

TEST(SurfaceHits, StanfordBunnyGivesTheBruteForceCrossings) {
    const std::filesystem::path path = testing::data_path("cgal/data/meshes/bunny00.off");
    VOLFUSE_REQUIRE_DATA(path);
    auto bunny = std::make_shared<const TriangleMesh>(load_mesh(path));
    ASSERT_EQ(bunny->triangles.size(), 75408u); // the file's header
    ASSERT_EQ(bunny->positions.size(), 37706u);
    // Placed like a scene would: scaled up, turned, moved; shaded.
    SceneMesh mesh{"bunny", bunny, glm::dmat4(1.0), {0.9, 0.7, 0.5}, 0.6, Shading{true}};
    mesh.transform = glm::rotate(
        glm::scale(glm::translate(glm::dmat4(1.0), {10.0, -5.0, 2.0}), glm::dvec3(40.0)), 0.4,
        glm::normalize(glm::dvec3(0.2, 1.0, 0.1)));
    using Clock = std::chrono::steady_clock;
    const auto prepare_start = Clock::now();
    const std::vector<PreparedMesh> meshes = {prepare_mesh(mesh)};
    const double prepare_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - prepare_start).count();
    const Corners& corners = meshes[0].corners;
    std::size_t kept = 0; // triangles with both edges e1, e2 non-zero
    for (std::size_t i = 0; i < meshes[0].normals.size(); ++i)
        kept += corners[3 * i + 1] != corners[3 * i] && corners[3 * i + 2] != corners[3 * i];
    EXPECT_EQ(meshes[0].bvh.triangle_count(), kept);
    EXPECT_LE(meshes[0].bvh.largest_leaf(), TriangleBvh::kMaxLeafTriangles);

    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const glm::dvec3& p : corners) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = 0.5 * glm::length(hi - lo);
    Random random(8);
    std::vector<Ray> rays;
    for (int r = 0; r < 800; ++r) // eyes around the bunny, aimed into its box and at vertices
        rays.push_back(ray_towards(centre + 2.5 * radius * random.unit(),
                                   r % 2 ? lo + random.point(0.0, 1.0) * (hi - lo)
                                         : corners[random.index(corners.size())]));
    for (int r = 0; r < 200; ++r) { // edge midpoints; axis-parallel rays
        const std::size_t k = random.index(corners.size() - 1);
        rays.push_back(ray_towards(centre + 2.5 * radius * random.unit(),
                                   0.5 * (corners[k] + corners[k + 1])));
        glm::dvec3 dir(0.0);
        dir[r % 3] = r % 2 ? 1.0 : -1.0;
        rays.push_back({lo + random.point(0.0, 1.0) * (hi - lo) - 3.0 * radius * dir, dir});
    }
    // Compared in full, and timed (printed, not asserted: the machine is shared). The BVH
    // is timed in a loop of its own: between brute force passes its nodes leave the cache.
    Clock::duration brute_time{};
    std::size_t found = 0;
    for (const Ray& ray : rays) {
        const auto start = Clock::now();
        const std::vector<SurfaceHit> expected = intersect_surfaces_brute_force(ray, meshes);
        brute_time += Clock::now() - start;
        const std::vector<SurfaceHit> actual = intersect_surfaces(ray, meshes);
        ASSERT_EQ(actual.size(), expected.size());
        for (std::size_t i = 0; i < actual.size(); ++i) {
            EXPECT_EQ(actual[i].t, expected[i].t);
            EXPECT_EQ(actual[i].rgba, expected[i].rgba);
        }
        found += expected.size();
    }
    constexpr int kRepeats = 10;
    std::size_t again = 0;
    const auto bvh_start = Clock::now();
    for (int repeat = 0; repeat < kRepeats; ++repeat)
        for (const Ray& ray : rays)
            again += intersect_surfaces(ray, meshes).size();
    const Clock::duration bvh_time = (Clock::now() - bvh_start) / kRepeats;
    EXPECT_EQ(again, kRepeats * found);
    EXPECT_GT(found, rays.size()); // most rays cross the bunny at least twice
    const double brute_us =
        std::chrono::duration<double, std::micro>(brute_time).count() / double(rays.size());
    const double bvh_us =
        std::chrono::duration<double, std::micro>(bvh_time).count() / double(rays.size());
    std::printf("bunny (%zu triangles; prepare_mesh %.0f ms, BVH of %zu nodes, depth %zu), %zu "
                "rays, %zu crossings: brute force %.1f us/ray, BVH %.2f us/ray, speed-up %.0fx\n",
                bunny->triangles.size(), prepare_ms, meshes[0].bvh.node_count(),
                meshes[0].bvh.depth(), rays.size(), found, brute_us, bvh_us, brute_us / bvh_us);
}

} // namespace
} // namespace volfuse::reference
