// Ray/box intersection and interval splitting: a perspective camera through a rotated,
// anisotropic, translated box against the analytic intersection in the box's own frame,
// the rendered image of that box against the slab closed form per pixel, and the
// interval split of nested and touching boxes.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <optional>

#include "reference/ray_intervals.hpp"
#include "reference/reference_renderer.hpp"
#include "test_scenes.hpp"

namespace volfuse {
namespace {

using reference::BoxHit;
using reference::intersect_box;
using reference::split_into_intervals;

// The box: 10 x 6 x 4 voxels of 0.5 x 1 x 2 world units, rotated 40 degrees about
// (1, -1, 2) and moved to (1, 2, -1): world = T R S index.
struct RotatedBox {
    glm::ivec3 dims{10, 6, 4};
    glm::dvec3 spacing{0.5, 1.0, 2.0};
    glm::dmat3 rotation = glm::dmat3(
        glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::normalize(glm::dvec3(1, -1, 2))));
    glm::dvec3 translation{1.0, 2.0, -1.0};

    glm::dmat4 world_from_index() const {
        glm::dmat4 m(rotation);
        m[3] = glm::dvec4(translation, 1.0);
        return m * glm::scale(glm::dmat4(1.0), spacing);
    }
    glm::dvec3 centre() const {
        return translation + rotation * (spacing * (glm::dvec3(dims) - 1.0) * 0.5);
    }
    // The analytic intersection, in the box's own (rotated, unscaled) frame where it is the
    // axis-aligned box [-0.5 spacing, (dims - 0.5) spacing]: q = R^T (x - translation).
    std::optional<BoxHit> analytic(const Ray& ray) const {
        const glm::dmat3 rt = glm::transpose(rotation);
        const glm::dvec3 o = rt * (ray.origin - translation), d = rt * ray.dir;
        double t0 = 0.0, t1 = INFINITY;
        for (int a = 0; a < 3; ++a) {
            const double lo = -0.5 * spacing[a], hi = (dims[a] - 0.5) * spacing[a];
            const double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
            t0 = std::max(t0, std::min(ta, tb));
            t1 = std::min(t1, std::max(ta, tb));
        }
        if (t1 <= t0)
            return std::nullopt;
        return BoxHit{t0, t1};
    }
};

Camera perspective_at(const RotatedBox& box) {
    Camera camera;
    camera.eye = box.centre() + glm::dvec3(9.0, -7.0, 6.0);
    camera.target = box.centre();
    camera.up = {0.0, 0.0, 1.0};
    camera.fov_y_deg = 50.0; // wide enough that the outer pixels miss the box
    return camera;
}

bool inside_box(const glm::dvec3& index, const glm::ivec3& dims) {
    for (int a = 0; a < 3; ++a)
        if (index[a] < -0.5 || index[a] > dims[a] - 0.5)
            return false;
    return true;
}

TEST(ReferenceRayBox, PerspectiveRaysHitTheRotatedBoxAnalytically) {
    const RotatedBox box;
    const Camera camera = perspective_at(box);
    const glm::dmat4 index_from_world = glm::inverse(box.world_from_index());
    const int size = 24;
    int hits = 0, misses = 0;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const Ray ray = camera_ray(camera, size, size, x + 0.5, y + 0.5);
            const glm::dvec3 o(index_from_world * glm::dvec4(ray.origin, 1.0));
            const glm::dvec3 d(index_from_world * glm::dvec4(ray.dir, 0.0));
            const std::optional<BoxHit> got = intersect_box(o, d, box.dims);
            const std::optional<BoxHit> want = box.analytic(ray);
            ASSERT_EQ(got.has_value(), want.has_value()) << "pixel " << x << ", " << y;
            if (!got) {
                ++misses;
                continue;
            }
            ++hits;
            EXPECT_NEAR(got->t_enter, want->t_enter, 1e-9);
            EXPECT_NEAR(got->t_exit, want->t_exit, 1e-9);
            // Just inside at both ends, just outside beyond them.
            const double eps = 1e-6;
            EXPECT_TRUE(inside_box(o + (got->t_enter + eps) * d, box.dims));
            EXPECT_TRUE(inside_box(o + (got->t_exit - eps) * d, box.dims));
            EXPECT_FALSE(inside_box(o + (got->t_enter - eps) * d, box.dims));
            EXPECT_FALSE(inside_box(o + (got->t_exit + eps) * d, box.dims));
        }
    }
    // The view is framed so that both cases occur often.
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 50);
}

