// The cell slicer (thesis 002 Algorithm 4) against the CPU reference, against the cell
// raycaster, against itself on split scenes, and its slab polygons on known answers.
//
// Tolerances. Slicing takes one sample per slab of thickness d = step on planes
// perpendicular to the view direction, so along a perspective ray its samples are
// d / cos(angle to the view axis) apart (up to ~4% more than the raycaster's d at these
// images' corners) instead of d; both are midpoint rules of the same integral, with an
// error of order d^2 times the second derivative of the extinction along the ray, which
// is tiny for these smooth blobs at d = half a voxel; what remains is single precision and
// the 8-bit trilinear weights against the reference's double-precision integral with a
// step 8x finer. Measured on llvmpipe: 86-92 dB (73 dB with the eye inside a cell). We ask
// 60 dB (RMSE <= 0.001), well above the 40 dB and with room for other drivers'
// filtering, and at most 2% of pixels off by more than 4/255, so a localised error (a seam
// between cells' slices, a lost slab polygon) cannot hide in a good mean; a single lost
// slab of these volumes already costs ~1e-2 in the pixels it covers. Early termination
// stops a pixel later than the reference (at most 0.01 of the remaining light): the
// issue's 40 dB there. Against the cell raycaster: orthographic, both sample the very same
// points with the same weights (slab k is the ray's step k), so only the shader arithmetic
// differs (exp in the shader against the step-corrected TF table): >= 50 dB and no pixel
// over 2/255; perspective differs by the discretisation above: the reference tolerance.
// Splitting a volume into cells must not change the image (cut slabs are taken in both
// cells at the same point with weights adding to 1): >= 50 dB, no pixel over 2/255.
// Pre-integrated slabs (transfer_function.preintegrated) assume the value linear between
// the slab's faces, where the reference interpolates trilinearly: an error of the same
// order as the midpoint rule's on these blobs (measured on llvmpipe: 88 dB), so kReference
// too. At a coarse step (2 voxels) over a thin opaque band they must beat point samples by
// 3 dB, as the raycaster's do (oracle_gltest.cpp; measured: 25.5 dB against 46.7). A cut
// slab's cells share the whole slab's segment by the power of their lengths, which adds up
// exactly as the point samples' weights do: kSame.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

#include <volfuse/io.hpp>
#include <volfuse/renderer.hpp>

#include "fusion/convex_polyhedron.hpp"
#include "geometry/shapes.hpp"
#include "render/slice/slab_polygon.hpp"
#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kReference{60.0, 0.02, 4.0 / 255.0};
constexpr ImageTolerance kEarlyTermination{40.0, 0.02, 4.0 / 255.0};
constexpr ImageTolerance kSame{50.0, 0.0, 2.0 / 255.0};

// The shared test scenes at 96x96, so each reference image takes about a second.
Scene small_scene(std::vector<SceneVolume> volumes,
                  Projection projection = Projection::Perspective) {
    Scene scene = test_scene(std::move(volumes), projection);
    scene.width = scene.height = 96;
    return scene;
}

void expect_matches_reference(const std::string& name, const Scene& scene,
                              const ImageTolerance& tolerance = kReference) {
    const Frame actual = render("cell-slice", scene);
    const Frame expected = render("reference", scene);
    EXPECT_GT(actual.stats.cells, 0u);
    EXPECT_GT(actual.stats.samples, 0u);
    EXPECT_TRUE(images_match(name, actual.image, expected.image, tolerance));
    int lit = 0; // not a blank picture
    for (const glm::vec4& p : expected.image.pixels)
        lit += std::abs(p.r - float(scene.background.r)) > 0.1f;
    EXPECT_GT(lit, int(expected.image.pixels.size() / 20)) << name << ": scene is nearly empty";
}

SceneVolume clipped(SceneVolume v, glm::dvec3 point, glm::dvec3 normal) {
    v.clip_planes.push_back({point, glm::normalize(normal)});
    return v;
}

