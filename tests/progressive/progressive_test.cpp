// The pieces of progressive refinement that need no GL: the ladder, the rung scenes, the
// cost model, the scheduler, magnification and reprojection.
#include <cmath>
#include <gtest/gtest.h>

#include <volfuse/progressive.hpp>

namespace volfuse {
namespace {

Scene scene_of(glm::ivec3 dims, int width, int height) {
    auto v = std::make_shared<Volume>();
    v->dims = dims;
    Scene s;
    s.width = width;
    s.height = height;
    SceneVolume sv;
    sv.volume = v;
    s.volumes.push_back(sv);
    return s;
}

TEST(Ladder, EveryRungIsFinerThanTheOneBeforeAndTheLastIsTheScene) {
    const std::vector<Rung> ladder = default_ladder(scene_of({181, 217, 181}, 512, 512));
    ASSERT_EQ(ladder.size(), 5u);
    EXPECT_EQ(ladder.front(), (Rung{2, 4, 4}));
    EXPECT_EQ(ladder.back(), (Rung{0, 1, 1}));
    for (std::size_t r = 1; r < ladder.size(); ++r) {
        EXPECT_LE(ladder[r].level, ladder[r - 1].level) << r;
        EXPECT_LE(ladder[r].step_scale, ladder[r - 1].step_scale) << r;
        EXPECT_LE(ladder[r].image_divisor, ladder[r - 1].image_divisor) << r;
        EXPECT_FALSE(ladder[r] == ladder[r - 1]) << r;
    }
}

TEST(Ladder, SmallVolumesAndImagesCapTheLevelsAndDivisors) {
    // 40 voxels: level 1 keeps 20 >= 16, level 2 would leave 10. 48 pixels: /2 leaves 24,
    // /4 would leave 12.
    const std::vector<Rung> ladder = default_ladder(scene_of({40, 64, 64}, 48, 64));
    for (const Rung& r : ladder) {
        EXPECT_LE(r.level, 1) << rung_label(r);
        EXPECT_LE(r.image_divisor, 2) << rung_label(r);
    }
    EXPECT_EQ(ladder.front(), (Rung{1, 4, 2}));
    EXPECT_EQ(ladder.back(), (Rung{0, 1, 1}));
    // A tiny image and volume: only the scene itself.
    EXPECT_EQ(default_ladder(scene_of({8, 8, 8}, 20, 20)),
              (std::vector<Rung>{{0, 4, 1}, {0, 2, 1}, {0, 1, 1}}));
}

TEST(Ladder, RungScenesScaleStepAndSizeAndDropTheOracleBelowTheTop) {
    Scene scene = scene_of({64, 64, 64}, 500, 300);
    scene.render.step = 0.5;
    scene.render.oracle = OracleMode::Data;
    auto coarse = std::make_shared<const Volume>();
    const Scene s = rung_scene(scene, Rung{1, 2, 4}, {coarse});
    EXPECT_EQ(s.width, 125);
    EXPECT_EQ(s.height, 75);
    EXPECT_DOUBLE_EQ(s.render.step, 1.0);
    EXPECT_EQ(s.volumes[0].volume, coarse);
    EXPECT_EQ(s.render.oracle, OracleMode::None);
    const Scene top = rung_scene(scene, Rung{0, 1, 1}, {});
    EXPECT_EQ(top.width, 500);
    EXPECT_EQ(top.volumes[0].volume, scene.volumes[0].volume);
    EXPECT_EQ(top.render.oracle, OracleMode::Data);
    EXPECT_EQ(rung_scene(scene, Rung{0, 1, 3}, {}).width, 167); // rounded up
}

TEST(Ladder, NearSpacingTakesTheDepthOracleBelowTheLastRung) {
    const Scene scene = scene_of({181, 217, 181}, 512, 512);
    const std::vector<Rung> near = default_ladder(scene, Spacing::Near);
    const std::vector<Rung> uniform = default_ladder(scene);
    ASSERT_EQ(near.size(), uniform.size());
    for (std::size_t r = 0; r + 1 < near.size(); ++r) {
        EXPECT_EQ(near[r].spacing, Spacing::Near) << r;
        Rung same = near[r];
        same.spacing = Spacing::Uniform;
        EXPECT_EQ(same, uniform[r]) << r; // only the spacing differs
        EXPECT_EQ(rung_scene(scene, near[r], {std::make_shared<const Volume>()}).render.oracle,
                  OracleMode::Depth);
    }
    EXPECT_EQ(near.back(), Rung{}); // the scene itself, its own oracle
    EXPECT_EQ(rung_label(near[1]), "L1 s2 near /4");
    // Without volumes there is nothing to space.
    for (const Rung& r : default_ladder(Scene{}, Spacing::Near))
        EXPECT_EQ(r.spacing, Spacing::Uniform);
}

TEST(CostModel, FitsALineThroughTheMeasuredRungs) {
    const std::vector<Rung> ladder{{0, 4, 4}, {0, 2, 2}, {0, 1, 2}, {0, 1, 1}};
    CostModel costs(ladder, 256, 256);
    EXPECT_EQ(costs.predicted(3), 0.0); // nothing measured yet
    // work = pixels / step scale: 1024, 8192, 16384, 65536; cost 2 + work / 1000 ms.
    costs.measured(0, 2.0 + 1.024);
    EXPECT_NEAR(costs.predicted(1), 3.024 * 8.0, 1e-9); // one point: proportional
    costs.measured(1, 2.0 + 8.192);
    EXPECT_NEAR(costs.predicted(2), 2.0 + 16.384, 1e-9);
    EXPECT_NEAR(costs.predicted(3), 2.0 + 65.536, 1e-9);
    EXPECT_EQ(costs.first_within(20.0), 2u);
    EXPECT_EQ(costs.first_within(1.0), 0u); // none fits: the lowest
    EXPECT_EQ(costs.first_within(1000.0), 3u);
    // A measured rung's own frames win over the line, averaged.
    costs.measured(3, 100.0);
    costs.measured(3, 50.0);
    EXPECT_NEAR(costs.predicted(3), 75.0, 1e-9);
}

TEST(Scheduler, StartsWithinBudgetAndClimbsToTheTop) {
    CostModel costs({{0, 4, 4}, {0, 2, 2}, {0, 1, 1}}, 64, 64);
    costs.measured(0, 5.0);
    costs.measured(1, 20.0);
    costs.measured(2, 80.0);
    RefinementScheduler scheduler(3, 30.0);
    EXPECT_FALSE(scheduler.next());
    scheduler.view_changed(costs);
    ASSERT_TRUE(scheduler.next());
    EXPECT_EQ(*scheduler.next(), 1u);
    scheduler.drawn(1);
    EXPECT_EQ(*scheduler.next(), 2u);
    scheduler.view_changed(costs); // input mid-climb: back to the budget's rung
    EXPECT_EQ(*scheduler.next(), 1u);
    scheduler.drawn(1);
    scheduler.drawn(2);
    EXPECT_FALSE(scheduler.next()); // final
}

TEST(Resample, MagnifiesALinearRampExactlyInsideAndClampsAtTheEdges) {
    Image small(4, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            small.at(x, y) = glm::vec4(float(x), float(y), 0.0f, 1.0f);
    const Image big = resample_image(small, 16, 8);
    // Big pixel x has its centre at small position (x + 0.5) / 4, i.e. small pixel
    // (x + 0.5) / 4 - 0.5, clamped to [0, 3].
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            const float ex = std::clamp((x + 0.5f) / 4.0f - 0.5f, 0.0f, 3.0f);
            const float ey = std::clamp((y + 0.5f) / 4.0f - 0.5f, 0.0f, 1.0f);
            EXPECT_NEAR(big.at(x, y).r, ex, 1e-5) << x << "," << y;
            EXPECT_NEAR(big.at(x, y).g, ey, 1e-5) << x << "," << y;
        }
    EXPECT_EQ(resample_image(small, 4, 2).pixels, small.pixels);
}

Camera looking_at_origin(glm::dvec3 eye) {
    Camera c;
    c.eye = eye;
    c.target = glm::dvec3(0.0);
    c.up = {0.0, 1.0, 0.0};
    c.fov_y_deg = 40.0;
    return c;
}

TEST(Reproject, TheSameCameraGivesTheSameImage) {
    Image image(32, 24);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x)
            image.at(x, y) = glm::vec4(x / 32.0f, y / 24.0f, 0.5f, 1.0f);
    const Camera c = looking_at_origin({0.0, 0.0, 5.0});
    const Image same = reproject(image, c, c, glm::vec4(0.0f));
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        EXPECT_NEAR(glm::length(same.pixels[i] - image.pixels[i]), 0.0f, 1e-4f) << i;
}

TEST(Reproject, ABillboardMovesAsThePlaneThroughTheTargetDoes) {
    // An image of one bright pixel at the centre: seen from a camera moved sideways by d
    // with the same view direction, the target plane point at the old centre lies d to the
    // left of the new view's centre, so the bright spot moves left by d over the plane's
    // pixel size.
    const int n = 64;
    Image image(n, n, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int y = 30; y < 34; ++y)
        for (int x = 30; x < 34; ++x)
            image.at(x, y) = glm::vec4(1.0f);
    Camera from;
    from.projection = Projection::Orthographic;
    from.eye = {0.0, 0.0, 5.0};
    from.target = glm::dvec3(0.0);
    from.height = 2.0; // 64 pixels over 2 world units: 1/32 a pixel
    Camera to = from;
    to.eye.x += 0.25; // 8 pixels
    to.target.x += 0.25;
    const Image moved = reproject(image, from, to, glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    EXPECT_NEAR(moved.at(23, 31).r, 1.0f, 1e-5f); // old pixel 31, 8 to the left
    EXPECT_NEAR(moved.at(31, 31).r, 0.0f, 1e-5f);
    EXPECT_NEAR(moved.at(63, 31).b, 1.0f, 1e-5f); // beyond the old image: background
    EXPECT_NEAR(moved.at(50, 31).b, 0.0f, 1e-5f);
}

} // namespace
} // namespace volfuse
