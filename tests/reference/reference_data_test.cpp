// The reference's default step on real data (DESIGN.md §1: halving it changes no pixel by
// more than 1e-4): Colin27 (mricron ch2.nii.gz, 1 mm T1) under mri-brain, shaded, in exact
// mode, seen from the front at 16 x 16 pixels. Shaded real data is where the criterion is
// hardest: where the gradient passes near zero the shading normal turns within a fraction
// of a voxel, which is why the shaded default is 1/64 of a voxel (1/16 gives 3.3e-4 here).
#include <gtest/gtest.h>
#include <iostream>

#include <volfuse/io.hpp>

#include "reference/reference_renderer.hpp"
#include "testing.hpp"

namespace volfuse {
namespace {

TEST(ReferenceData, ShadedColin27ConvergesAtTheDefaultStep) {
    const auto path = testing::data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    Scene scene;
    scene.width = scene.height = 16;
    scene.render.early_termination = false;
    scene.render.step = 0.5;
    SceneVolume v;
    v.name = "colin27";
    v.volume = std::make_shared<Volume>(load_volume(path));
    v.window_lo = 0.0;
    v.window_hi = 255.0;
    v.tf = TransferFunction::preset("mri-brain");
    v.shading.enabled = true;
    scene.volumes.push_back(v);
    const Box3 box = world_bounds(v.world_from_index(), v.volume->dims);
    scene.camera.target = (box.lo + box.hi) * 0.5;
    scene.camera.eye =
        scene.camera.target + glm::dvec3(0.0, -1.5 * glm::length(box.hi - box.lo), 0.0);
    scene.camera.up = {0.0, 0.0, 1.0};

    const double step = default_max_step(scene);
    EXPECT_DOUBLE_EQ(step, 1.0 / 64.0); // 1 mm voxels / 64
    Image images[2];
    for (int i = 0; i < 2; ++i) {
        ReferenceOptions options;
        options.max_step = step / double(1 << i);
        ReferenceRenderer renderer(options);
        renderer.set_scene(scene);
        images[i] = renderer.render(scene.camera).image;
    }
    double change = 0.0, brightest = 0.0;
    for (std::size_t p = 0; p < images[0].pixels.size(); ++p) {
        brightest = std::max(brightest, double(images[1].pixels[p].r));
        for (int c = 0; c < 4; ++c)
            change =
                std::max(change, double(std::abs(images[0].pixels[p][c] - images[1].pixels[p][c])));
    }
    std::cout << "[convergence] Colin27 shaded, max pixel change halving " << step << ": " << change
              << "\n";
    EXPECT_GT(brightest, 0.3); // the head is in the picture
    EXPECT_LE(change, 1e-4);
}

} // namespace
} // namespace volfuse