std::vector<SceneVolume> two_volumes() {
    auto a = blob_volume({56, 56, 56}, {1.0, 1.0, 1.0}, 3);
    auto b = blob_volume({20, 28, 16}, {2.5, 1.5, 2.0}, 4);
    return {centred_volume(a, {0, 0, 1}, 10.0, {1.0, 0.5, 0.2}, 0.2),
            centred_volume(b, {1, 1, 0}, 50.0, {0.2, 0.6, 1.0}, 0.5)};
}

// --- Slab polygons (CPU) -------------------------------------------------------------

// Looking down -z from the origin; depth z = -world z.
render::SlabView down_z(bool perspective) {
    return {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}, perspective};
}

TEST(SlabPolygon, OrthographicBoxSlabIsItsCrossSection) {
    const auto box = fusion::ConvexPolyhedron::from_bounds({{-1, -2, -12}, {3, 2, -10}});
    const auto poly = render::slab_polygon(box, down_z(false), 10.5, 11.0, 10.75);
    ASSERT_EQ(poly.size(), 4u);
    for (const glm::dvec3& p : poly) {
        EXPECT_DOUBLE_EQ(p.z, -10.75);
        EXPECT_DOUBLE_EQ(std::abs(p.x - 1.0), 2.0);
        EXPECT_DOUBLE_EQ(std::abs(p.y), 2.0);
    }
    // Counter-clockwise seen from the eye (looking down -z: the x-y plane as usual).
    const glm::dvec3 n = glm::cross(poly[1] - poly[0], poly[2] - poly[1]);
    EXPECT_GT(n.z, 0.0);
    EXPECT_TRUE(render::slab_polygon(box, down_z(false), 12.5, 13.0, 12.75).empty());
}

TEST(SlabPolygon, PerspectiveSlabCoversTheNearFaceProjected) {
    // The box's part in depths [10, 10.5] seen from the eye: its near face at depth 10,
    // projected onto the plane at 10.25, bounds the polygon (scale 10.25 / 10).
    const auto box = fusion::ConvexPolyhedron::from_bounds({{-1, -1, -12}, {1, 1, -10}});
    const auto poly = render::slab_polygon(box, down_z(true), 10.0, 10.5, 10.25);
    ASSERT_EQ(poly.size(), 4u);
    for (const glm::dvec3& p : poly) {
        EXPECT_NEAR(p.z, -10.25, 1e-12);
        EXPECT_NEAR(std::abs(p.x), 1.025, 1e-12);
        EXPECT_NEAR(std::abs(p.y), 1.025, 1e-12);
    }
    // A slab through which the silhouette moves (the box seen off axis): the polygon holds
    // the projections of both the slab's front and back cross sections.
    const auto side = fusion::ConvexPolyhedron::from_bounds({{2, -1, -12}, {4, 1, -10}});
    const auto q = render::slab_polygon(side, down_z(true), 11.0, 11.5, 11.25);
    double lo = 1e9, hi = -1e9;
    for (const glm::dvec3& p : q) {
        lo = std::min(lo, p.x);
        hi = std::max(hi, p.x);
    }
    EXPECT_NEAR(lo, 2.0 * 11.25 / 11.5, 1e-12); // the near edge x = 2 at depth 11.5
    EXPECT_NEAR(hi, 4.0 * 11.25 / 11.0, 1e-12); // the far edge x = 4 at depth 11
}

// --- Against the reference -----------------------------------------------------------

TEST(CellSlice, OneVolumePerspective) {
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 1);
    expect_matches_reference(
        "slice-one", small_scene({centred_volume(v, {0, 1, 0}, 20.0, {1.0, 0.6, 0.3}, 0.3)}));
}

TEST(CellSlice, OneVolumeOrthographic) {
    auto v = blob_volume({32, 48, 40}, {1.5, 1.0, 1.2}, 6);
    expect_matches_reference("slice-ortho",
                             small_scene({centred_volume(v, {1, 0, 0}, 20.0, {0.5, 1.0, 0.5}, 0.5)},
                                         Projection::Orthographic));
}

