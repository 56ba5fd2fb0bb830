// Bricking (DESIGN.md §1 "Bricks and levels") in every GL renderer: a volume cut into bricks
// of the texture atlas (Scene::render.brick_size) renders as the same volume kept whole; a
// volume taller than the driver's 3D texture limit (2048 on llvmpipe) is bricked without
// being asked and matches the CPU reference; a scene of 64 overlapping volumes (the limit),
// more than any renderer has texture units for, matches the reference, and 65 are an input
// error; precomputed gradient bricks shade as central differences do.
//
// Tolerances.
// - Bricked against whole (kSeams): a brick holds copies of the very voxels it covers plus
//   an apron (1 voxel below, 2 above) that holds what trilinear filtering and central
//   differences reach past its core, so every sample reads the same texels with the same
//   weights; only the float rounding of a texture coordinate in a brick's frame instead of
//   the whole volume's may move a trilinear weight by one 8-bit step (llvmpipe), about 1e-3
//   of a neighbour difference. DESIGN.md asks >= 50 dB; and no pixel may be off by more
//   than 2/255, so a seam cannot hide in a good mean: a brick face sampled from a wrong or
//   unfilled apron shows as a line of pixels, and a 96-pixel line off by 0.02 still leaves
//   the whole 96x96 image at ~54 dB.
// - Against the reference (kReference): as in raycast_gltest.cpp, cell_raycast_gltest.cpp
//   and abuffer_gltest.cpp. Each renderer samples at step midpoints in single precision with
//   8-bit trilinear weights; the reference integrates in double precision with a step at
//   least 8x finer. So the PSNR >= 40 dB (RMSE <= 0.01) those tests ask, with at most 2% of
//   pixels off by more than 4/255 so that a localised error (a seam, a lost brick or volume,
//   a wrong box face) cannot hide in a good mean. The slicer gets the same bound here
//   (cell_slice_gltest.cpp pins its precision at 60 dB on step-0.5 scenes): these tests are
//   about bricks and volume counts, and the tall volume's large step widens the gap between
//   the slicer's view-aligned slabs and the raycasters' steps. A lost brick of the tall
//   volume or one of the 64 volumes costs far more than either bound.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <volfuse/error.hpp>
#include <volfuse/renderer.hpp>

#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kSeams{50.0, 0.0, 2.0 / 255.0};
constexpr ImageTolerance kReference{40.0, 0.02, 4.0 / 255.0};

// Core voxels per brick edge in the bricked renders: the smallest allowed, so that the
// 37x29x41 volume below is cut into 5x4x6 bricks with partial bricks at every high end.
constexpr int kSmallBricks = 8;

const std::vector<std::string> kGlRenderers{"raycast", "cell-raycast", "cell-slice", "abuffer"};

// "cell-raycast" -> "cell_raycast" (test names take letters, digits and '_').
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (c == '-')
            c = '_';
    return name;
}

