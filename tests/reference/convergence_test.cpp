// DESIGN.md §1: the reference's default step is small enough that halving it changes no
// pixel by more than 1e-4 (exact mode). Checked on a non-trivial scene, shaded and not: a rotated,
// anisotropic volume of overlapping Gaussian blobs, shaded, under a TF with colour and opacity
// ramps, crossed by a second, unrotated volume, seen in perspective.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <iostream>

#include "reference/reference_renderer.hpp"
#include "test_scenes.hpp"

namespace volfuse {
namespace {

double blob(const glm::dvec3& p, const glm::dvec3& centre, double radius) {
    const glm::dvec3 d = (p - centre) / radius;
    return std::exp(-glm::dot(d, d));
}

Scene blob_scene() {
    Scene scene = testing::base_scene(32, 32, {0.1, 0.1, 0.1, 1.0});
    const glm::dmat4 rotated =
        glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::normalize(glm::dvec3(1, 2, 0.5))) *
        glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.5, 2.0)) *
        glm::translate(glm::dmat4(1.0), glm::dvec3(-9.5, -7.5, -5.5));
    const auto blobs = testing::make_volume(
        {20, 16, 12},
        [](int i, int j, int k) {
            const glm::dvec3 p(i, j, k);
            return blob(p, {6, 5, 4}, 3.5) + 0.8 * blob(p, {13, 10, 7}, 3.0) +
                   0.6 * blob(p, {9, 11, 3}, 2.5);
        },
        rotated);
    const TransferFunction tf({{0.00, {0.0, 0.0, 0.0, 0.0}},
                               {0.20, {0.2, 0.4, 0.9, 0.0}},
                               {0.50, {0.9, 0.6, 0.3, 0.3}},
                               {0.85, {1.0, 1.0, 0.9, 0.8}}},
                              1.0);
    SceneVolume v = testing::scene_volume(blobs, tf, 0.0, 1.0);
    v.shading.enabled = true;
    scene.volumes.push_back(v);
    // A faint, unshaded ramp box through the middle: intervals with two volumes.
    const auto ramp = testing::make_volume(
        {8, 8, 8}, [](int i, int, int) { return double(i); },
        glm::translate(glm::dmat4(1.0), glm::dvec3(-3.5, -3.5, -3.5)));
    scene.volumes.push_back(
        testing::scene_volume(ramp, TransferFunction::preset("viridis"), 0.0, 7.0));
    scene.camera.eye = {30.0, -40.0, 20.0};
    scene.camera.target = {0.0, 0.0, 0.0};
    scene.camera.up = {0.0, 0.0, 1.0};
    scene.camera.fov_y_deg = 30.0;
    return scene;
}

Image render_with(const Scene& scene, double max_step) {
    ReferenceOptions options;
    options.max_step = max_step;
    ReferenceRenderer renderer(options);
    renderer.set_scene(scene);
    return renderer.render(scene.camera).image;
}

double max_difference(const Image& a, const Image& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        for (int c = 0; c < 4; ++c)
            m = std::max(m, double(std::abs(a.pixels[i][c] - b.pixels[i][c])));
    return m;
}

// The largest change of any pixel when the default step is halved; checks the picture
// has structure (a red range of at least 0.3), so the comparison is not of empty images.
double change_from_halving_default(const Scene& scene) {
    const double step = default_max_step(scene);
    const Image coarse = render_with(scene, step);
    const Image fine = render_with(scene, step / 2.0);
    double lo = 1.0, hi = 0.0;
    for (const glm::vec4& p : fine.pixels) {
        lo = std::min(lo, double(p.r));
        hi = std::max(hi, double(p.r));
    }
    EXPECT_GT(hi - lo, 0.3);
    const double change = max_difference(coarse, fine);
    std::cout << "[convergence] max pixel change halving " << step << ": " << change << "\n";
    return change;
}

TEST(ReferenceConvergence, ShadedHalvingTheDefaultStepChangesNoPixelByMoreThan1e4) {
    const Scene scene = blob_scene();
    EXPECT_DOUBLE_EQ(default_max_step(scene), 1.0 / 64.0); // min(step 0.5 / 8, spacing 1 / 64)
    EXPECT_LE(change_from_halving_default(scene), 1e-4);
}

TEST(ReferenceConvergence, UnshadedHalvingTheDefaultStepChangesNoPixelByMoreThan1e4) {
    Scene scene = blob_scene();
    scene.volumes[0].shading.enabled = false;
    EXPECT_DOUBLE_EQ(default_max_step(scene), 1.0 / 16.0); // min(step 0.5 / 8, spacing 1 / 16)
    EXPECT_LE(change_from_halving_default(scene), 1e-4);
}

} // namespace
} // namespace volfuse
