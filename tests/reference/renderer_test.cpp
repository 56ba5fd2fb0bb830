// The reference renderer as a Renderer: its name, early termination, threads, progress,
// and the errors it reports.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <stdexcept>

#include <volfuse/error.hpp>

#include "reference/reference_renderer.hpp"
#include "test_scenes.hpp"

namespace volfuse {
namespace {

// An opaque slab: 8 x 8 x 10 unit voxels, alpha 0.9 per unit, seen straight through.
Scene opaque_slab(bool early_termination) {
    Scene scene = testing::base_scene(8, 8, {1.0, 1.0, 1.0, 1.0});
    scene.render.early_termination = early_termination;
    scene.volumes.push_back(
        testing::scene_volume(testing::make_volume(
                                  {8, 8, 10}, [](int, int, int) { return 1.0; },
                                  glm::translate(glm::dmat4(1.0), glm::dvec3(-3.5, -3.5, -4.5))),
                              testing::constant_tf({0.8, 0.6, 0.4}, 0.9), 0.0, 1.0));
    scene.camera = testing::ortho_camera({0, 0, 20}, {0, 0, 0}, 6.0);
    return scene;
}

Frame render(const Scene& scene, ReferenceOptions options) {
    ReferenceRenderer renderer(std::move(options));
    renderer.set_scene(scene);
    return renderer.render(scene.camera);
}

TEST(ReferenceRenderer, NameAndFactory) {
    EXPECT_EQ(make_reference_renderer()->name(), "reference");
}

TEST(ReferenceRenderer, EarlyTerminationStopsRaysCloseToTheExactResult) {
    ReferenceOptions options;
    options.max_step = 0.125; // 80 sub-steps through the 10 units
    const Frame exact = render(opaque_slab(false), options);
    const Frame early = render(opaque_slab(true), options);
    // Exact: A = 1 - 0.1^10, so the pixel is the slab colour (the white background is
    // hidden). Early: the ray stops once A >= 0.99, i.e. after 2 units (16 sub-steps, 17
    // if rounding leaves A a hair under 0.99), so up to 1% of background shows through:
    // the difference stays below 0.01.
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(exact.image.at(3, 3)[c], glm::dvec3(0.8, 0.6, 0.4)[c], 1e-6);
        EXPECT_LT(std::abs(early.image.at(3, 3)[c] - exact.image.at(3, 3)[c]), 0.01);
    }
    EXPECT_EQ(exact.stats.samples, 64u * 80u);
    EXPECT_GE(early.stats.samples, 64u * 16u);
    EXPECT_LE(early.stats.samples, 64u * 17u);
    EXPECT_EQ(early.stats.rays, 64u);
}

TEST(ReferenceRenderer, ThreadCountDoesNotChangeThePicture) {
    const Scene scene = opaque_slab(true);
    ReferenceOptions one;
    one.threads = 1;
    one.max_step = 0.3;
    ReferenceOptions many = one;
    many.threads = 5;
    const Frame a = render(scene, one), b = render(scene, many);
    EXPECT_EQ(a.image.pixels, b.image.pixels);
    EXPECT_EQ(a.stats.samples, b.stats.samples);
}

TEST(ReferenceRenderer, ProgressRisesToOne) {
    std::vector<double> reports;
    ReferenceOptions options;
    options.threads = 1; // every row is then reported by the calling thread
    options.progress = [&](double f) { reports.push_back(f); };
    render(opaque_slab(true), options);
    ASSERT_EQ(reports.size(), 9u); // one a row, then 1.0
    for (std::size_t i = 1; i < reports.size(); ++i)
        EXPECT_GE(reports[i], reports[i - 1]);
    EXPECT_DOUBLE_EQ(reports.front(), 1.0 / 8.0);
    EXPECT_DOUBLE_EQ(reports.back(), 1.0);
}

TEST(ReferenceRenderer, ReportsBadInput) {
    ReferenceRenderer renderer;
    EXPECT_THROW(renderer.render(Camera{}), std::logic_error);
    Scene scene = opaque_slab(true);
    auto flat = std::make_shared<Volume>(*scene.volumes[0].volume);
    flat->world_from_index = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 0.0, 1.0));
    scene.volumes[0].volume = flat;
    try {
        renderer.set_scene(scene);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("volumes[0]"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
    }
    ReferenceOptions bad;
    bad.max_step = -1.0;
    EXPECT_THROW(ReferenceRenderer{bad}, std::invalid_argument);
}

} // namespace
} // namespace volfuse
