// Known answers of the user-facing BSP summary and cell image (include/volfuse/fusion.hpp):
// two overlapping axis-aligned boxes make three cells of known volumes, queued front to
// back for perspective and orthographic cameras; clip planes shrink or remove a volume;
// the cell image shows each set's colour at known pixels, background outside, dark edges.
#include <algorithm>
#include <gtest/gtest.h>
#include <memory>

#include <volfuse/fusion.hpp>

namespace volfuse {
namespace {

// A volume whose box is the world-space axis-aligned box [lo, hi] on a grid of `dims`.
SceneVolume box_volume(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, glm::ivec3 dims) {
    auto v = std::make_shared<Volume>();
    v->dims = dims;
    const glm::dvec3 spacing = (hi - lo) / glm::dvec3(dims);
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a)
        m[a][a] = spacing[a];
    m[3] = glm::dvec4(lo + 0.5 * spacing, 1.0); // index -0.5 lands on lo
    v->world_from_index = m;
    v->values = std::vector<float>(v->voxel_count(), 0.0f);
    SceneVolume sv;
    sv.name = name;
    sv.volume = v;
    return sv;
}

// A = [0,2]^3, B = [1.5,4] x [0,2] x [0,2]: cells A only (6), A and B (2), B only (8).
Scene two_boxes() {
    Scene s;
    s.volumes.push_back(box_volume("A", {0, 0, 0}, {2, 2, 2}, {4, 4, 4}));
    s.volumes.push_back(box_volume("B", {1.5, 0, 0}, {4, 2, 2}, {5, 4, 4}));
    s.camera.eye = {-10, 1, 1};
    s.camera.target = {2, 1, 1};
    s.camera.up = {0, 0, 1};
    return s;
}

const std::vector<int>& queue_set(const FusionSummary& s, std::size_t i) {
    return s.sets[std::size_t(s.queue[i].set)].volume_indices;
}

TEST(FusionSummary, TwoOverlappingBoxesMakeThreeCellsFrontToBack) {
    const Scene scene = two_boxes();
    for (BspScheme scheme : {BspScheme::Fast, BspScheme::MinimumComplexity}) {
        const FusionSummary s = summarize_fusion(scene, scheme);
        EXPECT_EQ(s.scheme, scheme);
        EXPECT_EQ(s.leaves, 3);
        EXPECT_EQ(s.nodes, 5); // two splits: x = 1.5 and x = 2
        EXPECT_GE(s.fragments, 2 + 3);
        EXPECT_GE(s.build_ms, 0.0);
        ASSERT_EQ(s.sets.size(), 3u);
        // Sets by size, then indices: {A}, {B}, {A, B}.
        EXPECT_EQ(s.sets[0].volume_indices, std::vector<int>({0}));
        EXPECT_EQ(s.sets[1].volume_indices, std::vector<int>({1}));
        EXPECT_EQ(s.sets[2].volume_indices, std::vector<int>({0, 1}));
        EXPECT_EQ(s.sets[2].volumes, std::vector<std::string>({"A", "B"}));
        for (const FusionSet& set : s.sets)
            EXPECT_EQ(set.cells, 1);
        // The eye at x = -10 sees A only first, then the overlap, then B only.
        ASSERT_EQ(s.queue.size(), 3u);
        EXPECT_EQ(queue_set(s, 0), std::vector<int>({0}));
        EXPECT_EQ(queue_set(s, 1), std::vector<int>({0, 1}));
        EXPECT_EQ(queue_set(s, 2), std::vector<int>({1}));
        EXPECT_NEAR(s.queue[0].volume_world, 6.0, 1e-9);
        EXPECT_NEAR(s.queue[1].volume_world, 2.0, 1e-9);
        EXPECT_NEAR(s.queue[2].volume_world, 8.0, 1e-9);
        for (const FusionCell& c : s.queue)
            EXPECT_EQ(c.faces, 6);
        EXPECT_TRUE(s.absent_volumes.empty());
    }
}

TEST(FusionSummary, QueueFollowsTheCamera) {
    const Scene scene = two_boxes();
    Camera from_right = scene.camera;
    from_right.eye = {12, 1.5, 0.5};
    FusionSummary s = summarize_fusion(scene, from_right, BspScheme::Fast);
    ASSERT_EQ(s.queue.size(), 3u);
    EXPECT_EQ(queue_set(s, 0), std::vector<int>({1}));
    EXPECT_EQ(queue_set(s, 2), std::vector<int>({0}));
    // Orthographic: the order follows the view direction only (here -x), not the eye.
    Camera ortho = from_right;
    ortho.projection = Projection::Orthographic;
    ortho.eye = {1.0, 1, 1}; // inside the boxes; the direction decides
    ortho.target = {0, 1, 1};
    s = summarize_fusion(scene, ortho, BspScheme::MinimumComplexity);
    ASSERT_EQ(s.queue.size(), 3u);
    EXPECT_EQ(queue_set(s, 0), std::vector<int>({1}));
    EXPECT_EQ(queue_set(s, 1), std::vector<int>({0, 1}));
    EXPECT_EQ(queue_set(s, 2), std::vector<int>({0}));
}

TEST(FusionSummary, ClipPlanesShrinkAndRemoveVolumes) {
    Scene scene = two_boxes();
    // A keeps x >= 0.5 (1.5 x 2 x 2 = 6 left); B keeps x <= -1, which it has none of.
    scene.volumes[0].clip_planes.push_back({{0.5, 0, 0}, {1, 0, 0}});
    scene.volumes[1].clip_planes.push_back({{-1, 0, 0}, {-1, 0, 0}});
    const FusionSummary s = summarize_fusion(scene, BspScheme::Fast);
    EXPECT_EQ(s.leaves, 1);
    ASSERT_EQ(s.queue.size(), 1u);
    EXPECT_EQ(queue_set(s, 0), std::vector<int>({0}));
    EXPECT_NEAR(s.queue[0].volume_world, 6.0, 1e-9);
    EXPECT_EQ(s.queue[0].faces, 6);
    EXPECT_EQ(s.absent_volumes, std::vector<int>({1}));
    ASSERT_EQ(s.sets.size(), 1u);
}

TEST(FusionSummary, SetColoursAreDistinctAndSchemeIndependent) {
    const Scene scene = two_boxes();
    const FusionSummary fast = summarize_fusion(scene, BspScheme::Fast);
    const FusionSummary min = summarize_fusion(scene, BspScheme::MinimumComplexity);
    ASSERT_EQ(fast.sets.size(), min.sets.size());
    for (std::size_t i = 0; i < fast.sets.size(); ++i) {
        EXPECT_EQ(fast.sets[i].color, min.sets[i].color);
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GT(glm::length(fast.sets[i].color - fast.sets[j].color), 0.3f);
    }
}

// Orthographic view down -z over the boxes: 128 x 64 pixels cover x in [-2, 6] and
// y in [-1, 3], so 16 pixels a world unit; x = -2 + (px + 0.5) / 16.
struct TopView {
    Camera camera;
    CellImageOptions options;
    TopView() {
        camera.projection = Projection::Orthographic;
        camera.eye = {2, 1, 10};
        camera.target = {2, 1, 0};
        camera.up = {0, 1, 0};
        camera.height = 4.0;
        options.width = 128;
        options.height = 64;
    }
};

TEST(CellImage, ShowsEachSetsColourAtKnownPixels) {
    const Scene scene = two_boxes();
    const TopView view;
    const FusionSummary s = summarize_fusion(scene, view.camera, BspScheme::Fast);
    const Image image = render_cell_image(scene, view.camera, BspScheme::Fast, view.options);
    ASSERT_EQ(image.width, 128);
    ASSERT_EQ(image.height, 64);
    const glm::vec3 white(view.options.background);
    const float a = view.options.fill_opacity;
    // A ray straight down crosses one cell, entering by a face it meets head on (shade 1),
    // far from every edge: fill over the background.
    const auto expected = [&](int set) {
        return a * s.sets[std::size_t(set)].color + (1 - a) * white;
    };
    const auto pixel = [&](double x, double y) {
        return glm::vec3(image.at(int((x + 2.0) * 16.0), int((3.0 - y) * 16.0)));
    };
    const float tolerance = 1e-5f; // float image of double arithmetic
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 got = pixel(i == 0 ? 0.75 : (i == 1 ? 3.0 : 1.75), 1.0);
        const glm::vec3 want = expected(i);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(got[c], want[c], tolerance) << "set " << i << " channel " << c;
    }
    EXPECT_EQ(glm::vec3(image.at(120, 32)), white); // x = 5.5: outside both boxes
    EXPECT_EQ(image.at(5, 5).a, 1.0f);
    // On the left edge of A (x = 0, pixel centre 1/32 inside) the outline is drawn dark.
    const glm::vec3 edge(image.at(32, 32));
    EXPECT_LT(std::max({edge.r, edge.g, edge.b}), 0.5f);
    EXPECT_GT(std::min({expected(0).r, expected(0).g, expected(0).b}), 0.6f);
}

