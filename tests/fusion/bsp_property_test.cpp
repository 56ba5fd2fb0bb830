// Property tests of the BSP fusion tree over 1000 random scenes (fixed seed) of 2-16
// rotated boxes, with identical boxes, shared face planes, faces within the on-plane
// threshold and nested boxes mixed in, for both plane-selection schemes:
//  (a) for each object, the volumes of the leaves holding it add up to its volume;
//      all leaves add up to the union's volume (inclusion-exclusion, scenes of <= 8
//      boxes); leaf hulls lie inside their objects and outside the others;
//  (b) a random point (away from every face plane) lies in a leaf holding exactly
//      the objects that contain it;
//  (c) the render queue is a visibility order: along random rays from a perspective
//      eye, or parallel to an orthographic direction, the cells met in queue order
//      are met one after the other.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "fusion/random_scenes.hpp"
#include "fusion/render_queue.hpp"
#include "fusion/split.hpp"

namespace volfuse::fusion {
namespace {

constexpr int kScenes = 1000;

struct Interval {
    double enter, exit;
};

// The part of the line origin + t dir, t >= t_min, inside `hull` (enter > exit: missed).
Interval clip_ray(const ConvexPolyhedron& hull, const glm::dvec3& origin, const glm::dvec3& dir,
                  double t_min) {
    Interval r{t_min, std::numeric_limits<double>::infinity()};
    for (const Face& f : hull.faces()) {
        const double denom = glm::dot(f.plane.normal, dir);
        const double dist = f.plane.distance(origin);
        if (denom == 0.0) {
            if (dist > 0.0)
                return {1.0, 0.0};
            continue;
        }
        const double t = -dist / denom;
        if (denom < 0.0)
            r.enter = std::max(r.enter, t);
        else
            r.exit = std::min(r.exit, t);
    }
    return r;
}

// Along one ray, cells met in queue order must not overlap backwards: each entry is
// no earlier than every exit before it (within `tol`, world units).
::testing::AssertionResult ray_in_order(const std::vector<QueueEntry>& queue,
                                        const glm::dvec3& origin, const glm::dvec3& dir,
                                        double t_min, double tol) {
    double last_exit = -std::numeric_limits<double>::infinity();
    int hits = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const Interval iv = clip_ray(*queue[q].hull, origin, dir, t_min);
        if (iv.exit - iv.enter <= tol)
            continue; // missed or only grazed
        ++hits;
        if (iv.enter < last_exit - tol)
            return ::testing::AssertionFailure()
                   << "queue entry " << q << " entered at t=" << iv.enter
                   << " before an earlier entry's exit t=" << last_exit;
        last_exit = std::max(last_exit, iv.exit);
    }
    return ::testing::AssertionSuccess() << hits << " hits";
}

// Volume of the union of `shapes` by inclusion-exclusion over the intersections
// (each one clipped exactly, subsets that are already empty pruned): independent of
// the BSP. Exponential, so only for small scenes.
double union_volume(const std::vector<ConvexPolyhedron>& shapes, double epsilon) {
    double total = 0.0;
    auto visit = [&](auto& self, const ConvexPolyhedron& common, std::size_t next,
                     int size) -> void {
        for (std::size_t j = next; j < shapes.size(); ++j) {
            ConvexPolyhedron part = common.empty() ? shapes[j] : common;
            if (!common.empty())
                for (const Face& f : shapes[j].faces()) {
                    part = split(std::move(part), f.plane, epsilon).back;
                    if (part.empty())
                        break;
                }
            if (part.empty() || part.volume() <= 0.0)
                continue;
            total += (size % 2 == 0 ? 1.0 : -1.0) * part.volume();
            self(self, part, j + 1, size + 1);
        }
    };
    visit(visit, ConvexPolyhedron(), 0, 0);
    return total;
}

struct Totals {
    long leaves = 0, points_inside = 0, points_checked = 0, unions = 0;
};

void check_scene(const std::vector<ConvexPolyhedron>& shapes, PlaneScheme scheme,
                 std::mt19937_64& rng, Totals& totals) {
    const std::vector<int> ids = iota_ids(shapes.size());
    const BspTree tree = BspTree::build(shapes, ids, {scheme});
    const double eps = tree.epsilon();

    // (a) per-object volume and leaf membership.
    std::vector<double> held(shapes.size(), 0.0);
    for (const BspNode& n : tree.nodes()) {
        if (!n.is_leaf() || n.hull.empty())
            continue;
        ++totals.leaves;
        ASSERT_FALSE(n.objects.empty());
        const double v = n.hull.volume();
        EXPECT_GT(v, 0.0);
        const glm::dvec3 c = n.hull.centroid();
        for (std::size_t j = 0; j < shapes.size(); ++j) {
            const bool member = std::binary_search(n.objects.begin(), n.objects.end(), int(j));
            if (member) {
                held[j] += v;
                EXPECT_TRUE(shapes[j].contains(c, 10 * eps)) << "leaf outside member " << j;
            } else {
                EXPECT_FALSE(shapes[j].contains(c, -10 * eps)) << "leaf inside non-member " << j;
            }
        }
    }
    for (std::size_t j = 0; j < shapes.size(); ++j)
        EXPECT_NEAR(held[j], shapes[j].volume(), 1e-6 * shapes[j].volume()) << "object " << j;
    if (shapes.size() <= 8) { // the leaves tile the union
        double leaves = 0.0;
        for (const BspNode& n : tree.nodes())
            leaves += n.is_leaf() ? n.hull.volume() : 0.0;
        const double u = union_volume(shapes, 1e-3 * eps);
        EXPECT_NEAR(leaves, u, 1e-6 * u);
        ++totals.unions;
    }

    // Scene bounds, expanded.
    Bounds3 box = shapes[0].bounds();
    for (const auto& s : shapes) {
        box.lo = glm::min(box.lo, s.bounds().lo);
        box.hi = glm::max(box.hi, s.bounds().hi);
    }
    const glm::dvec3 size = box.hi - box.lo;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto random_point = [&](double grow) {
        return box.lo - grow * size +
               glm::dvec3(u(rng), u(rng), u(rng)) * size * (1.0 + 2.0 * grow);
    };

    // (b) point location, points at least `band` from every object face plane.
    const double band = 1e-7 * glm::length(size);
    for (int i = 0; i < 100; ++i) {
        const glm::dvec3 p = random_point(0.1);
        bool near_plane = false;
        std::vector<int> expected;
        for (std::size_t j = 0; j < shapes.size(); ++j) {
            for (const Face& f : shapes[j].faces())
                near_plane |= std::abs(f.plane.distance(p)) < band;
            if (shapes[j].contains(p))
                expected.push_back(int(j));
        }
        if (near_plane)
            continue;
        ++totals.points_checked;
        const int leaf = tree.locate(p);
        ASSERT_GE(leaf, 0);
        const BspNode& n = tree.nodes()[std::size_t(leaf)];
        ASSERT_TRUE(n.is_leaf());
        if (!n.hull.empty() && n.hull.contains(p)) {
            ++totals.points_inside;
            EXPECT_EQ(n.objects, expected);
        } else {
            EXPECT_TRUE(expected.empty())
                << "point in " << expected.size() << " objects but outside its leaf's hull";
        }
    }

    // (c) visibility order, perspective and orthographic.
    std::normal_distribution<double> g;
    const double tol = 1e-7 * glm::length(size);
    for (int e = 0; e < 2; ++e) {
        const glm::dvec3 eye = random_point(e == 0 ? 0.0 : 1.0); // inside, then around
        const auto queue = render_queue_perspective(tree, eye);
        for (int r = 0; r < 8; ++r) {
            const glm::dvec3 target = random_point(0.0);
            EXPECT_TRUE(ray_in_order(queue, eye, glm::normalize(target - eye), 0.0, tol));
        }
        const glm::dvec3 dir = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
        const auto ortho = render_queue_orthographic(tree, dir);
        for (int r = 0; r < 8; ++r) {
            const glm::dvec3 origin = random_point(0.0) - dir * (2.0 * glm::length(size));
            EXPECT_TRUE(ray_in_order(ortho, origin, dir, 0.0, tol));
        }
    }
}

TEST(UnionVolume, KnownAnswers) {
    // The checker itself: [0,2]^3 with [1,3] x [0,2]^2 is 12; a third cube inside both
    // changes nothing; a disjoint unit cube adds 1.
    std::vector<ConvexPolyhedron> shapes = {ConvexPolyhedron::from_bounds({{0, 0, 0}, {2, 2, 2}}),
                                            ConvexPolyhedron::from_bounds({{1, 0, 0}, {3, 2, 2}})};
    EXPECT_NEAR(union_volume(shapes, 1e-12), 12.0, 1e-12);
    shapes.push_back(ConvexPolyhedron::from_bounds({{1.2, 0.5, 0.5}, {1.8, 1.5, 1.5}}));
    EXPECT_NEAR(union_volume(shapes, 1e-12), 12.0, 1e-12);
    shapes.push_back(ConvexPolyhedron::from_bounds({{5, 5, 5}, {6, 6, 6}}));
    EXPECT_NEAR(union_volume(shapes, 1e-12), 13.0, 1e-12);
}

void run_scenes(PlaneScheme scheme) {
    std::mt19937_64 rng(20261214);
    Totals totals;
    for (int s = 0; s < kScenes; ++s) {
        const int count = std::uniform_int_distribution<int>(2, 16)(rng);
        const Density density = (s % 3 == 2) ? Density::sparse : Density::dense;
        const auto boxes = random_boxes(rng, count, density, true);
        SCOPED_TRACE("scene " + std::to_string(s) + ", " + std::to_string(count) + " boxes");
        check_scene(shapes_of(boxes), scheme, rng, totals);
        if (::testing::Test::HasFailure())
            break; // one scene's failures are enough to read
    }
    // The scenes must exercise something: many leaves, many points inside objects.
    EXPECT_GT(totals.leaves, 10 * kScenes);
    EXPECT_GT(totals.points_inside, 5 * kScenes);
    EXPECT_GT(totals.unions, kScenes / 4);
    std::printf("%d scenes (%ld with the union checked): %ld leaves, %ld of %ld located points "
                "inside objects\n",
                kScenes, totals.unions, totals.leaves, totals.points_inside, totals.points_checked);
}

TEST(BspProperties, FastScheme) {
    run_scenes(PlaneScheme::fast);
}

TEST(BspProperties, MinimumComplexityScheme) {
    run_scenes(PlaneScheme::minimum_complexity);
}

} // namespace
} // namespace volfuse::fusion
