// The A-buffer renderer (seed 003) against the CPU reference: translucent meshes crossing
// volumes, the forced pool overflow, coplanar ties, a 500-layer scene, and the fixed
// arrays that lose layers against ppAO + ppDP, which does not; its interruptible frame
// against render().
//
// Tolerances: the volume march is the cell raycaster's (midpoint samples on the global
// grid, single precision, 8-bit trilinear weights): PSNR >= 40 dB and at most 2% of
// pixels off by more than 4/255, as in raycast_gltest.cpp. Geometry colours travel as
// half floats (relative error 2^-11 per layer), which stays far inside that even over
// hundreds of layers.
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <optional>

#include <volfuse/io.hpp>
#include <volfuse/lines.hpp>
#include <volfuse/renderer.hpp>

#include "geometry/marching_cubes.hpp"
#include "geometry/shapes.hpp"
#include "geometry/tubes.hpp"
#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kReference{40.0, 0.02, 4.0 / 255.0};

// `count` concentric spheres: 2 * count layers along rays through the centre.
std::vector<SceneMesh> nested_spheres(int count, double outer, double opacity) {
    std::vector<SceneMesh> meshes;
    for (int i = 0; i < count; ++i) {
        const double r = outer * double(count - i) / double(count);
        const glm::dvec3 colour(0.3 + 0.7 * double(i % 3 == 0), 0.3 + 0.7 * double(i % 3 == 1),
                                0.3 + 0.7 * double(i % 3 == 2));
        meshes.push_back(
            placed_mesh(geometry::make_sphere(r, 2), glm::dmat4(1.0), colour, opacity));
    }
    return meshes;
}

Scene small(Scene scene, int size) {
    scene.width = scene.height = size;
    return scene;
}

TEST(ABuffer, MeshCrossingTwoVolumes) {
    auto a = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 3);
    auto b = blob_volume({20, 28, 16}, {2.5, 1.5, 2.0}, 4);
    Scene scene = test_scene({centred_volume(a, {0, 0, 1}, 10.0, {1.0, 0.5, 0.2}, 0.2),
                              centred_volume(b, {1, 1, 0}, 50.0, {0.2, 0.6, 1.0}, 0.5)});
    scene.volumes[1].clip_planes.push_back({{0, 0, 5}, glm::normalize(glm::dvec3(0.2, 0, -1))});
    // A translucent torus-like shape is not at hand; two boxes and a cylinder cross both.
    scene.meshes.push_back(placed_mesh(geometry::make_cylinder(5.0, 90.0, 16),
                                       glm::rotate(glm::dmat4(1.0), 1.2, glm::dvec3(1, 0.3, 0)),
                                       {0.9, 0.3, 0.2}, 0.4));
    scene.meshes.push_back(placed_mesh(geometry::make_box({30, 6, 30}),
                                       glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(0, 1, 1)),
                                       {0.2, 0.9, 0.4}, 0.3));
    const Frame actual = render("abuffer", scene);
    EXPECT_EQ(actual.stats.fills, 1u);
    EXPECT_GE(actual.stats.max_depth, 8u);
    EXPECT_TRUE(images_match("abuffer-mesh-two-volumes", actual.image,
                             render("reference", scene).image, kReference));
}

TEST(ABuffer, ForcedOverflowRefillsAndMatches) {
    auto v = blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 5);
    Scene scene = small(test_scene({centred_volume(v, {0, 1, 0}, 20.0, {0.9, 0.8, 0.5}, 0.4)}), 96);
    for (const SceneMesh& m : nested_spheres(4, 30.0, 0.2))
        scene.meshes.push_back(m);
    const Frame roomy = render("abuffer", scene);
    EXPECT_EQ(roomy.stats.fills, 1u);
    scene.render.abuffer.initial_pool = 16; // far too small: the fill must notice and redo
    const Frame refilled = render("abuffer", scene);
    EXPECT_EQ(refilled.stats.fills, 2u);
    EXPECT_EQ(refilled.stats.fragments, roomy.stats.fragments);
    EXPECT_TRUE(
        images_match("abuffer-overflow", refilled.image, roomy.image, {80.0, 0.0, 1.0 / 255.0}));
    EXPECT_TRUE(images_match("abuffer-overflow-reference", refilled.image,
                             render("reference", scene).image, kReference));
}