// Not a blank picture: more than 1/20 of the pixels must differ from the background by a lot
// in some channel.
void expect_lit(const std::string& name, const Image& image, const Scene& scene) {
    int lit = 0;
    for (const glm::vec4& p : image.pixels) {
        const glm::vec3 d = glm::abs(glm::vec3(p) - glm::vec3(scene.background));
        lit += std::max({d.r, d.g, d.b}) > 0.1f;
    }
    EXPECT_GT(lit, int(image.pixels.size() / 20)) << name << ": scene is nearly empty";
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The reference image of `scene`, timed on stdout.
Frame timed_reference(const std::string& name, const Scene& scene) {
    const auto start = std::chrono::steady_clock::now();
    Frame frame = render("reference", scene);
    std::cout << "[time] " << name << " reference " << scene.width << "x" << scene.height << ": "
              << seconds_since(start) << " s, " << frame.stats.samples << " samples\n";
    return frame;
}

// ---------------------------------------------------------------------------------------
// BrickSeams: bricks of 8 core voxels against one brick, the same renderer.

// The volume's voxels: no axis a multiple of the brick size.
const glm::ivec3 kDims{37, 29, 41};

// test_scene's view from 60% of its distance, so that the volume fills most of the image.
Scene near_scene(SceneVolume volume) {
    Scene scene = test_scene({std::move(volume)});
    scene.camera.eye = 0.6 * scene.camera.eye;
    return scene;
}

class BrickSeams : public ::testing::TestWithParam<std::string> {
protected:
    // Renders `scene` at 96x96 kept whole (brick_size 0: the volume fits one brick) and with
    // bricks of kSmallBricks, and compares the two.
    void expect_bricking_invisible(const std::string& name, Scene scene) {
        const std::string& renderer = GetParam();
        const std::string label = "bricks-" + name + "-" + renderer;
        scene.width = scene.height = 96;
        scene.render.brick_size = 0;
        const Frame whole = render(renderer, scene);
        scene.render.brick_size = kSmallBricks;
        const Frame bricked = render(renderer, scene);
        expect_lit(label, whole.image, scene);
        EXPECT_GT(bricked.stats.samples, 0u);
        EXPECT_TRUE(images_match(label, bricked.image, whole.image, kSeams));
    }
};

TEST_P(BrickSeams, Shaded) {
    // Central differences reach one voxel past a sample's trilinear cell: the 2-voxel apron
    // above and the 1-voxel apron below must hold the neighbour bricks' voxels.
    auto v = blob_volume(kDims, {1.0, 1.0, 1.0}, 21);
    SceneVolume sv = centred_volume(v, {0, 1, 1}, 25.0, {0.9, 0.8, 0.7}, 0.6);
    sv.shading.enabled = true;
    expect_bricking_invisible("shaded", near_scene(sv));
}

TEST_P(BrickSeams, ClipPlane) {
    // An oblique plane near the centre cuts bricks at arbitrary depths; the eye is on the
    // side it removes, so rays enter the volume through the cut.
    auto v = blob_volume(kDims, {1.0, 1.0, 1.0}, 22);
    SceneVolume sv = centred_volume(v, {1, 0, 1}, 20.0, {0.3, 0.9, 0.6}, 0.5);
    sv.clip_planes.push_back({{1.0, -1.0, 2.0}, glm::normalize(glm::dvec3(1.0, 0.5, -0.7))});
    expect_bricking_invisible("clip", near_scene(sv));
}

TEST_P(BrickSeams, OrthographicAlongBrickFaces) {
    // Axis-aligned, unit spacing: index (i, j, k) sits at world (i - 18, j - 14, k - 20), so
    // brick faces (at integer or half-integer index, depending on where a brick's core
    // starts) lie at integer or half-integer world x and y. The camera looks down -z with
    // 0.5 world units a pixel and its centre at (0.25, 0.25), so every pixel's ray runs
    // inside such a plane in x and in y: along brick faces, and along their edges where
    // both meet.
    auto v = blob_volume(kDims, {1.0, 1.0, 1.0}, 23);
    Scene scene = test_scene({centred_volume(v, {0, 0, 1}, 0.0, {1.0, 0.6, 0.3}, 0.4)},
                             Projection::Orthographic);
    scene.camera.eye = {0.25, 0.25, 100.0};
    scene.camera.target = {0.25, 0.25, 0.0};
    scene.camera.up = {0.0, 1.0, 0.0};
    scene.camera.height = 48.0; // over 96 pixels
    expect_bricking_invisible("ortho-faces", scene);
}

TEST_P(BrickSeams, ObliquePerspective) {
    // Anisotropic and rotated, seen from an oblique eye: rays cross brick faces of all three
    // axes at every angle.
    auto v = blob_volume(kDims, {1.3, 0.9, 1.1}, 24);
    Scene scene = test_scene({centred_volume(v, {1.0, 2.0, 0.5}, 37.0, {0.3, 0.8, 1.0}, 0.4)});
    scene.camera.eye = {78.0, -50.0, 58.0};
    scene.camera.target = {2.0, -1.0, 3.0};
    scene.camera.up = {0.0, 0.0, 1.0};
    expect_bricking_invisible("oblique", scene);
}

TEST_P(BrickSeams, PrecomputedGradientsMatchCentralDifferences) {
    // render.gradients: the gradient bricks hold the voxels' central differences, whose
    // trilinear interpolation is the central difference of the trilinear field that the six
    // fetches of CentralDifferences take; they differ only by the 16-bit snorm storage (a
    // step of 3e-5 in a gradient component). Whole against bricked, so that the gradient
    // bricks' apron is held to the same bound.
    const std::string& renderer = GetParam();
    const std::string label = "gradients-" + renderer;
    auto v = blob_volume(kDims, {1.0, 1.0, 1.0}, 25);
    SceneVolume sv = centred_volume(v, {1, 1, 0}, 30.0, {0.9, 0.7, 0.5}, 0.6);
    sv.shading.enabled = true;
    sv.shading.specular = 0.6;
    Scene scene = near_scene(sv);
    scene.width = scene.height = 96;
    scene.render.gradients = GradientMode::CentralDifferences;
    const Frame differences = render(renderer, scene);
    scene.render.gradients = GradientMode::Precomputed;
    scene.render.brick_size = kSmallBricks;
    const Frame precomputed = render(renderer, scene);
    expect_lit(label, differences.image, scene);
    EXPECT_TRUE(images_match(label, precomputed.image, differences.image, kSeams));
}

TEST_P(BrickSeams, BricksSpreadOverSeveralAtlases) {
    // Atlases hold at most 1920 MiB each; VOLFUSE_MAX_ATLAS_BYTES lowers that so that the
    // 5x4x6 shaded bricks of 11^3 texels (their gradient bricks 8 bytes a texel) fill several
    // atlases, and the shaders pick each brick's atlas from its page-table entry; a second,
    // whole volume goes where it fits. Against the same scene in one atlas: identical texels,
    // so the seam bound holds.
    const std::string& renderer = GetParam();
    const std::string label = "atlases-" + renderer;
    auto v = blob_volume(kDims, {1.0, 1.0, 1.0}, 26);
    SceneVolume sv = centred_volume(v, {0, 1, 0}, 15.0, {0.8, 0.6, 1.0}, 0.5);
    sv.shading.enabled = true;
    SceneVolume other = centred_volume(blob_volume({20, 20, 20}, {1.0, 1.0, 1.0}, 27), {1, 0, 0},
                                       30.0, {1.0, 0.8, 0.2}, 0.4);
    Scene scene = near_scene(sv);
    scene.volumes.push_back(other);
    scene.width = scene.height = 96;
    scene.render.brick_size = kSmallBricks;
    const Frame one = render(renderer, scene);
    setenv("VOLFUSE_MAX_ATLAS_BYTES", "400000", 1); // 8-byte gradient texels: ~37 bricks each
    const Frame split = render(renderer, scene);
    unsetenv("VOLFUSE_MAX_ATLAS_BYTES");
    EXPECT_EQ(one.stats.atlases, 1u); // both volumes are float: one R32F atlas
    EXPECT_GT(split.stats.atlases, 3u);
    EXPECT_EQ(split.stats.bricks, one.stats.bricks);
    expect_lit(label, one.image, scene);
    EXPECT_TRUE(images_match(label, split.image, one.image, kSeams));
}

INSTANTIATE_TEST_SUITE_P(, BrickSeams, ::testing::ValuesIn(kGlRenderers), test_name);

// ---------------------------------------------------------------------------------------
// ManyVolumes: 64 overlapping volumes in one scene against the reference.

class ManyVolumes : public ::testing::TestWithParam<std::string> {
protected:
    // 12^3 blobs (seeds 100..163) centred on a 4x4x4 grid 9 world units apart, so that
    // neighbours overlap by 3 units (up to 8 boxes at a point); every eighth one rotated by
    // 15-51 degrees about its own centre; hues around the colour wheel. 96x96, step 0.5,
    // from an oblique eye outside every box. The fusion tree has ~1300 cells with ~520
    // different volume sets (343 of each without the rotated boxes, ~3900 cells with every
    // third box rotated), so the cell renderers get one shader variant per volume count
    // (ShaderScheme::PerCount): per-combination variants, each compiled in about 0.15 s on
    // llvmpipe without Mesa's shader cache, would take over a minute a renderer.
    static void SetUpTestSuite() {
        std::vector<SceneVolume> volumes;
        for (int i = 0; i < 64; ++i) {
            const glm::ivec3 cell(i % 4, (i / 4) % 4, i / 16);
            const double hue = 6.0 * double(i) / 64.0;
            const glm::dvec3 colour = glm::clamp(
                glm::abs(glm::mod(glm::dvec3(hue, hue + 4.0, hue + 2.0), 6.0) - 3.0) - 1.0, 0.0,
                1.0);
            const double angle = i % 8 == 0 ? 15.0 + double(i % 7) * 6.0 : 0.0;
            SceneVolume sv = centred_volume(blob_volume({12, 12, 12}, {1.0, 1.0, 1.0}, 100 + i),
                                            {1.0, double(i % 5), 2.0}, angle, colour, 0.3);
            sv.name = "blob" + std::to_string(i);
            sv.transform =
                glm::translate(glm::dmat4(1.0), 9.0 * (glm::dvec3(cell) - 1.5)) * sv.transform;
            volumes.push_back(std::move(sv));
        }
        scene_ = std::make_unique<Scene>(test_scene(std::move(volumes)));
        scene_->width = scene_->height = 96;
        scene_->camera.eye = {30.0, 42.0, 68.0};
        scene_->render.shaders = ShaderScheme::PerCount;
        reference_ = std::make_unique<Frame>(timed_reference("many-volumes", *scene_));
    }
    static void TearDownTestSuite() {
        reference_.reset();
        scene_.reset();
    }

    static inline std::unique_ptr<Scene> scene_;
    static inline std::unique_ptr<Frame> reference_; // shared by every renderer
};

TEST_P(ManyVolumes, MatchesReference) {
    const std::string label = "many-volumes-" + GetParam();
    ASSERT_EQ(scene_->volumes.size(), 64u);
    expect_lit(label, reference_->image, *scene_);
    const Frame actual = render(GetParam(), *scene_);
    EXPECT_GT(actual.stats.samples, 0u);
    EXPECT_TRUE(images_match(label, actual.image, reference_->image, kReference));
}

INSTANTIATE_TEST_SUITE_P(, ManyVolumes, ::testing::ValuesIn(kGlRenderers), test_name);

// One past the limit: 65 volumes are an input error in every renderer, naming the limit and
// the way around (ManyVolumes renders 64, the limit).
class VolumeLimit : public ::testing::TestWithParam<std::string> {};

TEST_P(VolumeLimit, OnePastTheLimitIsAnInputError) {
    std::vector<SceneVolume> volumes;
    auto v = blob_volume({4, 4, 4}, {1.0, 1.0, 1.0}, 3);
    for (int i = 0; i < 65; ++i)
        volumes.push_back(centred_volume(v, {0, 0, 1}, 0.0, {1.0, 1.0, 1.0}, 0.5));
    Scene scene = test_scene(std::move(volumes));
    scene.render.shaders = ShaderScheme::PerCount;
    auto r = make_renderer(GetParam());
    try {
        r->set_scene(scene);
        ADD_FAILURE() << GetParam() << " took 65 volumes";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("at most 64 volumes, the scene has 65"), std::string::npos)
            << message;
        EXPECT_NE(message.find("merge volumes"), std::string::npos) << message;
    }
}

