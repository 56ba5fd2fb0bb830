// Renderers sharing one scene's uploads (SceneResources), and progressive refinement over
// them: every rung's renderer draws what a renderer made for the rung's scene alone would,
// the last rung is the scene's own image, and the rungs approach it.
#include <gtest/gtest.h>
#include <stdexcept>

#include <volfuse/progressive.hpp>
#include <volfuse/renderer.hpp>

#include "../render/scenes.hpp"
#include "render/common/scene_resources.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

Scene blob_scene() {
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 7);
    Scene s = test_scene({centred_volume(v, {0, 1, 0}, 20.0, {1.0, 0.6, 0.3}, 0.3)});
    s.render.early_termination = true;
    return s;
}

// The same pixels: renderers sharing resources must not change a bit of the image.
void expect_identical(const std::string& name, const Image& a, const Image& b) {
    EXPECT_TRUE(images_match(name, a, b, {200.0, 0.0, 0.0}));
}

TEST(SharedResources, RenderersOfScenesThatDifferInStepSizeAndRendererShareOneUpload) {
    const Scene scene = blob_scene();
    Scene variant = scene;
    variant.render.step = 1.0;
    variant.width = variant.height = 64;
    auto first = make_renderer("raycast");
    first->set_scene(scene);
    ASSERT_TRUE(first->resources());
    for (const char* name : {"raycast", "cell-raycast", "cell-slice", "abuffer", "adaptive"}) {
        SCOPED_TRACE(name);
        auto shared = make_renderer(name);
        shared->set_scene(variant, first->resources());
        EXPECT_EQ(shared->resources(), first->resources()); // no second upload
        auto alone = make_renderer(name);
        alone->set_scene(variant);
        EXPECT_NE(alone->resources(), first->resources());
        expect_identical(std::string("shared-") + name, shared->render(variant.camera).image,
                         alone->render(variant.camera).image);
    }
    // Another transfer function, where the volume is drawn whole: the uploads stay, what
    // is occupied (the ray bounds) does not.
    Scene recoloured = variant;
    recoloured.volumes[0].tf = TransferFunction::preset("grayscale");
    for (const char* name : {"raycast", "cell-raycast", "abuffer"}) {
        SCOPED_TRACE(name);
        auto shared = make_renderer(name);
        shared->set_scene(recoloured, first->resources());
        EXPECT_EQ(shared->resources(), first->resources());
        auto alone = make_renderer(name);
        alone->set_scene(recoloured);
        expect_identical(std::string("shared-tf-") + name, shared->render(recoloured.camera).image,
                         alone->render(recoloured.camera).image);
    }
    // The cell renderers share the BSP cells as well: built once for both.
    auto raycast_cells = make_renderer("cell-raycast");
    raycast_cells->set_scene(scene, first->resources());
    const double with_cells = first->resources()->setup_ms();
    auto slice_cells = make_renderer("cell-slice");
    slice_cells->set_scene(scene, first->resources());
    EXPECT_EQ(first->resources()->setup_ms(), with_cells);
}

TEST(SharedResources, ASceneWithOtherVolumeDataOrPlacementIsRefused) {
    const Scene scene = blob_scene();
    auto first = make_renderer("raycast");
    first->set_scene(scene);
    Scene moved = scene;
    moved.volumes[0].transform[3][0] += 1.0;
    auto second = make_renderer("raycast");
    EXPECT_THROW(second->set_scene(moved, first->resources()), std::logic_error);
    Scene other = scene;
    other.volumes[0].volume = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 8);
    EXPECT_THROW(second->set_scene(other, first->resources()), std::logic_error);
    Scene bricked = scene;
    bricked.render.brick_size = 16;
    EXPECT_THROW(second->set_scene(bricked, first->resources()), std::logic_error);
}