TEST(ABuffer, HundredsOfCoplanarFragments) {
    // 300 identical squares in one plane: every pixel inside has 300 fragments at exactly
    // the same depth. Resolved in pages of 8 (ppDP alone), a lost or doubled tie changes
    // the opacity 1 - 0.99^300 visibly; all have the same colour, so the order of ties
    // does not matter and the reference must be matched.
    Scene scene = small(test_scene({}), 64);
    scene.background = {0, 0, 0, 1};
    for (int i = 0; i < 300; ++i)
        scene.meshes.push_back(placed_mesh(geometry::make_box({40, 40, 1e-3}), glm::dmat4(1.0),
                                           {0.8, 0.6, 0.2}, 0.01));
    scene.render.abuffer.arrays = {8};
    scene.render.abuffer.paging = true;
    const Frame paged = render("abuffer", scene);
    EXPECT_GE(paged.stats.max_depth, 600u); // both faces of every thin box
    EXPECT_EQ(paged.stats.dropped, 0u);
    EXPECT_TRUE(images_match("abuffer-coplanar", paged.image, render("reference", scene).image,
                             kReference));
}

TEST(ABuffer, FiveHundredLayers) {
    Scene scene = small(test_scene({}), 64);
    for (const SceneMesh& m : nested_spheres(270, 40.0, 0.02))
        scene.meshes.push_back(m);
    const Frame frame = render("abuffer", scene); // default ppAO 8..64 + ppDP
    EXPECT_GE(frame.stats.max_depth, 500u);
    EXPECT_EQ(frame.stats.dropped, 0u);
    EXPECT_TRUE(images_match("abuffer-500-layers", frame.image, render("reference", scene).image,
                             kReference));
}

TEST(ABuffer, FixedArraysLoseLayersAdaptiveDoesNot) {
    // The paper's Neuro case in miniature: >= 160 layers at the centre inside a volume.
    auto v = blob_volume({40, 40, 40}, {1.2, 1.2, 1.2}, 9);
    Scene scene = small(test_scene({centred_volume(v, {0, 1, 0}, 0.0, {0.5, 0.7, 1.0}, 0.3)}), 64);
    for (const SceneMesh& m : nested_spheres(120, 36.0, 0.03))
        scene.meshes.push_back(m);
    const Image expected = render("reference", scene).image;
    for (int size : {32, 64, 128}) {
        Scene fixed = scene;
        fixed.render.abuffer.arrays = {size};
        fixed.render.abuffer.paging = false;
        const Frame f = render("abuffer", fixed);
        EXPECT_GT(f.stats.dropped, 0u) << "fixed " << size;
        EXPECT_FALSE(
            images_match("abuffer-fixed-" + std::to_string(size), f.image, expected, kReference))
            << "a fixed array of " << size << " should lose layers here";
    }
    const Frame adaptive = render("abuffer", scene);
    EXPECT_GE(adaptive.stats.max_depth, 160u);
    EXPECT_EQ(adaptive.stats.dropped, 0u);
    EXPECT_TRUE(images_match("abuffer-adaptive", adaptive.image, expected, kReference));
}

TEST(ABuffer, OrthographicAndEyeInsideAVolume) {
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 11);
    Scene scene = small(test_scene({centred_volume(v, {0, 1, 0}, 10.0, {1.0, 0.8, 0.5}, 0.3)},
                                   Projection::Orthographic),
                        96);
    scene.meshes.push_back(
        placed_mesh(geometry::make_sphere(10.0, 2), glm::dmat4(1.0), {0.3, 0.5, 1.0}, 0.5));
    EXPECT_TRUE(images_match("abuffer-ortho", render("abuffer", scene).image,
                             render("reference", scene).image, kReference));
    scene.camera.projection = Projection::Perspective;
    scene.camera.eye = {6.0, 9.0, 18.0}; // inside the volume, outside the sphere
    EXPECT_TRUE(images_match("abuffer-eye-inside", render("abuffer", scene).image,
                             render("reference", scene).image, kReference));
}