// The atlas limits, lowered by VOLFUSE_MAX_ATLAS_BYTES: a brick that alone passes an
// atlas' bytes, and bricks that need more than the 8 atlases a scene binds.
TEST_P(VolumeLimit, AtlasLimitsAreInputErrors) {
    Scene scene = test_scene({centred_volume(blob_volume({37, 29, 41}, {1.0, 1.0, 1.0}, 4),
                                             {0, 0, 1}, 0.0, {1.0, 1.0, 1.0}, 0.5)});
    scene.render.brick_size = 8; // 120 bricks of 11^3 float texels, 5324 bytes each
    auto expect_error = [&](const char* bytes, const std::string& expected) {
        setenv("VOLFUSE_MAX_ATLAS_BYTES", bytes, 1);
        auto r = make_renderer(GetParam());
        try {
            r->set_scene(scene);
            ADD_FAILURE() << GetParam() << " took the scene under " << bytes << " bytes";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
        unsetenv("VOLFUSE_MAX_ATLAS_BYTES");
    };
    expect_error("4000", "in one brick for the " + GetParam() + " renderer");
    expect_error("40000", "atlases of up to 0 MiB for the scene's volumes, at most 8 are bound");
}

INSTANTIATE_TEST_SUITE_P(, VolumeLimit, ::testing::ValuesIn(kGlRenderers), test_name);

// ---------------------------------------------------------------------------------------
// GpuBudget: render.gpu_memory too small for a volume at full resolution.

class GpuBudget : public ::testing::TestWithParam<std::string> {
protected:
    // Renders `scene` under `budget` bytes and checks that volume 0 was drawn from `level`,
    // and that the image is the downsampled volume's: the same renderer given
    // downsample(volume, 2^level) directly (the same texels: the seam bound), and the
    // reference of that volume (kReference).
    void expect_level(const std::string& name, Scene scene, std::uint64_t budget, int level) {
        const std::string& renderer = GetParam();
        const std::string label = "budget-" + name + "-" + renderer;
        scene.render.gpu_memory = budget;
        const Frame budgeted = render(renderer, scene);
        EXPECT_EQ(budgeted.stats.levels, std::vector<int>{level});
        EXPECT_GT(budgeted.stats.pyramid_bytes, 0u);
        EXPECT_LE(budgeted.stats.volume_bytes, budget * 11 / 10); // estimated before packing
        Scene downsampled = scene;
        downsampled.render.gpu_memory = 0;
        downsampled.volumes[0].volume =
            std::make_shared<Volume>(downsample(*scene.volumes[0].volume, 1 << level));
        const Frame direct = render(renderer, downsampled);
        EXPECT_EQ(direct.stats.levels, std::vector<int>{0});
        expect_lit(label, direct.image, scene);
        EXPECT_TRUE(images_match(label + "-direct", budgeted.image, direct.image, kSeams));
        const Frame reference = render("reference", downsampled);
        EXPECT_TRUE(
            images_match(label + "-reference", budgeted.image, reference.image, kReference));
    }
};

TEST_P(GpuBudget, FloatVolumeDrawnFromTheLevelThatFits) {
    // 64^3 float: 67^3 texels of 4 bytes with the apron, 1.2 MB; level 1 (32^3) takes 172 kB,
    // so a budget of 200 kB asks for level 1.
    auto v = blob_volume({64, 64, 64}, {0.6, 0.6, 0.6}, 31);
    Scene scene = near_scene(centred_volume(v, {1, 1, 0}, 20.0, {0.9, 0.6, 0.3}, 0.5));
    scene.width = scene.height = 96;
    expect_level("float", scene, 200 * 1024, 1);
}

TEST_P(GpuBudget, IntegerLevelsStayIntegers) {
    // The same blobs as uint8 values 0..255 (R16 at full resolution on llvmpipe, 2 bytes a
    // texel, 600 kB): their levels are uint8 too, rounded box averages, exact in R16 (or R8).
    // 100 kB asks for level 1 (35^3 texels, 86 kB).
    auto v = std::make_shared<Volume>(*blob_volume({64, 64, 64}, {0.6, 0.6, 0.6}, 32));
    std::vector<std::uint8_t> bytes;
    for (float x : v->values.to_floats())
        bytes.push_back(std::uint8_t(std::lround(255.0f * x)));
    v->values = VoxelData::owned(std::move(bytes));
    v->source_type = VoxelType::U8;
    v->compute_range();
    EXPECT_EQ(downsample(*v, 2).values.type(), VoxelType::U8);
    SceneVolume sv = centred_volume(v, {0, 1, 1}, 35.0, {0.4, 0.8, 0.9}, 0.5);
    sv.window_lo = 0.0;
    sv.window_hi = 255.0;
    sv.shading.enabled = true;
    Scene scene = near_scene(sv);
    scene.width = scene.height = 96;
    scene.render.gradients = GradientMode::CentralDifferences; // 2 bytes a texel, no more
    expect_level("uint8", scene, 100 * 1024, 1);
}

// Blobs in one octant of a 64^3 float volume, zero elsewhere (where the transfer function
// is transparent), in bricks of 16: 64 bricks of 19^3 texels, of which the 3x3x3 at the
// octant (its own and those whose apron reaches into it) may hold something a sample can
// see.
Scene octant_scene() {
    auto v = std::make_shared<Volume>(*blob_volume({64, 64, 64}, {0.6, 0.6, 0.6}, 34));
    std::vector<float> values = v->values.to_floats();
    for (int k = 0; k < 64; ++k)
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i)
                values[std::size_t((k * 64 + j) * 64 + i)] =
                    i >= 32 || j >= 32 || k >= 32
                        ? 0.0f
                        : std::min(1.0f, 1.5f * values[std::size_t((k * 64 + j) * 64 + i)]);
    v->values = std::move(values);
    v->compute_range();
    Scene scene = near_scene(centred_volume(v, {1, 0, 1}, 25.0, {0.9, 0.5, 0.2}, 1.0));
    scene.camera.eye *= 0.7; // the octant fills more of the image
    scene.width = scene.height = 96;
    scene.render.brick_size = 16;
    return scene;
}
constexpr std::uint64_t kOctantBrickBytes = 19 * 19 * 19 * 4;