TEST(ReferenceRayBox, RenderedRotatedSlabMatchesAnalyticLengths) {
    // A homogeneous box: each pixel is c (1 - exp(-sigma L)) over the background, with L the
    // analytic chord of its ray.
    const RotatedBox box;
    const glm::dvec3 c(0.7, 0.8, 0.3);
    const double alpha = 0.3, sigma = -std::log(1.0 - alpha);
    const glm::dvec4 bg(0.05, 0.1, 0.15, 1.0);
    Scene scene = testing::base_scene(24, 24, bg);
    scene.volumes.push_back(testing::scene_volume(
        testing::make_volume(
            box.dims, [](int, int, int) { return 2.0; }, box.world_from_index()),
        testing::constant_tf(c, alpha), 0.0, 4.0));
    scene.camera = perspective_at(box);
    ReferenceOptions options;
    options.max_step = 0.2;
    ReferenceRenderer renderer(options);
    renderer.set_scene(scene);
    const Frame frame = renderer.render(scene.camera);
    for (int y = 0; y < 24; ++y) {
        for (int x = 0; x < 24; ++x) {
            const Ray ray = camera_ray(scene.camera, 24, 24, x + 0.5, y + 0.5);
            const std::optional<BoxHit> hit = box.analytic(ray);
            const double a = hit ? 1.0 - std::exp(-sigma * (hit->t_exit - hit->t_enter)) : 0.0;
            const glm::dvec3 expected = c * a + (1.0 - a) * glm::dvec3(bg);
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(frame.image.at(x, y)[k], expected[k], 1e-6) << x << ", " << y;
        }
    }
}

TEST(ReferenceRayBox, RayStartingInsideEntersAtZero) {
    const glm::ivec3 dims(4, 4, 4);
    const std::optional<BoxHit> hit = intersect_box({1.5, 1.5, 1.5}, {0.0, 0.0, 2.0}, dims);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->t_enter, 0.0);
    EXPECT_DOUBLE_EQ(hit->t_exit, 1.0); // (3.5 - 1.5) / 2: t keeps the direction's length
    // Parallel to an axis: inside that slab or not at all; behind the origin: nothing.
    EXPECT_TRUE(intersect_box({1.0, 1.0, -5.0}, {0.0, 0.0, 1.0}, dims));
    EXPECT_FALSE(intersect_box({1.0, 4.0, -5.0}, {0.0, 0.0, 1.0}, dims));
    EXPECT_FALSE(intersect_box({1.0, 1.0, 9.0}, {0.0, 0.0, 1.0}, dims));
}

TEST(ReferenceRayBox, IntervalsSplitAtEveryEventWithTheActiveSets) {
    // Volume 0 on [1, 9], volume 1 nested on [3, 5], volume 2 missed, volume 3 touching
    // volume 0's exit on [9, 12], volume 4 alone after a gap on [14, 15].
    const std::vector<std::optional<BoxHit>> hits = {BoxHit{1, 9}, BoxHit{3, 5}, std::nullopt,
                                                     BoxHit{9, 12}, BoxHit{14, 15}};
    const std::vector<reference::RayInterval> intervals = split_into_intervals(hits);
    ASSERT_EQ(intervals.size(), 5u);
    const double bounds[][2] = {{1, 3}, {3, 5}, {5, 9}, {9, 12}, {14, 15}};
    const std::vector<int> sets[] = {{0}, {0, 1}, {0}, {3}, {4}};
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        EXPECT_EQ(intervals[i].t0, bounds[i][0]) << i;
        EXPECT_EQ(intervals[i].t1, bounds[i][1]) << i;
        EXPECT_EQ(intervals[i].volumes, sets[i]) << i;
    }
    EXPECT_TRUE(split_into_intervals({std::nullopt}).empty());
}

} // namespace
} // namespace volfuse
