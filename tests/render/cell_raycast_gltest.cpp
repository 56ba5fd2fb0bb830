// The cell raycaster (thesis 002 Algorithm 5) against the CPU reference, against itself
// on split scenes, and its shader instantiation statistics.
//
// Tolerances: like the single-pass raycaster (raycast_gltest.cpp), cell raycasting samples
// at step midpoints in single precision with 8-bit trilinear weights against the
// reference's double-precision integral with a step 8x finer: PSNR >= 40 dB (the issue's
// aim) and at most 2% of pixels off by more than 4/255, so a localised error (a seam
// between cells, a wrong face) cannot hide in a good mean. Splitting a volume into cells
// must not change the image: a step cut by a cell boundary is taken in both cells with
// weights adding to 1 at the same sample point, which is exact for the same volume, so
// the issue's >= 50 dB is asked there, and no pixel may move by more than 2/255.
//
// The oracle and pre-integrated segments (render.oracle, transfer_function.preintegrated)
// drive a lone volume's march as in the single-pass raycaster, with oracle_gltest.cpp's
// bounds: kReference, which the oracle's longer steps keep where they step only through
// constant opacity; the minimum oracle and the single-pass raycaster under the same oracle
// give the same image up to float rounding (kSplit).
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <set>

#include <volfuse/io.hpp>
#include <volfuse/renderer.hpp>

#include "geometry/shapes.hpp"
#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kReference{40.0, 0.02, 4.0 / 255.0};
constexpr ImageTolerance kSplit{50.0, 0.0, 2.0 / 255.0};

void expect_matches_reference(const std::string& name, const Scene& scene) {
    const Frame actual = render("cell-raycast", scene);
    const Frame expected = render("reference", scene);
    EXPECT_GT(actual.stats.cells, 0u);
    EXPECT_TRUE(images_match(name, actual.image, expected.image, kReference));
    int lit = 0; // not a blank picture
    for (const glm::vec4& p : expected.image.pixels)
        lit += std::abs(p.r - float(scene.background.r)) > 0.1f;
    EXPECT_GT(lit, int(expected.image.pixels.size() / 20)) << name << ": scene is nearly empty";
}

SceneVolume clipped(SceneVolume v, glm::dvec3 point, glm::dvec3 normal) {
    v.clip_planes.push_back({point, glm::normalize(normal)});
    return v;
}

TEST(CellRaycast, SplitByClipPlanesMatchesUnsplit) {
    auto v = blob_volume({48, 40, 44}, {1.2, 1.0, 1.1}, 11);
    const SceneVolume whole = centred_volume(v, {1, 1, 0}, 25.0, {0.3, 0.9, 0.6}, 0.5);
    const Frame unsplit = render("cell-raycast", test_scene({whole}));
    // Two halves by an oblique plane, then four pieces by two planes: every cell holds one
    // copy of the volume, and rays cross 1 to 4 cell boundaries.
    const glm::dvec3 p(3.0, 1.0, 2.0), n1(1.0, 0.3, 0.2), n2(-0.2, 1.0, 0.6);
    const Scene halves = test_scene({clipped(whole, p, n1), clipped(whole, p, -n1)});
    const Frame two = render("cell-raycast", halves);
    EXPECT_EQ(two.stats.cells, 2u);
    EXPECT_TRUE(images_match("cell-split-two", two.image, unsplit.image, kSplit));
    std::vector<SceneVolume> quarters;
    for (double a : {1.0, -1.0})
        for (double b : {1.0, -1.0})
            quarters.push_back(clipped(clipped(whole, p, a * n1), p, b * n2));
    const Frame four = render("cell-raycast", test_scene(quarters));
    EXPECT_EQ(four.stats.cells, 4u);
    EXPECT_TRUE(images_match("cell-split-four", four.image, unsplit.image, kSplit));
    // And one volume in cells is the single-pass raycaster's image.
    EXPECT_TRUE(images_match("cell-vs-single-pass", unsplit.image,
                             render("raycast", test_scene({whole})).image, kSplit));
}