TEST_P(GpuBudget, EmptyBricksTakeNoMemory) {
    // 40 bricks' worth: not the volume's 64, enough for the at most 27 that are not empty,
    // which are then drawn at full resolution: the image is the one of the whole budget.
    Scene scene = octant_scene();
    const Frame full = render(GetParam(), scene);
    scene.render.gpu_memory = 40 * kOctantBrickBytes;
    const Frame budgeted = render(GetParam(), scene);
    ASSERT_EQ(budgeted.stats.brick_levels.size(), 1u);
    EXPECT_GE(budgeted.stats.brick_levels[0], 8u);
    EXPECT_LE(budgeted.stats.brick_levels[0], 27u);
    EXPECT_EQ(budgeted.stats.bricks, budgeted.stats.brick_levels[0]);
    EXPECT_EQ(budgeted.stats.levels, std::vector<int>{0});
    const std::string label = "budget-empty-" + GetParam();
    expect_lit(label, full.image, scene);
    EXPECT_TRUE(images_match(label, budgeted.image, full.image, kSeams));
}

TEST_P(GpuBudget, BricksNearestTheCameraAreRefinedFirst) {
    // 18 bricks' worth: level 1 (8 bricks) fits, and about 10 level-0 bricks beside it:
    // those nearest the eye. The image is closer to the full-resolution one than level 1's
    // (the volume's level 1 given directly). The atlas may pass the budget by its packing's
    // slack (the budget counts bricks).
    Scene scene = octant_scene();
    const Frame full = render(GetParam(), scene);
    scene.render.gpu_memory = 18 * kOctantBrickBytes;
    const Frame mixed = render(GetParam(), scene);
    ASSERT_EQ(mixed.stats.brick_levels.size(), 2u);
    EXPECT_GT(mixed.stats.brick_levels[0], 4u);
    EXPECT_GT(mixed.stats.brick_levels[1], 0u);
    EXPECT_LE(mixed.stats.volume_bytes, 18 * kOctantBrickBytes * 13 / 10);
    Scene level1 = scene; // the volume's level 1 given directly, full budget
    level1.render.gpu_memory = 0;
    level1.volumes[0].volume = std::make_shared<Volume>(downsample(*scene.volumes[0].volume, 2));
    const Frame coarse = render(GetParam(), level1);
    const std::string label = "budget-mixed-" + GetParam();
    expect_lit(label, mixed.image, scene);
    const double mixed_db = compare_images(mixed.image, full.image).psnr_db;
    const double coarse_db = compare_images(coarse.image, full.image).psnr_db;
    std::cout << "[psnr] " << label << ": mixed " << mixed_db << " dB, level 1 " << coarse_db
              << " dB against full resolution\n";
    EXPECT_GT(mixed_db, coarse_db);
    EXPECT_GT(coarse_db, 25.0);
}