TEST(CellSlice, TwoOverlappingVolumesOfDifferentResolution) {
    expect_matches_reference("slice-two", small_scene(two_volumes()));
    expect_matches_reference("slice-two-ortho",
                             small_scene(two_volumes(), Projection::Orthographic));
}

TEST(CellSlice, ClippedVolume) {
    auto a = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 41);
    SceneVolume va = centred_volume(a, {0, 1, 0}, 20.0, {1.0, 0.7, 0.4}, 0.4);
    va = clipped(clipped(va, {0, 0, 4}, {0.2, 0.3, -1.0}), {5, 0, 0}, {-1.0, 0.1, 0.0});
    expect_matches_reference("slice-clipped", small_scene({va}));
}

TEST(CellSlice, ConvexMeshCrossingAVolume) {
    auto v = blob_volume({48, 44, 40}, {1.0, 1.1, 1.2}, 51);
    Scene scene = small_scene({centred_volume(v, {0, 1, 1}, 15.0, {0.9, 0.8, 0.5}, 0.4)});
    SceneMesh m;
    m.name = "cylinder";
    m.mesh = std::make_shared<const TriangleMesh>(geometry::make_cylinder(6.0, 80.0, 12));
    m.transform = glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(1, 0.2, 0));
    m.color = {0.9, 0.3, 0.2};
    m.opacity = 0.35;
    scene.meshes.push_back(m);
    expect_matches_reference("slice-mesh", scene);
}

TEST(CellSlice, OpaqueMeshEndsRays) {
    auto v = blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 52);
    Scene scene = small_scene({centred_volume(v, {0, 1, 0}, 0.0, {0.8, 0.9, 0.6}, 0.5)});
    SceneMesh m;
    m.name = "box";
    m.mesh = std::make_shared<const TriangleMesh>(geometry::make_box({14, 50, 14}));
    m.transform = glm::rotate(glm::dmat4(1.0), 0.5, glm::dvec3(0, 0, 1));
    m.color = {1.0, 0.8, 0.2};
    m.opacity = 1.0;
    scene.meshes.push_back(m);
    expect_matches_reference("slice-opaque-mesh", scene);
}

TEST(CellSlice, EyeInsideACell) {
    // The cell holding the eye reaches depth 0: its first slab is drawn as the whole view.
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 71);
    auto w = blob_volume({20, 20, 20}, {1.5, 1.5, 1.5}, 72);
    Scene scene = small_scene({centred_volume(v, {0, 1, 0}, 0.0, {1.0, 0.8, 0.5}, 0.3),
                               centred_volume(w, {1, 1, 1}, 30.0, {0.4, 0.6, 1.0}, 0.5)});
    scene.camera.eye = {6.0, 9.0, 14.0}; // inside the big volume, outside the small one
    expect_matches_reference("slice-eye-inside", scene);
}

TEST(CellSlice, EarlyTermination) {
    // The slicer stops a pixel only at a cell's start and every 16 slabs, the reference at
    // the first sample past A >= 0.99: at most 0.01 of the remaining light differs.
    auto a = blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 61);
    auto b = blob_volume({24, 24, 24}, {1.5, 1.5, 1.5}, 62);
    Scene scene = small_scene({centred_volume(a, {1, 0, 0}, 20.0, {0.5, 1.0, 0.5}, 0.9),
                               centred_volume(b, {0, 1, 1}, 40.0, {1.0, 0.4, 0.4}, 0.9)});
    const Frame exact = render("cell-slice", scene);
    scene.render.early_termination = true;
    expect_matches_reference("slice-early-termination", scene, kEarlyTermination);
    const Frame stopped = render("cell-slice", scene);
    // These dense volumes saturate most rays halfway: far fewer samples.
    EXPECT_LT(double(stopped.stats.samples), 0.8 * double(exact.stats.samples));
}