TEST(CellRaycast, TwoOverlappingVolumesOfDifferentResolution) {
    auto a = blob_volume({56, 56, 56}, {1.0, 1.0, 1.0}, 3);
    auto b = blob_volume({20, 28, 16}, {2.5, 1.5, 2.0}, 4);
    expect_matches_reference(
        "cell-two", test_scene({centred_volume(a, {0, 0, 1}, 10.0, {1.0, 0.5, 0.2}, 0.2),
                                centred_volume(b, {1, 1, 0}, 50.0, {0.2, 0.6, 1.0}, 0.5)}));
}

TEST(CellRaycast, SparseVolumesInsideABigOne) {
    auto big = blob_volume({40, 40, 40}, {2.0, 2.0, 2.0}, 21);
    std::vector<SceneVolume> volumes = {centred_volume(big, {0, 1, 0}, 5.0, {0.6, 0.6, 0.9}, 0.08)};
    const glm::dvec3 colours[4] = {{1, 0.3, 0.2}, {0.2, 1, 0.3}, {1, 0.9, 0.2}, {0.9, 0.3, 1}};
    for (int i = 0; i < 4; ++i) {
        auto small = blob_volume({16, 16, 16}, {1.0, 1.0, 1.0}, 30u + unsigned(i));
        SceneVolume sv = centred_volume(small, {1, double(i), 1}, 30.0 * i, colours[i], 0.8);
        const glm::dvec3 offset(i % 2 ? 20.0 : -20.0, i / 2 ? 18.0 : -18.0, 6.0 * (i - 1.5));
        sv.transform = glm::translate(glm::dmat4(1.0), offset) * sv.transform;
        volumes.push_back(sv);
    }
    expect_matches_reference("cell-sparse", test_scene(volumes));
}

TEST(CellRaycast, ClippedScene) {
    auto a = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 41);
    auto b = blob_volume({24, 30, 20}, {2.0, 1.5, 2.2}, 42);
    SceneVolume va = centred_volume(a, {0, 1, 0}, 20.0, {1.0, 0.7, 0.4}, 0.4);
    SceneVolume vb = centred_volume(b, {1, 0, 1}, 35.0, {0.3, 0.7, 1.0}, 0.5);
    // A plane through both (as the scene's top-level clip planes become), and one that cuts
    // only the first volume.
    va = clipped(clipped(va, {0, 0, 4}, {0.2, 0.3, -1.0}), {5, 0, 0}, {-1.0, 0.1, 0.0});
    vb = clipped(vb, {0, 0, 4}, {0.2, 0.3, -1.0});
    const Scene scene = test_scene({va, vb});
    expect_matches_reference("cell-clipped", scene);
    // The single-pass raycaster clips analytically; it must agree too.
    EXPECT_TRUE(images_match("raycast-clipped", render("raycast", scene).image,
                             render("reference", scene).image, kReference));
}

TEST(CellRaycast, ConvexMeshCrossingAVolume) {
    auto v = blob_volume({48, 44, 40}, {1.0, 1.1, 1.2}, 51);
    Scene scene = test_scene({centred_volume(v, {0, 1, 1}, 15.0, {0.9, 0.8, 0.5}, 0.4)});
    const glm::dmat4 tilt = glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(1, 0.2, 0));
    scene.meshes.push_back(
        placed_mesh(geometry::make_cylinder(6.0, 80.0, 12), tilt, {0.9, 0.3, 0.2}, 0.35));
    scene.meshes.push_back(placed_mesh(geometry::make_sphere(7.0, 1),
                                       glm::translate(glm::dmat4(1.0), glm::dvec3(-12, 8, 4)),
                                       {0.2, 0.5, 1.0}, 0.5));
    expect_matches_reference("cell-mesh", scene);
}

TEST(CellRaycast, OpaqueMeshEndsRays) {
    auto v = blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 52);
    Scene scene = test_scene({centred_volume(v, {0, 1, 0}, 0.0, {0.8, 0.9, 0.6}, 0.5)});
    scene.meshes.push_back(placed_mesh(geometry::make_box({14, 50, 14}),
                                       glm::rotate(glm::dmat4(1.0), 0.5, glm::dvec3(0, 0, 1)),
                                       {1.0, 0.8, 0.2}, 1.0));
    expect_matches_reference("cell-opaque-mesh", scene);
}