TEST(ABuffer, NestedIsosurfacesInsideAVolume) {
    auto v = blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 13);
    Scene scene = small(test_scene({centred_volume(v, {0, 1, 1}, 20.0, {0.6, 0.8, 1.0}, 0.2)}), 96);
    const SceneVolume& sv = scene.volumes[0];
    const glm::dvec3 colours[2] = {{1.0, 0.5, 0.2}, {1.0, 1.0, 0.4}};
    const double values[2] = {0.35, 0.6};
    for (int i = 0; i < 2; ++i) {
        SceneMesh m =
            placed_mesh(geometry::marching_cubes(*sv.volume, values[i], sv.world_from_index()),
                        glm::dmat4(1.0), colours[i], 0.35);
        ASSERT_GT(m.mesh->triangles.size(), 100u);
        scene.meshes.push_back(std::move(m));
    }
    const Frame f = render("abuffer", scene);
    EXPECT_GE(f.stats.max_depth, 6u);
    EXPECT_TRUE(
        images_match("abuffer-isosurfaces", f.image, render("reference", scene).image, kReference));
}

TEST(ABuffer, FibreTubesThroughAnMri) {
    const auto head = data_path("mricron/ch2.nii.gz");
    const auto tracts = data_path("dipy_bundles/sub_1/AF_L.trk");
    VOLFUSE_REQUIRE_DATA(head);
    VOLFUSE_REQUIRE_DATA(tracts);
    SceneVolume sv;
    sv.name = "colin27/3";
    sv.volume = std::make_shared<const Volume>(downsample(load_volume(head), 3));
    sv.window_lo = 0.0;
    sv.window_hi = 255.0;
    sv.tf = TransferFunction::preset("mri-brain", 4.0);
    Scene scene = small(test_scene({sv}), 96);
    scene.camera.eye = {-385.0, 370.0, 135.0};
    scene.camera.target = {0.0, -15.0, 0.0};
    scene.camera.up = {0.0, 0.0, 1.0};
    scene.camera.fov_y_deg = 30.0;
    scene.render.step = 1.0;
    LineSet lines = load_lines(tracts);
    std::vector<std::vector<glm::dvec3>> some;
    for (std::size_t i = 0; i < lines.lines.size(); i += 10) // every 10th streamline
        some.push_back(lines.lines[i]);
    scene.meshes.push_back(
        placed_mesh(geometry::make_tubes(some, 0.8, 6), glm::dmat4(1.0), {1.0, 0.8, 0.2}, 0.5));
    const Frame f = render("abuffer", scene);
    EXPECT_EQ(f.stats.dropped, 0u);
    EXPECT_TRUE(
        images_match("abuffer-fibres", f.image, render("reference", scene).image, kReference));
}

TEST(ABuffer, DepthComplexityCounts) {
    // Two nested spheres: 4 fragments through the middle, 2 through the outer ring only.
    Scene scene = small(test_scene({}), 64);
    scene.camera.projection = Projection::Orthographic;
    scene.camera.height = 100.0;
    for (const SceneMesh& m : nested_spheres(2, 40.0, 0.5))
        scene.meshes.push_back(m);
    const Frame f = render("abuffer", scene);
    ASSERT_EQ(f.depth_complexity.size(), 64u * 64u);
    EXPECT_EQ(f.depth_complexity[32 * 64 + 32], 4u);
    EXPECT_EQ(f.depth_complexity[0], 0u);
    EXPECT_EQ(f.stats.max_depth, 4u);
    std::uint64_t sum = 0;
    for (std::uint32_t d : f.depth_complexity)
        sum += d;
    EXPECT_EQ(sum, f.stats.fragments);
}

TEST(ABuffer, StageTimesAddUpToTheFrame) {
    // The volume and a mesh: every stage runs. The stages are consecutive stretches of
    // the frame's GPU time, so they add up to it (timestamps in ns, rounded to ms here).
    auto v = blob_volume({24, 24, 24}, {1.0, 1.0, 1.0}, 5);
    Scene scene = small(test_scene({centred_volume(v, {0, 1, 0}, 20.0, {0.9, 0.8, 0.5}, 0.4)}), 64);
    scene.meshes.push_back(nested_spheres(1, 30.0, 0.5).front());
    const Frame f = render("abuffer", scene);
    std::vector<std::string> names;
    double total = 0.0;
    for (const auto& [name, ms] : f.stats.stages) {
        names.push_back(name);
        EXPECT_GE(ms, 0.0) << name;
        total += ms;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"bounds", "fill", "classify", "resolve"}));
    EXPECT_NEAR(total, f.stats.gpu_ms, 0.01);
}