TEST(CellSlice, ThreeSkullsOfColin27) {
    // The thesis' three-skulls scene on real data (as cell_raycast_gltest.cpp builds it):
    // three rotated copies of the Colin27 head at 2, 3 and 4 mm, a small image.
    const auto path = data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Scene scene = three_skulls_scene(load_volume(path));
    // Real data has sharp edges (skull, skin), where the midpoint rule errs more than on the
    // blobs (measured 73 dB), still within kReference.
    expect_matches_reference("slice-three-skulls", scene);
}

// --- Against itself and the cell raycaster --------------------------------------------

TEST(CellSlice, SplitByClipPlanesMatchesUnsplit) {
    // Slices of neighbouring cells meet edge to edge: one volume cut into 2 and 4 cells by
    // oblique planes gives the unsplit image.
    auto v = blob_volume({48, 40, 44}, {1.2, 1.0, 1.1}, 11);
    const SceneVolume whole = centred_volume(v, {1, 1, 0}, 25.0, {0.3, 0.9, 0.6}, 0.5);
    const Frame unsplit = render("cell-slice", small_scene({whole}));
    const glm::dvec3 p(3.0, 1.0, 2.0), n1(1.0, 0.3, 0.2), n2(-0.2, 1.0, 0.6);
    const Frame two =
        render("cell-slice", small_scene({clipped(whole, p, n1), clipped(whole, p, -n1)}));
    EXPECT_EQ(two.stats.cells, 2u);
    EXPECT_TRUE(images_match("slice-split-two", two.image, unsplit.image, kSame));
    std::vector<SceneVolume> quarters;
    for (double a : {1.0, -1.0})
        for (double b : {1.0, -1.0})
            quarters.push_back(clipped(clipped(whole, p, a * n1), p, b * n2));
    const Frame four = render("cell-slice", small_scene(quarters));
    EXPECT_EQ(four.stats.cells, 4u);
    EXPECT_TRUE(images_match("slice-split-four", four.image, unsplit.image, kSame));
}

TEST(CellSlice, AgreesWithCellRaycast) {
    const Scene ortho = small_scene(two_volumes(), Projection::Orthographic);
    EXPECT_TRUE(images_match("slice-vs-raycast-ortho", render("cell-slice", ortho).image,
                             render("cell-raycast", ortho).image, kSame));
    const Scene persp = small_scene(two_volumes());
    const Frame slice = render("cell-slice", persp);
    const Frame ray = render("cell-raycast", persp);
    EXPECT_TRUE(images_match("slice-vs-raycast", slice.image, ray.image, kReference));
}

TEST(CellSlice, CountsOneSamplePerSlabAndPixel) {
    // A 20^3 box seen orthographically along its axis from depth 90.25 covers 48 x 48
    // pixels (image height 40 over 96 pixels: 20 units are 48 pixels, no pixel centre on an
    // edge), and its depths [90.25, 110.25] touch slabs 180..220 (d = 0.5; the first and last
    // cut in half): 41 samples a pixel.
    auto v = blob_volume({20, 20, 20}, {1.0, 1.0, 1.0}, 5);
    Scene scene = small_scene({centred_volume(v, {0, 1, 0}, 0.0, {1.0, 1.0, 1.0}, 0.5)},
                              Projection::Orthographic);
    scene.camera.eye = {0.0, 0.0, 100.25};
    scene.camera.target = {0.0, 0.0, 0.0};
    scene.camera.up = {0.0, 1.0, 0.0};
    scene.camera.height = 40.0;
    const Frame f = render("cell-slice", scene);
    EXPECT_EQ(f.stats.cells, 1u);
    EXPECT_EQ(f.stats.samples, 48u * 48u * 41u);
}