TEST(CellRaycast, OrthographicAndEarlyTermination) {
    auto a = blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 61);
    auto b = blob_volume({24, 24, 24}, {1.5, 1.5, 1.5}, 62);
    Scene scene = test_scene({centred_volume(a, {1, 0, 0}, 20.0, {0.5, 1.0, 0.5}, 0.9),
                              centred_volume(b, {0, 1, 1}, 40.0, {1.0, 0.4, 0.4}, 0.9)},
                             Projection::Orthographic);
    expect_matches_reference("cell-ortho", scene);
    // Both stop at A >= 0.99 at slightly different depths: at most 0.01 of the remaining
    // light differs, within the tolerance.
    scene.render.early_termination = true;
    scene.camera.projection = Projection::Perspective;
    expect_matches_reference("cell-early-termination", scene);
}

TEST(CellRaycast, EyeInsideACell) {
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 71);
    auto w = blob_volume({20, 20, 20}, {1.5, 1.5, 1.5}, 72);
    Scene scene = test_scene({centred_volume(v, {0, 1, 0}, 0.0, {1.0, 0.8, 0.5}, 0.3),
                              centred_volume(w, {1, 1, 1}, 30.0, {0.4, 0.6, 1.0}, 0.5)});
    scene.camera.eye = {6.0, 9.0, 14.0}; // inside the big volume, outside the small one
    expect_matches_reference("cell-eye-inside", scene);
}

TEST(CellRaycast, ShaderSchemesAgreeAndCountVariants) {
    auto a = blob_volume({32, 32, 32}, {1.0, 1.0, 1.0}, 81);
    auto b = blob_volume({24, 20, 28}, {1.2, 1.4, 1.0}, 82);
    auto c = blob_volume({20, 20, 20}, {1.6, 1.6, 1.6}, 83);
    Scene scene = test_scene({centred_volume(a, {0, 0, 1}, 10.0, {1.0, 0.5, 0.2}, 0.3),
                              centred_volume(b, {1, 1, 0}, 40.0, {0.2, 0.6, 1.0}, 0.4),
                              centred_volume(c, {1, 0, 1}, 65.0, {0.4, 1.0, 0.3}, 0.4)});
    scene.volumes[1].shading.enabled = true;
    scene.render.shaders = ShaderScheme::PerCombination;
    auto per_combination = make_renderer("cell-raycast");
    per_combination->set_scene(scene);
    const Frame f1 = per_combination->render(scene.camera);
    const Frame again = per_combination->render(scene.camera);
    scene.render.shaders = ShaderScheme::PerCount;
    auto per_count = make_renderer("cell-raycast");
    per_count->set_scene(scene);
    const Frame f2 = per_count->render(scene.camera);
    // The same arithmetic either way; only where the volume indices come from differs.
    EXPECT_TRUE(images_match("cell-schemes", f1.image, f2.image, kSplit));
    // Three volumes in general position: 7 volume sets but 3 counts, each variant compiled
    // once, plus the exit and ray-bounds passes; the second frame compiles nothing.
    EXPECT_GE(f1.stats.cells, 7u);
    EXPECT_EQ(f1.stats.programs_compiled, 7u + 2u);
    EXPECT_EQ(f2.stats.programs_compiled, 3u + 2u);
    EXPECT_EQ(again.stats.programs_compiled, 0u);
    EXPECT_GE(again.stats.program_switches, again.stats.cells);
}

TEST(CellRaycast, ThreeSkullsOfColin27) {
    // The thesis' three-skulls scene on real data: three rotated copies of the Colin27 head
    // at 2, 3 and 4 mm (box averages of the 1 mm file), small image so the reference is quick.
    const auto path = data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Scene scene = three_skulls_scene(load_volume(path));
    expect_matches_reference("cell-three-skulls", scene);
}

// --- The oracle and pre-integrated segments -------------------------------------------

// 0: the volume whole; 16: bricks of 16, marched by per-brick segments.
class CellRaycastOracle : public ::testing::TestWithParam<int> {};