// A volume inside 40 nested spheres at 64x64: every stage runs, every group has pixels, and
// the paged group takes two pages (82 fragments through the centre, pages of 64).
Scene interruptible_scene() {
    auto v = blob_volume({24, 24, 24}, {1.0, 1.0, 1.0}, 5);
    Scene scene = small(test_scene({centred_volume(v, {0, 1, 0}, 20.0, {0.9, 0.8, 0.5}, 0.4)}), 64);
    for (const SceneMesh& m : nested_spheres(40, 36.0, 0.05))
        scene.meshes.push_back(m);
    return scene;
}

// The bands each ppAO group of an interruptible frame is resolved in, from the frame's depth
// complexity: whole 64-pixel workgroups, 8 bands at most, none for a group without pixels.
std::vector<int> group_bands(const Scene& scene, const Frame& frame) {
    const std::vector<int>& arrays = scene.render.abuffer.arrays;
    std::vector<int> pixels(arrays.size(), 0);
    for (const std::uint32_t depth : frame.depth_complexity) {
        if (depth == 0)
            continue;
        std::size_t g = 0;
        while (g + 1 < arrays.size() && depth > std::uint32_t(arrays[g]))
            ++g;
        ++pixels[g];
    }
    std::vector<int> bands;
    for (const int n : pixels)
        bands.push_back(std::min((n + 63) / 64, 8));
    return bands;
}

// The parts of an interruptible frame: the ray bounds (with volumes), the fill, the
// classification, then the groups' bands.
int interruptible_parts(const Scene& scene, const Frame& frame) {
    int parts = scene.volumes.empty() ? 2 : 3;
    for (const int bands : group_bands(scene, frame))
        parts += bands;
    return parts;
}

// The same pixels and counts: the bands and pages resolve each pixel exactly as one
// dispatch does, only split. (Not the fills: a pool that an earlier frame grew stays.)
void expect_same_frame(const std::string& name, const Frame& actual, const Frame& expected) {
    EXPECT_TRUE(images_match(name, actual.image, expected.image, {200.0, 0.0, 0.0}));
    EXPECT_EQ(actual.stats.samples, expected.stats.samples);
    EXPECT_EQ(actual.stats.fragments, expected.stats.fragments);
    EXPECT_EQ(actual.stats.dropped, expected.stats.dropped);
    EXPECT_EQ(actual.depth_complexity, expected.depth_complexity);
    std::vector<std::string> actual_stages, expected_stages;
    for (const auto& stage : actual.stats.stages)
        actual_stages.push_back(stage.first);
    for (const auto& stage : expected.stats.stages)
        expected_stages.push_back(stage.first);
    EXPECT_EQ(actual_stages, expected_stages);
}

TEST(ABuffer, AnInterruptThatNeverFiresIsAskedBetweenEveryTwoParts) {
    const Scene scene = interruptible_scene();
    auto renderer = make_renderer("abuffer");
    renderer->set_scene(scene);
    const Frame whole = renderer->render(scene.camera);
    EXPECT_GE(whole.stats.max_depth, 65u); // two pages of the paged group
    for (const int bands : group_bands(scene, whole))
        EXPECT_GE(bands, 2); // every group cut
    int asked = 0;
    const std::optional<Frame> banded =
        renderer->render_interruptible(scene.camera, [&] { return ++asked, false; });
    ASSERT_TRUE(banded);
    EXPECT_EQ(asked, interruptible_parts(scene, whole) - 1);
    expect_same_frame("abuffer-interruptible", *banded, whole);
}

TEST(ABuffer, AnAbandonedFrameLeavesTheNextAsAFreshRenderersFirst) {
    const Scene scene = interruptible_scene();
    const Frame fresh = render("abuffer", scene);
    // At the first question (after the ray bounds), and at the last (before the last band,
    // the output image partly written).
    for (const int fire_at : {1, interruptible_parts(scene, fresh) - 1}) {
        SCOPED_TRACE(fire_at);
        auto renderer = make_renderer("abuffer");
        renderer->set_scene(scene);
        int asked = 0;
        EXPECT_FALSE(
            renderer->render_interruptible(scene.camera, [&] { return ++asked == fire_at; }));
        EXPECT_EQ(asked, fire_at);
        expect_same_frame("abuffer-after-abandoned-" + std::to_string(fire_at),
                          renderer->render(scene.camera), fresh);
    }
}

} // namespace
} // namespace volfuse::testing
