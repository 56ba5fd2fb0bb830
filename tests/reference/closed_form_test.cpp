// Known answers that pin the reference integrator itself (STYLE.md): a homogeneous slab,
// linear ramps along the ray, two overlapping media, a flat volume under shading, and
// the statistics. Orthographic cameras look straight down -z through boxes that cover
// the whole image, so every pixel's ray crosses the same, known stretch of each box.
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "reference/reference_renderer.hpp"
#include "test_scenes.hpp"

namespace volfuse {
namespace {

using testing::base_scene;
using testing::constant_tf;
using testing::make_volume;
using testing::ortho_camera;
using testing::scene_volume;

// The reference's output stores float, so closed forms hold to float precision.
constexpr double kTolerance = 1e-6;

Frame render_reference(const Scene& scene, double max_step) {
    ReferenceOptions options;
    options.max_step = max_step;
    ReferenceRenderer renderer(options);
    renderer.set_scene(scene);
    return renderer.render(scene.camera);
}

void expect_every_pixel(const Image& image, const glm::dvec4& expected) {
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 4; ++c)
                ASSERT_NEAR(image.at(x, y)[c], expected[c], kTolerance)
                    << "pixel (" << x << ", " << y << ") channel " << c;
}

glm::dvec4 over_background(const glm::dvec3& colour, double alpha, const glm::dvec4& bg) {
    return glm::dvec4(colour + (1.0 - alpha) * glm::dvec3(bg), alpha + (1.0 - alpha) * bg.a);
}

// Places an 8 x 8 x nz box of unit voxels centred on the z axis with its index z = -0.5
// face at world z = z_lo: world x, y in [-4, 4], z in [z_lo, z_lo + nz].
glm::dmat4 box_placement(double z_lo) {
    return glm::translate(glm::dmat4(1.0), glm::dvec3(-3.5, -3.5, z_lo + 0.5));
}

TEST(ReferenceClosedForm, HomogeneousSlab) {
    // C = c (1 - exp(-sigma L)), A = 1 - exp(-sigma L), sigma = -ln(1 - alpha) / unit.
    const glm::dvec3 c(0.9, 0.5, 0.2);
    const double alpha = 0.2, unit = 2.0, length = 10.0;
    const glm::dvec4 bg(0.1, 0.2, 0.3, 1.0);
    Scene scene = base_scene(16, 16, bg);
    scene.volumes.push_back(
        scene_volume(make_volume(
                         {8, 8, 10}, [](int, int, int) { return 7.0; }, box_placement(-5.0)),
                     constant_tf(c, alpha, unit), 0.0, 10.0));
    scene.camera = ortho_camera({0, 0, 20}, {0, 0, 0}, 6.0);
    const double a = 1.0 - std::exp(std::log(1.0 - alpha) / unit * length);
    // A step that does not divide the box: the sub-steps still add up exactly.
    const Frame frame = render_reference(scene, 0.3);
    expect_every_pixel(frame.image, over_background(c * a, a, bg));
    // Statistics: one ray a pixel, ceil(10 / 0.3) = 34 sub-steps of one volume each.
    EXPECT_EQ(frame.stats.rays, 256u);
    EXPECT_EQ(frame.stats.samples, 256u * 34u);
    EXPECT_GT(frame.stats.wall_ms, 0.0);
    EXPECT_EQ(frame.stats.gpu_ms, 0.0);
}

// 4 x 4 x 16 voxels whose value is the index k; window [0, 15] gives s = k / 15 at the
// voxel centres, linear in between and constant over the last half voxel at each face.
// The box spans world z in [-8, 8]; the ray from +z meets s = 1 over the first half unit,
// s falling linearly 1 -> 0 over the next 15 units, then s = 0 over the last half unit.
Scene ramp_scene(TransferFunction tf, const glm::dvec4& bg) {
    Scene scene = base_scene(8, 8, bg);
    scene.volumes.push_back(
        scene_volume(make_volume(
                         {4, 4, 16}, [](int, int, int k) { return double(k); },
                         glm::translate(glm::dmat4(1.0), glm::dvec3(-1.5, -1.5, -7.5))),
                     std::move(tf), 0.0, 15.0));
    scene.camera = ortho_camera({0, 0, 20}, {0, 0, 0}, 3.0);
    return scene;
}

TEST(ReferenceClosedForm, RampWithExtinctionLinearInS) {
    // sigma(s) = beta s exactly: one control point per table entry, with alpha chosen so
    // that -ln(1 - alpha) = beta s there, and the table interpolates linearly between them.
    // Constant colour c. Optical depth along the ray:
    //   tau = beta * (1 * 0.5 + integral of the linear ramp 1 -> 0 over 15 + 0 * 0.5)
    //       = beta * (0.5 + 7.5) = 8 beta,
    // so A = 1 - exp(-8 beta) and C = c A.
    const double beta = 0.35;
    const glm::dvec3 c(0.3, 0.7, 0.6);
    std::vector<ControlPoint> points;
    for (int k = 0; k < TransferFunction::kTableSize; ++k) {
        const double s = double(k) / double(TransferFunction::kTableSize - 1);
        points.push_back({s, glm::dvec4(c, -std::expm1(-beta * s))});
    }
    const glm::dvec4 bg(0.0, 0.0, 0.0, 1.0);
    const Scene scene = ramp_scene(TransferFunction(points, 1.0), bg);
    const double a = 1.0 - std::exp(-8.0 * beta);
    expect_every_pixel(render_reference(scene, 1e-3).image, over_background(c * a, a, bg));
}

// The light from a stretch of length L with constant sigma whose colour goes linearly
// from c0 (front) to c1 (back):
//   integral_0^L (c0 + (c1 - c0) x / L) sigma e^(-sigma x) dx
//     = c0 (1 - e^(-sigma L)) + (c1 - c0) (1 - e^(-sigma L) (1 + sigma L)) / (sigma L).
glm::dvec3 linear_colour_stretch(const glm::dvec3& c0, const glm::dvec3& c1, double sigma,
                                 double length) {
    const double e = std::exp(-sigma * length);
    return c0 * (1.0 - e) + (c1 - c0) * (1.0 - e * (1.0 + sigma * length)) / (sigma * length);
}

TEST(ReferenceClosedForm, RampWithColourLinearInS) {
    // Constant opacity, colour c(s) = (s, 1 - s, 0.5). Front to back: half a unit at s = 1,
    // 15 units of s 1 -> 0, half a unit at s = 0; each stretch by linear_colour_stretch,
    // attenuated by the stretches in front of it.
    const double alpha = 0.15;
    const double sigma = -std::log(1.0 - alpha);
    const auto colour = [](double s) { return glm::dvec3(s, 1.0 - s, 0.5); };
    const TransferFunction tf(
        {{0.0, glm::dvec4(colour(0.0), alpha)}, {1.0, glm::dvec4(colour(1.0), alpha)}}, 1.0);
    const glm::dvec4 bg(0.2, 0.2, 0.2, 1.0);
    const Scene scene = ramp_scene(tf, bg);
    const glm::dvec3 front = linear_colour_stretch(colour(1), colour(1), sigma, 0.5);
    const glm::dvec3 middle = linear_colour_stretch(colour(1), colour(0), sigma, 15.0);
    const glm::dvec3 back = linear_colour_stretch(colour(0), colour(0), sigma, 0.5);
    const glm::dvec3 c = front + std::exp(-sigma * 0.5) * middle + std::exp(-sigma * 15.5) * back;
    const double a = 1.0 - std::exp(-sigma * 16.0);
    // Midpoint sub-steps of 1e-3 leave an O(h^2) error of about 1e-8 here.
    expect_every_pixel(render_reference(scene, 1e-3).image, over_background(c, a, bg));
}

TEST(ReferenceClosedForm, OverlappingMediaMix) {
    // Box B spans z in [6, 16], box A z in [0, 10]; the ray from +z crosses B alone for 6
    // units, both for 4, A alone for 6. In the overlap extinctions add and the colour is
    // extinction-weighted: sigma = sA + sB, c = (sA cA + sB cB) / sigma.
    const glm::dvec3 ca(0.9, 0.1, 0.1), cb(0.1, 0.2, 0.9);
    const double sa = -std::log(1.0 - 0.15), sb = -std::log(1.0 - 0.25);
    const glm::dvec4 bg(0.0, 0.0, 0.0, 1.0);
    Scene scene = base_scene(8, 8, bg);
    const auto one = [](int, int, int) { return 1.0; };
    scene.volumes.push_back(scene_volume(make_volume({8, 8, 10}, one, box_placement(0.0)),
                                         constant_tf(ca, 0.15), 0.0, 1.0));
    scene.volumes.push_back(scene_volume(make_volume({8, 8, 10}, one, box_placement(6.0)),
                                         constant_tf(cb, 0.25), 0.0, 1.0));
    scene.camera = ortho_camera({0, 0, 40}, {0, 0, 0}, 6.0);

    // Front to back: (sigma, colour, length) of the three intervals.
    struct Stretch {
        double sigma;
        glm::dvec3 colour;
        double length;
    };
    const Stretch stretches[] = {
        {sb, cb, 6.0}, {sa + sb, (sa * ca + sb * cb) / (sa + sb), 4.0}, {sa, ca, 6.0}};
    glm::dvec3 c(0.0);
    double a = 0.0;
    for (const Stretch& s : stretches) {
        const double alpha = 1.0 - std::exp(-s.sigma * s.length);
        c += (1.0 - a) * alpha * s.colour;
        a += (1.0 - a) * alpha;
    }
    const Frame frame = render_reference(scene, 0.25);
    expect_every_pixel(frame.image, over_background(c, a, bg));
    // Samples: 24 + 16 * 2 + 24 sub-steps times active volumes.
    EXPECT_EQ(frame.stats.samples, 64u * (24u + 32u + 24u));

    // The order in which the scene lists the volumes does not matter.
    std::swap(scene.volumes[0], scene.volumes[1]);
    expect_every_pixel(render_reference(scene, 0.25).image, over_background(c, a, bg));
}

TEST(ReferenceClosedForm, ShadingOfAFlatVolumeIsAmbient) {
    // A constant volume has zero gradient everywhere (the edge-clamped neighbours repeat
    // the edge), so n = 0 and shade() leaves rgb * ambient: the slab closed form with
    // colour c * ambient.
    const glm::dvec3 c(0.8, 0.6, 0.4);
    const glm::dvec4 bg(0.0, 0.0, 0.0, 1.0);
    Scene scene = base_scene(8, 8, bg);
    SceneVolume v =
        scene_volume(make_volume(
                         {8, 8, 10}, [](int, int, int) { return 3.0; }, box_placement(-5.0)),
                     constant_tf(c, 0.1), 0.0, 10.0);
    v.shading.enabled = true;
    v.shading.ambient = 0.4;
    scene.volumes.push_back(v);
    scene.camera = ortho_camera({0, 0, 20}, {0, 0, 0}, 6.0);
    const double a = 1.0 - std::pow(0.9, 10.0);
    expect_every_pixel(render_reference(scene, 0.5).image, over_background(c * 0.4 * a, a, bg));
}

TEST(ReferenceClosedForm, EmptyRaysShowTheBackground) {
    const glm::dvec4 bg(0.25, 0.5, 0.75, 0.5);
    Scene scene = base_scene(8, 8, bg);
    scene.volumes.push_back(
        scene_volume(make_volume(
                         {8, 8, 10}, [](int, int, int) { return 1.0; }, box_placement(-5.0)),
                     constant_tf({1, 1, 1}, 0.5), 0.0, 1.0));
    scene.camera = ortho_camera({100, 0, 20}, {100, 0, 0}, 6.0); // beside the box
    const Frame frame = render_reference(scene, 0.5);
    expect_every_pixel(frame.image, bg);
    EXPECT_EQ(frame.stats.samples, 0u);
    EXPECT_EQ(frame.stats.rays, 64u);
}

} // namespace
} // namespace volfuse