TEST(CellSlice, CompilesEachVariantOnce) {
    Scene scene = small_scene(two_volumes());
    auto r = make_renderer("cell-slice");
    r->set_scene(scene);
    const Frame first = r->render(scene.camera);
    const Frame again = r->render(scene.camera);
    // Two volumes in general position: cells holding {a}, {b} and {a, b}, one variant each
    // under the per-combination scheme; no meshes and no early termination, so nothing else.
    EXPECT_EQ(first.stats.programs_compiled, 3u);
    EXPECT_EQ(again.stats.programs_compiled, 0u);
    EXPECT_GE(again.stats.program_switches, 2u);
    EXPECT_GT(first.stats.gpu_ms, 0.0);
    EXPECT_EQ(first.stats.samples, again.stats.samples);
    // The per-count scheme: the same arithmetic with the volume indices from uniforms.
    scene.render.shaders = ShaderScheme::PerCount;
    auto per_count = make_renderer("cell-slice");
    per_count->set_scene(scene);
    const Frame counted = per_count->render(scene.camera);
    EXPECT_LE(counted.stats.programs_compiled, 2u);
    EXPECT_TRUE(images_match("slice-schemes", counted.image, first.image, kSame));
}

// --- Pre-integrated slabs ---------------------------------------------------------------

// 0: the volume whole; 16: bricks of 16.
class CellSlicePreintegrated : public ::testing::TestWithParam<int> {};

TEST_P(CellSlicePreintegrated, MatchesTheReference) {
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 1);
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Scene scene =
            small_scene({centred_volume(v, {0, 1, 0}, 20.0, {1.0, 0.6, 0.3}, 0.3)}, projection);
        scene.render.brick_size = GetParam();
        const Frame points = render("cell-slice", scene);
        scene.volumes[0].preintegrated = true;
        const std::string label = std::string("slice-preintegrated-") +
                                  (projection == Projection::Perspective ? "persp-" : "ortho-") +
                                  std::to_string(GetParam());
        const Frame segments = render("cell-slice", scene);
        EXPECT_GT(segments.stats.preintegration_ms, 0.0);
        EXPECT_EQ(segments.stats.samples, 2 * points.stats.samples); // two fetches a slab
        EXPECT_TRUE(
            images_match(label, segments.image, render("reference", scene).image, kReference));
    }
}

TEST_P(CellSlicePreintegrated, BeatsPointSamplesAtACoarseStep) {
    Scene scene = thin_band_scene(GetParam());
    const Frame reference = render("reference", scene); // exact, whatever the step
    scene.render.step = 2.0;
    const Frame points = render("cell-slice", scene);
    scene.volumes[0].preintegrated = true;
    const Frame segments = render("cell-slice", scene);
    const double points_db = compare_images(points.image, reference.image).psnr_db;
    const double segments_db = compare_images(segments.image, reference.image).psnr_db;
    std::cout << "[cell-slice preintegration] bricks " << GetParam() << ", step 2: points "
              << points_db << " dB, segments " << segments_db << " dB against the reference\n";
    EXPECT_GT(segments_db, points_db + 3.0);
}

INSTANTIATE_TEST_SUITE_P(, CellSlicePreintegrated, ::testing::Values(0, 16));

TEST(CellSlice, PreintegratedCutSlabsAddUp) {
    // A transparent box crossing the lone volume cuts its slabs between cells without
    // adding colour: the image of the uncut volume.
    auto v = blob_volume({48, 40, 44}, {1.2, 1.0, 1.1}, 11);
    Scene scene = small_scene({centred_volume(v, {1, 1, 0}, 25.0, {0.3, 0.9, 0.6}, 0.5)});
    scene.volumes[0].preintegrated = true;
    const Frame uncut = render("cell-slice", scene);
    SceneMesh m;
    m.name = "box";
    m.mesh = std::make_shared<const TriangleMesh>(geometry::make_box({14, 50, 14}));
    m.transform = glm::rotate(glm::dmat4(1.0), 0.5, glm::dvec3(1, 0.3, 1));
    m.opacity = 0.0;
    scene.meshes.push_back(m);
    const Frame cut = render("cell-slice", scene);
    EXPECT_GT(cut.stats.cells, uncut.stats.cells);
    EXPECT_TRUE(images_match("slice-preintegrated-cut", cut.image, uncut.image, kSame));
}

} // namespace
} // namespace volfuse::testing