TEST(Progressive, ARendererSwitchDrawsFromTheLevelsAndUploadsItIsGivenWhereTheyServe) {
    const Scene scene = blob_scene();
    ProgressiveRenderer first(scene, "raycast", 30.0);
    ASSERT_TRUE(first.resources());
    ASSERT_EQ(first.levels().uploads.size(), 2u); // levels 0 and 1 (48 voxels: no level 2)
    // Another renderer and transfer function over the same volume: the same level copies and
    // uploads at every level, and the same images as a progressive renderer with its own.
    Scene recoloured = scene;
    recoloured.volumes[0].tf = TransferFunction::preset("grayscale");
    ProgressiveRenderer shared(recoloured, "cell-raycast", 30.0, {}, {}, first.levels());
    EXPECT_EQ(shared.resources(), first.resources());
    EXPECT_EQ(shared.levels().volumes, first.levels().volumes);
    EXPECT_EQ(shared.levels().uploads, first.levels().uploads);
    ProgressiveRenderer alone(recoloured, "cell-raycast", 30.0);
    EXPECT_NE(alone.resources(), first.resources());
    EXPECT_NE(alone.levels().volumes.at(1), first.levels().volumes.at(1));
    for (std::size_t r = 0; r < shared.ladder().size(); ++r)
        expect_identical("progressive-shared-" + std::to_string(r),
                         shared.render(scene.camera, r).image, alone.render(scene.camera, r).image);
    // A moved volume keeps the level copies (the same voxels) but cannot be served by the
    // uploads (placed for the old transform): it gets its own.
    Scene moved = scene;
    moved.volumes[0].transform[3][1] += 2.0;
    ProgressiveRenderer own(moved, "raycast", 30.0, {}, {}, first.levels());
    EXPECT_EQ(own.levels().volumes, first.levels().volumes);
    EXPECT_NE(own.resources(), first.resources());
    EXPECT_NE(own.levels().uploads.at(1), first.levels().uploads.at(1));
    // Other volumes take nothing.
    Scene other = scene;
    other.volumes[0].volume = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 8);
    ProgressiveRenderer fresh(other, "raycast", 30.0, {}, {}, first.levels());
    EXPECT_NE(fresh.levels().volumes.at(1), first.levels().volumes.at(1));
    EXPECT_NE(fresh.levels().uploads.at(0), first.levels().uploads.at(0));
}

TEST(Progressive, TheLastRungIsTheScenesImageAndTheRungsApproachIt) {
    const Scene scene = blob_scene();
    for (const char* name : {"raycast", "cell-raycast", "cell-slice", "abuffer", "adaptive"}) {
        SCOPED_TRACE(name);
        ProgressiveRenderer progressive(scene, name, 30.0);
        const std::vector<Rung>& ladder = progressive.ladder();
        ASSERT_EQ(ladder.size(), 5u);
        EXPECT_EQ(ladder.front(), (Rung{1, 4, 4})); // 48 voxels: level 2 would leave 12
        for (std::size_t r = 0; r < ladder.size(); ++r)
            EXPECT_TRUE(progressive.costs().has_measured(r) || r > 0) << r;

        std::vector<Frame> frames;
        for (std::size_t r = 0; r < ladder.size(); ++r) {
            frames.push_back(progressive.render(scene.camera, r));
            EXPECT_EQ(frames.back().image.width, scene.width);
            EXPECT_EQ(frames.back().image.height, scene.height);
            EXPECT_TRUE(progressive.costs().has_measured(r));
        }
        const Frame plain = render(name, scene);
        expect_identical(std::string("progressive-top-") + name, frames.back().image, plain.image);
        // Coarser rungs: fewer samples, and none farther from the final image than the one
        // before (by more than 0.1 dB: on this smooth volume a finer step at the same image
        // size adds next to nothing), all above 30 dB.
        double previous = 0.0;
        for (std::size_t r = 0; r + 1 < ladder.size(); ++r) {
            const double psnr = compare_images(frames[r].image, plain.image).psnr_db;
            std::printf("%s rung %zu (%s): %.2f dB, %llu samples\n", name, r,
                        rung_label(ladder[r]).c_str(), psnr,
                        (unsigned long long)frames[r].stats.samples);
            EXPECT_GT(psnr, previous - 0.1) << rung_label(ladder[r]);
            EXPECT_GT(psnr, 30.0) << rung_label(ladder[r]);
            previous = psnr;
            if (frames[r].stats.samples > 0) {
                EXPECT_LT(frames[r].stats.samples, plain.stats.samples);
            }
        }
        // The coarse level's volume is an eighth of the full one on the GPU.
        EXPECT_LT(frames[0].stats.volume_bytes * 4, plain.stats.volume_bytes);
    }
}