TEST_P(GpuBudget, BricksFollowTheCamera) {
    // Under the mixed budget, a renderer turned to the far side uploads the bricks now
    // nearest the eye into its slots (free ones, then the least recently used) and draws
    // what a renderer set up for that view draws; turned back, the same image as at first.
    Scene scene = octant_scene();
    scene.render.gpu_memory = 18 * kOctantBrickBytes;
    Scene far_side = scene;
    far_side.camera = orbit(scene.camera, 180.0);
    auto r = make_renderer(GetParam());
    r->set_scene(scene);
    const Frame near = r->render(scene.camera);
    const Frame turned = r->render(far_side.camera);
    const Frame back = r->render(scene.camera);
    EXPECT_GT(turned.stats.bricks_uploaded, 0u);
    EXPECT_GT(back.stats.bricks_uploaded, 0u);
    EXPECT_LE(turned.stats.bricks, 18u);
    const Frame fresh = render(GetParam(), far_side);
    const std::string label = "budget-follow-" + GetParam();
    expect_lit(label, turned.image, scene);
    EXPECT_TRUE(images_match(label + "-turned", turned.image, fresh.image, kSeams));
    EXPECT_TRUE(images_match(label + "-back", back.image, near.image, kSeams));
}

TEST_P(GpuBudget, TooSmallForTheCoarsestLevelIsAnInputError) {
    Scene scene = test_scene({centred_volume(blob_volume({16, 16, 16}, {1.0, 1.0, 1.0}, 33),
                                             {0, 0, 1}, 0.0, {1.0, 1.0, 1.0}, 0.5)});
    scene.render.gpu_memory = 16; // the coarsest level, one voxel, stores 4^3 texels
    auto r = make_renderer(GetParam());
    try {
        r->set_scene(scene);
        ADD_FAILURE() << GetParam() << " took a 16-byte budget";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("render.gpu_memory: the " + GetParam() +
                                             " renderer cannot fit the scene's volumes"),
                  std::string::npos)
            << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(, GpuBudget, ::testing::ValuesIn(kGlRenderers), test_name);

// ---------------------------------------------------------------------------------------
// TallVolume: 256x256x2100 voxels, over llvmpipe's 2048 texels per axis, with brick_size 0.

// Spacing (4, 4, 1): a 1024x1024x2100 world box, tall enough to stand in a 48x96 image.
// Values in [0, 1], smooth at every scale the step sees: a central column (a Gaussian of
// 70 voxels sigma across) banded by a sinusoid of 350 voxels period along z, so that every
// brick face along z crosses structure, plus two off-centre blobs, one of them straddling
// k = 2048 where a volume cut at the 2048 limit would be cut. Separable, so it builds in
// about a second.
std::shared_ptr<Volume> tall_volume() {
    constexpr double kPi = 3.14159265358979323846;
    const glm::ivec3 dims(256, 256, 2100);
    auto v = std::make_shared<Volume>();
    v->dims = dims;
    v->source_type = VoxelType::F32;
    v->source = "procedural:tall";
    v->world_from_index = glm::scale(glm::dmat4(1.0), glm::dvec3(4.0, 4.0, 1.0));
    const auto gauss = [](double x, double c, double sigma) {
        const double d = (x - c) / sigma;
        return std::exp(-0.5 * d * d);
    };
    // xy factors of the column and the two blobs, then their z factors.
    std::vector<double> column_xy, blob1_xy, blob2_xy;
    for (int j = 0; j < dims.y; ++j)
        for (int i = 0; i < dims.x; ++i) {
            column_xy.push_back(0.9 * gauss(i, 127.5, 70.0) * gauss(j, 127.5, 70.0));
            blob1_xy.push_back(0.8 * gauss(i, 70.0, 30.0) * gauss(j, 180.0, 30.0));
            blob2_xy.push_back(0.7 * gauss(i, 190.0, 35.0) * gauss(j, 80.0, 35.0));
        }
    std::vector<float> values(v->voxel_count());
    std::size_t n = 0;
    for (int k = 0; k < dims.z; ++k) {
        const double bands = 0.55 + 0.45 * std::sin(2.0 * kPi * k / 350.0 + 0.3);
        const double blob1_z = gauss(k, 2040.0, 120.0);
        const double blob2_z = gauss(k, 400.0, 200.0);
        for (std::size_t ij = 0; ij < column_xy.size(); ++ij)
            values[n++] = float(std::min(1.0, column_xy[ij] * bands + blob1_xy[ij] * blob1_z +
                                                  blob2_xy[ij] * blob2_z));
    }
    v->values = std::move(values);
    v->compute_range();
    return v;
}

class TallVolume : public ::testing::TestWithParam<std::string> {
protected:
    // 48x96, perspective from an oblique eye, step 4 (one voxel across, four along z); the
    // transfer function's opacity unit is 100 world units so that rays through 1000 units of
    // structure stay translucent. brick_size 0 (auto): the renderers must brick it.
    static void SetUpTestSuite() {
        const auto start = std::chrono::steady_clock::now();
        SceneVolume sv = centred_volume(tall_volume(), {0, 0, 1}, 0.0, {1.0, 0.7, 0.4}, 0.5);
        std::cout << "[time] tall volume built: " << seconds_since(start) << " s\n";
        sv.tf = TransferFunction(sv.tf.points(), 100.0);
        scene_ = std::make_unique<Scene>(test_scene({std::move(sv)}));
        scene_->width = 48;
        scene_->height = 96;
        scene_->camera.eye = {2500.0, -5000.0, 800.0};
        scene_->camera.target = {0.0, 0.0, 0.0};
        scene_->camera.up = {0.0, 0.0, 1.0};
        scene_->camera.fov_y_deg = 30.0;
        scene_->render.step = 4.0;
        scene_->render.brick_size = 0;
        reference_ = std::make_unique<Frame>(timed_reference("tall-volume", *scene_));
    }
    static void TearDownTestSuite() {
        reference_.reset();
        scene_.reset(); // frees the volume's 550 MB
    }

    static inline std::unique_ptr<Scene> scene_;
    static inline std::unique_ptr<Frame> reference_; // shared by every renderer
};

TEST_P(TallVolume, MatchesReference) {
    const std::string label = "tall-volume-" + GetParam();
    ASSERT_GT(scene_->volumes[0].volume->dims.z, 2048);
    expect_lit(label, reference_->image, *scene_);
    const Frame actual = render(GetParam(), *scene_);
    EXPECT_GT(actual.stats.samples, 0u);
    EXPECT_TRUE(images_match(label, actual.image, reference_->image, kReference));
}

INSTANTIATE_TEST_SUITE_P(, TallVolume, ::testing::ValuesIn(kGlRenderers), test_name);

} // namespace
} // namespace volfuse::testing