TEST_P(CellRaycastOracle, DataStepsThroughThePlateauAndMatchesTheReference) {
    Scene scene = plateau_scene(GetParam());
    const std::string label = "cell-oracle-" + std::to_string(GetParam());
    const Frame none = render("cell-raycast", scene);
    scene.render.oracle = OracleMode::Minimum;
    const Frame minimum = render("cell-raycast", scene);
    EXPECT_EQ(minimum.stats.samples, none.stats.samples);
    EXPECT_TRUE(images_match(label + "-minimum", minimum.image, none.image, kSplit));
    scene.render.oracle = OracleMode::Data;
    const Frame data = render("cell-raycast", scene);
    const Frame reference = render("reference", scene);
    std::cout << "[cell-raycast oracle] bricks " << GetParam() << ": " << data.stats.samples
              << " samples of " << none.stats.samples << ", oracle " << data.stats.oracle_ms
              << " ms\n";
    EXPECT_LT(data.stats.samples, none.stats.samples * 85 / 100); // raycast: 55 %
    EXPECT_GT(data.stats.oracle_ms, 0.0);
    EXPECT_TRUE(images_match(label, data.image, reference.image, kReference));
    EXPECT_TRUE(images_match(label + "-vs-single-pass", data.image, render("raycast", scene).image,
                             kSplit));
}

TEST_P(CellRaycastOracle, PreintegratedSegmentsMatchTheReference) {
    Scene scene = plateau_scene(GetParam());
    scene.volumes[0].preintegrated = true;
    const std::string label = "cell-preintegrated-" + std::to_string(GetParam());
    const Frame reference = render("reference", scene);
    const Frame segments = render("cell-raycast", scene);
    EXPECT_GT(segments.stats.preintegration_ms, 0.0);
    EXPECT_TRUE(images_match(label, segments.image, reference.image, kReference));
    scene.render.oracle = OracleMode::Data;
    const Frame both = render("cell-raycast", scene);
    EXPECT_LT(both.stats.samples, segments.stats.samples * 85 / 100);
    EXPECT_TRUE(images_match(label + "-oracle", both.image, reference.image, kReference));
    EXPECT_TRUE(images_match(label + "-oracle-vs-single-pass", both.image,
                             render("raycast", scene).image, kSplit));
}

TEST_P(CellRaycastOracle, PreintegrationBeatsPointSamplesAtACoarseStep) {
    Scene scene = thin_band_scene(GetParam());
    const Frame reference = render("reference", scene); // exact, whatever the step
    scene.render.step = 2.0;
    const Frame points = render("cell-raycast", scene);
    scene.volumes[0].preintegrated = true;
    const Frame segments = render("cell-raycast", scene);
    const double points_db = compare_images(points.image, reference.image).psnr_db;
    const double segments_db = compare_images(segments.image, reference.image).psnr_db;
    std::cout << "[cell-raycast preintegration] bricks " << GetParam() << ", step 2: points "
              << points_db << " dB, segments " << segments_db << " dB against the reference\n";
    EXPECT_GT(segments_db, points_db + 3.0);
}

INSTANTIATE_TEST_SUITE_P(, CellRaycastOracle, ::testing::Values(0, 16));

TEST(CellRaycast, MeshCellsKeepPointSamplesUnderTheOracle) {
    // A lone volume crossed by a mesh: the cells the mesh bounds march every step by point
    // samples, the others under the oracle and the segments; all match the reference.
    Scene scene = plateau_scene(0);
    scene.meshes.push_back(placed_mesh(geometry::make_sphere(6.0, 1),
                                       glm::translate(glm::dmat4(1.0), glm::dvec3(-6, 4, 2)),
                                       {0.2, 0.5, 1.0}, 0.5));
    const Frame every_step = render("cell-raycast", scene);
    scene.volumes[0].preintegrated = true;
    scene.render.oracle = OracleMode::Data;
    expect_matches_reference("cell-oracle-mesh", scene);
    EXPECT_LT(render("cell-raycast", scene).stats.samples, every_step.stats.samples);
}

} // namespace
} // namespace volfuse::testing