TEST(Progressive, NearSpacingTakesFewerSamplesOnTheRungsBelowTheLast) {
    // The raycasters (cell-slice and abuffer draw near rungs uniform; the adaptive renderer's
    // rungs trade its data oracle for the depth one, which skips less of the empty space
    // around these blobs: more samples on some rungs).
    const Scene scene = blob_scene();
    for (const char* name : {"raycast", "cell-raycast"}) {
        SCOPED_TRACE(name);
        ProgressiveRenderer uniform(scene, name, 30.0);
        ProgressiveRenderer near(scene, name, 30.0, default_ladder(scene, Spacing::Near));
        const std::size_t last = near.ladder().size() - 1;
        const Frame plain = near.render(scene.camera, last);
        expect_identical(std::string("progressive-near-top-") + name, plain.image,
                         uniform.render(scene.camera, last).image);
        for (std::size_t r = 0; r < last; ++r) {
            const Frame a = uniform.render(scene.camera, r), b = near.render(scene.camera, r);
            const double psnr = compare_images(b.image, plain.image).psnr_db;
            std::printf("%s rung %zu: uniform %llu samples %.2f dB, near %llu samples %.2f dB\n",
                        name, r, (unsigned long long)a.stats.samples,
                        compare_images(a.image, plain.image).psnr_db,
                        (unsigned long long)b.stats.samples, psnr);
            EXPECT_LT(b.stats.samples, a.stats.samples) << rung_label(near.ladder()[r]);
            EXPECT_GT(psnr, 30.0) << rung_label(near.ladder()[r]);
        }
    }
}

TEST(Progressive, AnInterruptAbandonsARungBetweenItsParts) {
    // Two overlapping volumes: several BSP cells, the parts of the cell renderers' frames.
    Scene scene = blob_scene();
    scene.volumes.push_back(centred_volume(blob_volume({40, 32, 36}, {1.2, 1.0, 1.1}, 3), {1, 0, 0},
                                           35.0, {0.3, 0.6, 1.0}, 0.3));
    const Scene lone = blob_scene(); // the adaptive renderer draws one volume
    for (const char* name : {"raycast", "cell-raycast", "cell-slice", "abuffer", "adaptive"}) {
        SCOPED_TRACE(name);
        const bool banded = std::string(name) == "raycast" || std::string(name) == "adaptive";
        ProgressiveRenderer progressive(std::string(name) == "adaptive" ? lone : scene, name, 30.0);
        const std::size_t last = progressive.ladder().size() - 1;
        const Frame whole = progressive.render(scene.camera, last);
        int asked = 0;
        const std::optional<Frame> kept =
            progressive.render(scene.camera, last, [&] { return ++asked, false; });
        ASSERT_TRUE(kept);
        expect_identical(std::string("interruptible-") + name, kept->image, whole.image);
        const double predicted = progressive.costs().predicted(last);
        int asked_again = 0;
        const std::optional<Frame> abandoned =
            progressive.render(scene.camera, last, [&] { return ++asked_again, true; });
        int parts = banded ? 8 : int(whole.stats.cells);
        // abuffer: the ray bounds, the fill, the classification and 8 bands of the one group
        // with pixels (two volume boxes alone: at most 4 fragments a pixel, the array of 8).
        if (std::string(name) == "abuffer")
            parts = 3 + 8;
        std::printf("%s: %d parts\n", name, parts);
        EXPECT_GE(parts, 2);
        EXPECT_EQ(asked, parts - 1); // between every two parts
        EXPECT_FALSE(abandoned);
        EXPECT_EQ(asked_again, 1);                                 // at the first question
        EXPECT_EQ(progressive.costs().predicted(last), predicted); // not measured
        // The renderer draws on as before after an abandoned frame.
        expect_identical(std::string("after-abandoned-") + name,
                         progressive.render(scene.camera, last).image, whole.image);
    }
}

} // namespace
} // namespace volfuse::testing