TEST(CellImage, PerspectiveCameraAndThreadCountAgree) {
    const Scene scene = two_boxes();
    CellImageOptions one;
    one.width = 96;
    one.height = 80;
    one.threads = 1;
    CellImageOptions many = one;
    many.threads = 3;
    const Image a = render_cell_image(scene, scene.camera, BspScheme::MinimumComplexity, one);
    const Image b = render_cell_image(scene, scene.camera, BspScheme::MinimumComplexity, many);
    EXPECT_EQ(a.pixels, b.pixels);
    // The eye at x = -10 looks at A only's -x face head on at the image centre.
    const FusionSummary s = summarize_fusion(scene, BspScheme::MinimumComplexity);
    const glm::vec3 centre(a.at(48, 40));
    const glm::vec3 white(one.background);
    // Three cells along the ray, each over the next: fill colours composited front to back.
    glm::vec3 rgb(0.0f);
    float alpha = 0.0f;
    for (const FusionCell& c : s.queue) {
        rgb += (1 - alpha) * one.fill_opacity * s.sets[std::size_t(c.set)].color;
        alpha += (1 - alpha) * one.fill_opacity;
    }
    rgb += (1 - alpha) * white;
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(centre[c], rgb[c], 1e-3f) << "channel " << c;
}

TEST(CellImage, RejectsAnEmptySize) {
    CellImageOptions o;
    o.width = 0;
    EXPECT_THROW(render_cell_image(two_boxes(), Camera{}, BspScheme::Fast, o),
                 std::invalid_argument);
}

} // namespace
} // namespace volfuse
