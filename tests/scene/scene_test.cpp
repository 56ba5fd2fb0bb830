// The scene loader against docs/scene-format.md: a full scene parses to the values it states,
// defaults apply, every kind of error names the file and JSON path, files resolve relative to
// the scene and load once, the procedural kinds have their documented values, and the demo
// scene shows two overlapping, differently oriented volumes.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <volfuse/camera.hpp>
#include <volfuse/error.hpp>
#include <volfuse/scene_loader.hpp>

#include "procedural.hpp"
#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::InputError;
using volfuse::Scene;

namespace {

Scene parse(const std::string& json, const fs::path& base = {}) {
    return volfuse::parse_scene(json, base, "t.json");
}

// The InputError message parsing `json` throws ("" when it does not throw).
std::string error_of(const std::string& json, const fs::path& base = {}) {
    try {
        parse(json, base);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A scene with one small procedural volume whose entry gets `volume_extra` and whose top level
// gets `top_extra` (both JSON members with a leading comma, or empty).
std::string one_volume(const std::string& volume_extra, const std::string& top_extra = "") {
    return R"({"volumes": [{"file": "procedural", "procedural": {"kind": "constant", "size": [4, 4, 4]})" +
           volume_extra + "}]" + top_extra + "}";
}

fs::path scratch_dir(const std::string& name) {
    fs::path dir = volfuse::testing::output_dir() / ("scene_test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A 3x2x2 uint8 NRRD with values 0..11 and 2 mm spacing along every axis.
void write_tiny_nrrd(const fs::path& path) {
    std::ofstream out(path, std::ios::binary);
    out << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 2 2\nspacings: 2 2 2\nencoding: raw\n\n";
    for (char v = 0; v < 12; ++v)
        out.put(v);
}

} // namespace

TEST(SceneLoader, FullSceneParsesToTheValuesItStates) {
    const Scene s = parse(R"({
      "camera": {"projection": "orthographic", "eye": [1, -300, 2], "target": [1, 0, 2],
                 "up": [0, 0, 1], "fov": 45, "height": 120},
      "image": {"size": [320, 200], "background": [0.1, 0.2, 0.3]},
      "volumes": [
        {"name": "ball", "file": "procedural",
         "procedural": {"kind": "sphere", "size": [9, 7, 5], "spacing": [1, 2, 3], "value": 10},
         "transform": {"translate": [5, 6, 7], "rotate": {"axis": [0, 0, 2], "angle": 90},
                       "scale": [2, 2, 2]},
         "window": [1, 9],
         "transfer_function": {"points": [[1, 1, 0, 0, 0.5], [0, 0, 0, 1, 0]], "opacity_unit": 2,
                               "preintegrated": true},
         "shading": {"enabled": true, "ambient": 0.1, "diffuse": 0.8, "specular": 0.5,
                     "shininess": 16}},
        {"file": "procedural", "procedural": {"kind": "ramp", "size": [5, 1, 1]},
         "transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 10,20,30,1],
         "transfer_function": {"preset": "viridis"}}
      ],
      "render": {"renderer": "reference", "step": 0.25, "early_termination": false,
                 "brick_size": 32, "gradients": "central-differences", "oracle": "data",
                 "oracle_threshold": 0.05}
    })");
    EXPECT_EQ(s.source, "t.json");
    EXPECT_EQ(s.camera.projection, volfuse::Projection::Orthographic);
    EXPECT_EQ(s.camera.eye, glm::dvec3(1, -300, 2));
    EXPECT_EQ(s.camera.target, glm::dvec3(1, 0, 2));
    EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.camera.fov_y_deg, 45.0);
    EXPECT_EQ(s.camera.height, 120.0);
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 200);
    EXPECT_EQ(s.background, glm::dvec4(0.1, 0.2, 0.3, 1.0)); // alpha defaults to 1
    ASSERT_EQ(s.volumes.size(), 2u);

    const volfuse::SceneVolume& ball = s.volumes[0];
    EXPECT_EQ(ball.name, "ball");
    EXPECT_EQ(ball.volume->dims, glm::ivec3(9, 7, 5));
    const glm::dmat4 expected =
        glm::translate(glm::dmat4(1.0), glm::dvec3(5, 6, 7)) *
        glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 0, 1)) *
        glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(ball.transform[c][r], expected[c][r], 1e-12) << c << "," << r;
    EXPECT_EQ(ball.window_lo, 1.0);
    EXPECT_EQ(ball.window_hi, 9.0);
    ASSERT_EQ(ball.tf.points().size(), 2u); // sorted by s
    EXPECT_EQ(ball.tf.points()[0].s, 0.0);
    EXPECT_EQ(ball.tf.points()[1].rgba, glm::dvec4(1, 0, 0, 0.5));
    EXPECT_EQ(ball.tf.opacity_unit(), 2.0);
    EXPECT_TRUE(ball.preintegrated);
    EXPECT_TRUE(ball.shading.enabled);
    EXPECT_EQ(ball.shading.ambient, 0.1);
    EXPECT_EQ(ball.shading.diffuse, 0.8);
    EXPECT_EQ(ball.shading.specular, 0.5);
    EXPECT_EQ(ball.shading.shininess, 16.0);

    const volfuse::SceneVolume& ramp = s.volumes[1];
    EXPECT_EQ(ramp.name, "ramp"); // procedural volumes are named after their kind
    EXPECT_EQ(ramp.transform[3], glm::dvec4(10, 20, 30, 1));
    EXPECT_EQ(ramp.window_lo, 0.0); // the data range
    EXPECT_EQ(ramp.window_hi, 1.0);
    EXPECT_EQ(ramp.tf.points().size(),
              volfuse::TransferFunction::preset("viridis").points().size());
    EXPECT_FALSE(ramp.shading.enabled);

    EXPECT_EQ(s.render.renderer, "reference");
    EXPECT_EQ(s.render.step, 0.25);
    EXPECT_FALSE(s.render.early_termination);
    EXPECT_EQ(s.render.brick_size, 32);
    EXPECT_EQ(s.render.gradients, volfuse::GradientMode::CentralDifferences);
    EXPECT_EQ(s.render.oracle, volfuse::OracleMode::Data);
    EXPECT_EQ(s.render.oracle_threshold, 0.05);
}

TEST(SceneLoader, DefaultsFrameTheUnionOfTheVolumes) {
    // A 10x20x30 box centred on the origin, shifted by (100, 0, 0).
    const Scene s = parse(R"({"volumes": [{"file": "procedural",
        "procedural": {"kind": "constant", "size": [10, 20, 30], "value": 4},
        "transform": {"translate": [100, 0, 0]}}]})");
    const double radius = 0.5 * std::sqrt(10.0 * 10 + 20 * 20 + 30 * 30); // the bounding sphere
    EXPECT_EQ(s.width, 512);
    EXPECT_EQ(s.height, 512);
    EXPECT_EQ(s.background, glm::dvec4(0, 0, 0, 1));
    EXPECT_EQ(s.camera.projection, volfuse::Projection::Perspective);
    EXPECT_EQ(s.camera.fov_y_deg, 30.0);
    EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
    EXPECT_NEAR(glm::length(s.camera.target - glm::dvec3(100, 0, 0)), 0.0, 1e-9);
    // VTK's ResetCamera on a square image: the sphere fits the 30-degree view from -y.
    const double distance = radius / std::sin(glm::radians(15.0));
    EXPECT_NEAR(glm::length(s.camera.eye - glm::dvec3(100, -distance, 0)), 0.0, 1e-9);
    EXPECT_NEAR(s.camera.height, 2.0 * radius, 1e-9);
    const volfuse::SceneVolume& v = s.volumes[0];
    EXPECT_EQ(v.name, "constant");
    EXPECT_EQ(v.window_lo, 3.0); // a single value v gets the window [v - 1, v]
    EXPECT_EQ(v.window_hi, 4.0);
    EXPECT_EQ(v.tf.points().size(), volfuse::TransferFunction::preset("grayscale").points().size());
    EXPECT_EQ(v.tf.opacity_unit(), 1.0);
    EXPECT_EQ(s.render.renderer, ""); // none named: the CLI takes default_renderer()
    EXPECT_EQ(s.render.step, 0.5);
    EXPECT_TRUE(s.render.early_termination);
}

TEST(SceneLoader, UnknownKeysAreErrorsNamingTheirPath) {
    EXPECT_EQ(error_of(one_volume("", R"(, "camra": {})")).rfind("t.json: camra: unknown key", 0),
              0u);
    EXPECT_NE(
        error_of(one_volume(R"(, "shading": {"enable": true})"))
            .find("t.json: volumes[0].shading.enable: unknown key (expected one of: enabled,"),
        std::string::npos);
    EXPECT_NE(error_of(one_volume(R"(, "transform": {"rotate": {"axis": [0, 0, 1], "angel": 3}})"))
                  .find("volumes[0].transform.rotate.angel: unknown key"),
              std::string::npos);
}

// The default camera frames the box bounding the volumes and the meshes: the sphere about the
// target through the box's farthest corner fits the tighter of the vertical and horizontal
// fields of view (perspective) or the tighter side (orthographic), for every image shape; the
// image size given to parse_scene() in place of the file's is the one framed for.
TEST(SceneLoader, TheDefaultCameraFitsTheBoundingSphereToTheView) {
    // A 4x6x8 volume at the origin and a sphere of radius 1 at (10, 0, 0): the box is
    // [-2, 11] x [-3, 3] x [-4, 4], its centre (4.5, 0, 0).
    const std::string parts = R"("volumes": [{"file": "procedural",
        "procedural": {"kind": "constant", "size": [4, 6, 8], "value": 1}}],
        "meshes": [{"shape": {"kind": "sphere", "radius": 1},
                    "transform": {"translate": [10, 0, 0]}}])";
    const glm::dvec3 lo(-2, -3, -4), hi(11, 3, 4);
    const struct {
        int width, height;
        std::string camera; // JSON members of "camera"
        glm::dvec3 target;
    } cases[] = {
        {512, 512, "", 0.5 * (lo + hi)},
        {1024, 256, "", 0.5 * (lo + hi)}, // the vertical angle is the tighter
        {256, 1024, "", 0.5 * (lo + hi)}, // the horizontal angle is
        {300, 200, R"("fov": 60)", 0.5 * (lo + hi)},
        {200, 300, R"("projection": "orthographic")", 0.5 * (lo + hi)},
        {300, 200, R"("projection": "orthographic")", 0.5 * (lo + hi)},
        {512, 512, R"("target": [0, 0, 0])", glm::dvec3(0.0)}, // the sphere about the target
    };
    for (const auto& c : cases) {
        const std::string size =
            "[" + std::to_string(c.width) + ", " + std::to_string(c.height) + "]";
        const Scene s = parse("{" + parts + R"(, "image": {"size": )" + size + R"(}, "camera": {)" +
                              c.camera + "}}");
        SCOPED_TRACE(size + " " + c.camera);
        double radius = 0.0; // to the farthest corner from the target
        for (int i = 0; i < 8; ++i)
            radius =
                std::max(radius, glm::length(glm::dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y,
                                                        i & 4 ? hi.z : lo.z) -
                                             c.target));
        const double aspect = double(c.width) / double(c.height);
        const double half_y = glm::radians(s.camera.fov_y_deg) / 2.0;
        const double half_x = std::atan(std::tan(half_y) * aspect);
        // 1e-9 and 1e-12: the rounding of doubles in lengths of about 40 and a unit vector.
        EXPECT_NEAR(glm::length(s.camera.target - c.target), 0.0, 1e-9);
        const glm::dvec3 view = s.camera.target - s.camera.eye;
        EXPECT_NEAR(glm::length(glm::normalize(view) - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(view), radius / std::sin(std::min(half_x, half_y)), 1e-9);
        EXPECT_NEAR(s.camera.height, 2.0 * radius / std::min(aspect, 1.0), 1e-9);

        // So every corner of the box lands in the image (the sphere holds the box).
        const glm::dmat4 clip = volfuse::projection_matrix(s.camera, c.width, c.height, 0.1, 1e3) *
                                volfuse::view_matrix(s.camera);
        for (int i = 0; i < 8; ++i) {
            const glm::dvec4 p = clip * glm::dvec4(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y,
                                                   i & 4 ? hi.z : lo.z, 1.0);
            EXPECT_LE(std::abs(p.x / p.w), 1.0) << "corner " << i;
            EXPECT_LE(std::abs(p.y / p.w), 1.0) << "corner " << i;
        }
    }

    // --size is given to parse_scene() in place of image.size: the camera is framed for it.
    volfuse::SceneOverrides tall;
    tall.width = 256;
    tall.height = 1024;
    const Scene overridden = volfuse::parse_scene("{" + parts + "}", {}, "t.json", {}, tall);
    const Scene written = parse("{" + parts + R"(, "image": {"size": [256, 1024]}})");
    EXPECT_EQ(overridden.width, 256);
    EXPECT_EQ(overridden.height, 1024);
    EXPECT_EQ(overridden.camera.eye, written.camera.eye);
    EXPECT_EQ(overridden.camera.height, written.camera.height);

    // A given eye stays where it is; only the orthographic height is framed.
    const Scene eye = parse("{" + parts + R"(, "camera": {"eye": [4.5, -100, 0],
        "projection": "orthographic"}})");
    EXPECT_EQ(eye.camera.eye, glm::dvec3(4.5, -100, 0));
    EXPECT_NEAR(eye.camera.height, glm::length(hi - lo), 1e-9);
}

// Number messages print the value as the file wrote it: a float keeps its decimal point and
// every digit that reads back to it, an integer past long long is not wrapped.
TEST(SceneLoader, NumberMessagesPrintTheValueAsWritten) {
    const struct {
        std::string json, message;
    } cases[] = {
        {one_volume("", R"(, "image": {"size": [16.0, 16]})"),
         "t.json: image.size[0]: expected an integer, got 16.0"},
        {one_volume("", R"(, "image": {"size": [16, 1e3]})"),
         "t.json: image.size[1]: expected an integer, got 1000.0"},
        {one_volume("", R"(, "image": {"size": [18446744073709551615, 16]})"),
         "t.json: image.size[0]: expected an integer in [1, 16384], got 18446744073709551615"},
        {one_volume("", R"(, "image": {"size": [-9223372036854775808, 16]})"),
         "t.json: image.size[0]: expected an integer in [1, 16384], got -9223372036854775808"},
        {one_volume("", R"(, "camera": {"fov": 180.0})"),
         "t.json: camera.fov: expected a number in (0, 180), got 180.0"},
        {one_volume("", R"(, "camera": {"fov": 180.00000000000003})"),
         "t.json: camera.fov: expected a number in (0, 180), got 180.00000000000003"},
        {one_volume("", R"(, "render": {"step": -0.0})"),
         "t.json: render.step: expected a number > 0, got -0.0"},
        {one_volume("", R"(, "render": {"brick_size": 9223372036854775808})"),
         "t.json: render.brick_size: expected an integer in [0, 65536], got 9223372036854775808"},
        {one_volume("", R"(, "render": {"abuffer": {"paging": 1.5}})"),
         "t.json: render.abuffer.paging: expected true or false, got number"},
    };
    for (const auto& c : cases)
        EXPECT_EQ(error_of(c.json), c.message) << "json: " << c.json;
}

TEST(SceneLoader, WrongTypesAndRangesNameTheirPath) {
    const struct {
        std::string json, message;
    } cases[] = {
        {one_volume("", R"(, "camera": {"fov": "30"})"),
         "t.json: camera.fov: expected a number, got string"},
        {one_volume("", R"(, "camera": {"fov": 180})"),
         "t.json: camera.fov: expected a number in (0, 180), got 180"},
        {one_volume("", R"(, "camera": {"projection": "fisheye"})"),
         "t.json: camera.projection: expected \"perspective\" or \"orthographic\""},
        {one_volume("", R"(, "camera": {"eye": [0, 0]})"),
         "t.json: camera.eye: expected 3 numbers [x, y, z], got 2 elements"},
        {one_volume("", R"(, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})"),
         "t.json: camera.up: parallel to the view direction"},
        {one_volume("", R"(, "image": {"size": [512, 0]})"),
         "t.json: image.size[1]: expected an integer in [1, 16384], got 0"},
        {one_volume("", R"(, "image": {"size": [512.5, 10]})"),
         "t.json: image.size[0]: expected an integer, got 512.5"},
        {one_volume("", R"(, "image": {"background": [0, 0, 2]})"),
         "t.json: image.background[2]: expected a number in [0, 1], got 2"},
        {one_volume(R"(, "window": [5, 5])"), "t.json: volumes[0].window: expected hi > lo"},
        {one_volume("", R"(, "render": {"step": 0})"),
         "t.json: render.step: expected a number > 0, got 0"},
        {one_volume("", R"(, "render": {"early_termination": 1})"),
         "t.json: render.early_termination: expected true or false, got number"},
        {one_volume("", R"(, "render": {"brick_size": 4})"),
         "t.json: render.brick_size: expected 0 (auto) or at least 8, got 4"},
        {one_volume("", R"(, "render": {"gradients": "sobel"})"),
         "t.json: render.gradients: expected \"precomputed\" or \"central-differences\", got "
         "\"sobel\""},
        {one_volume("", R"(, "render": {"oracle": "maximum"})"),
         "t.json: render.oracle: expected \"none\", \"minimum\", \"data\" or \"depth\", got "
         "\"maximum\""},
        {one_volume("", R"(, "render": {"oracle_threshold": 0})"),
         "t.json: render.oracle_threshold: expected a number in (0, 1], got 0"},
        {one_volume("", R"(, "render": {"bsp": "slow"})"),
         "t.json: render.bsp: expected \"fast\" or \"minimum-complexity\", got \"slow\""},
        {one_volume(R"(, "shading": {"shininess": -1})"),
         "t.json: volumes[0].shading.shininess: expected a number > 0, got -1"},
        {one_volume(R"(, "transform": [1, 0, 0])"),
         "t.json: volumes[0].transform: expected 16 numbers"},
        {one_volume(R"(, "transform": {"scale": [1, 0, 1]})"),
         "t.json: volumes[0].transform.scale: expected non-zero scale factors"},
        {R"({"volumes": []})", "t.json: top level: expected at least one volume or mesh"},
        {R"({"volumes": {}})", "t.json: volumes: expected an array, got object"},
        {R"({"camera": {}})", "t.json: top level: expected at least one volume or mesh"},
        {R"([1, 2])", "t.json: top level: expected an object, got array"},
        {R"({"volumes": [{"name": "x"}]})", "t.json: volumes[0]: missing required key \"file\""},
        {R"({"volumes": [{"file": "procedural"}]})",
         "t.json: volumes[0]: missing required key \"procedural\""},
        {R"({"volumes": [{"file": "procedural", "procedural": {"kind": "cube"}}]})",
         "t.json: volumes[0].procedural.kind: expected \"sphere\", \"ramp\", \"constant\", "
         "\"blobs\" or \"potential\", got \"cube\""},
        {R"({"volumes": [{"file": "procedural", "procedural": {"kind": "ramp", "size": [4, 4, 4096]}}]})",
         "t.json: volumes[0].procedural.size[2]: expected an integer in [1, 2048], got 4096"},
        {R"({"volumes": [{"file": "a.nrrd", "procedural": {"kind": "ramp"}}]})",
         "t.json: volumes[0].procedural: only allowed with \"file\": \"procedural\""},
    };
    for (const auto& c : cases) {
        const std::string message = error_of(c.json);
        EXPECT_EQ(message.rfind(c.message, 0), 0u) << "json: " << c.json << "\ngot: " << message;
    }
}

TEST(SceneLoader, BadTransferFunctionPointsNameThePoint) {
    const std::string tf =
        R"(, "transfer_function": {"points": [[0, 0, 0, 0, 0], [0.5, 1, 1, 1, 0.5], )";
    EXPECT_EQ(error_of(one_volume(tf + "[1, 1, 1, 1]]}")),
              "t.json: volumes[0].transfer_function.points[2]: expected 5 numbers [s, r, g, b, a], "
              "got 4 elements");
    EXPECT_EQ(error_of(one_volume(tf + "[1.5, 1, 1, 1, 1]]}")),
              "t.json: volumes[0].transfer_function.points[2][0]: expected a number in [0, 1], "
              "got 1.5");
    EXPECT_EQ(error_of(one_volume(tf + "[1, 1, 1, \"x\", 1]]}")),
              "t.json: volumes[0].transfer_function.points[2][3]: expected a number, got string");
    EXPECT_EQ(
        error_of(one_volume(R"(, "transfer_function": {"points": []})")),
        "t.json: volumes[0].transfer_function.points: expected at least one point [s, r, g, b, a]");
    EXPECT_EQ(
        error_of(one_volume(
            R"(, "transfer_function": {"preset": "viridis", "points": [[0, 0, 0, 0, 0]]})")),
        "t.json: volumes[0].transfer_function: give either \"preset\" or \"points\", not both");
    const std::string preset =
        error_of(one_volume(R"(, "transfer_function": {"preset": "rainbow"})"));
    EXPECT_EQ(preset.rfind("t.json: volumes[0].transfer_function.preset: ", 0), 0u) << preset;
    EXPECT_NE(preset.find("rainbow"), std::string::npos) << preset;
}

TEST(SceneLoader, JsonSyntaxErrorsNameLineAndColumn) {
    const std::string message = error_of("{\n  \"volumes\": [\n    {\"file\": \"x\",, }\n  ]\n}");
    EXPECT_EQ(message.rfind("t.json:3:18: invalid JSON: ", 0), 0u) << message;
}

// Found by fuzz_scene: a number past the doubles' range escaped as nlohmann's out_of_range
// (error 406) instead of an InputError.
TEST(SceneLoader, NumbersPastTheDoublesRangeNameTheirPath) {
    EXPECT_EQ(error_of(one_volume("", R"(, "camera": {"fov": 1e999})")),
              "t.json: camera.fov: expected a number within +-1.8e308, got 1e999");
    EXPECT_EQ(error_of(R"({"volumes": [{"file": "a", "window": [0, -7E7777]}]})"),
              "t.json: volumes[0].window[1]: expected a number within +-1.8e308, got -7E7777");
    EXPECT_EQ(error_of("1e400"),
              "t.json: top level: expected a number within +-1.8e308, got 1e400");
}

// Issue 14 item 4: a scene nested 300000 levels deep does not overflow the stack. nlohmann's
// parser and destructor do not recurse, and messages show only numbers as written (dump()
// recurses once per level); the raw sidecar's messages are tested the same way.
TEST(SceneLimits, DeeplyNestedScenesAreRefusedWithoutOverflowingTheStack) {
    const std::size_t depth = 300000;
    const std::string nested = std::string(depth, '[') + std::string(depth, ']');
    EXPECT_EQ(error_of(nested), "t.json: top level: expected an object, got array");
    EXPECT_EQ(error_of(R"({"volumes": [)" + nested + "]}"),
              "t.json: volumes[0]: expected an object, got array");
    EXPECT_EQ(error_of(one_volume("", R"(, "camera": {"fov": )" + nested + "}")),
              "t.json: camera.fov: expected a number, got array");
    EXPECT_EQ(error_of(std::string(depth, '[')).rfind("t.json:1:300001: invalid JSON: ", 0), 0u);
}

TEST(SceneLoader, DuplicateKeysAreErrorsNamingTheirPath) {
    EXPECT_EQ(error_of(one_volume("", R"(, "camera": {"fov": 20, "fov": 30})")),
              "t.json: camera.fov: duplicate key");
    EXPECT_EQ(error_of(R"({"volumes": [{"file": "a"}, {"file": "b", "name": "x", "name": "y"}]})"),
              "t.json: volumes[1].name: duplicate key");
}

TEST(SceneLoader, MissingFileNamesThePathAndTheResolvedFile) {
    const fs::path dir = scratch_dir("missing");
    const std::string message = error_of(
        R"({"volumes": [{"file": "procedural", "procedural": {"kind": "ramp"}}, {"file": "nope.nrrd"}]})",
        dir);
    EXPECT_EQ(message.rfind("t.json: volumes[1].file: no such file or directory: ", 0), 0u)
        << message;
    EXPECT_NE(message.find((dir / "nope.nrrd").string()), std::string::npos) << message;
    // A reader's error follows the JSON path of the file that caused it.
    std::ofstream(dir / "broken.nrrd") << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 3 2\n\n";
    const std::string broken = error_of(R"({"volumes": [{"file": "broken.nrrd"}]})", dir);
    EXPECT_EQ(broken.rfind("t.json: volumes[0].file: " + (dir / "broken.nrrd").string(), 0), 0u)
        << broken;
    const fs::path missing_scene = dir / "absent.json";
    try {
        volfuse::load_scene(missing_scene);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(missing_scene.string() + ": cannot open", 0), 0u)
            << e.what();
    }
}

TEST(SceneLoader, FilesAreRelativeToTheSceneAndLoadedOnce) {
    const fs::path dir = scratch_dir("relative");
    fs::create_directories(dir / "scenes");
    fs::create_directories(dir / "volumes");
    write_tiny_nrrd(dir / "volumes" / "tiny.nrrd");
    std::ofstream(dir / "scenes" / "s.json") << R"({"volumes": [
        {"file": "../volumes/tiny.nrrd"},
        {"file": "../volumes/./tiny.nrrd", "name": "again", "window": [0, 100]},
        {"file": "procedural", "procedural": {"kind": "blobs", "size": [8, 8, 8]}},
        {"file": "procedural", "procedural": {"kind": "blobs", "size": [8, 8, 8]}},
        {"file": "procedural", "procedural": {"kind": "blobs", "size": [8, 8, 8], "seed": 2}}]})";
    const Scene s = volfuse::load_scene(dir / "scenes" / "s.json");
    ASSERT_EQ(s.volumes.size(), 5u);
    EXPECT_EQ(s.source, (dir / "scenes" / "s.json").string());
    EXPECT_EQ(s.volumes[0].name, "tiny");
    EXPECT_EQ(s.volumes[0].volume->dims, glm::ivec3(3, 2, 2));
    EXPECT_EQ(s.volumes[0].volume->at(2, 1, 1), 11.0f);
    EXPECT_EQ(s.volumes[0].window_lo, 0.0);
    EXPECT_EQ(s.volumes[0].window_hi, 11.0);
    EXPECT_EQ(s.volumes[1].window_hi, 100.0);
    EXPECT_EQ(s.volumes[0].volume.get(), s.volumes[1].volume.get()); // one file, loaded once
    EXPECT_EQ(s.volumes[2].volume.get(), s.volumes[3].volume.get()); // equal specs, made once
    EXPECT_NE(s.volumes[2].volume.get(), s.volumes[4].volume.get());
    EXPECT_EQ(s.volumes[0].volume.use_count(), 2); // held by the two entries; the loader keeps none
}

TEST(SceneLoader, RealVolumeGetsItsDataRangeAndStem) {
    const fs::path ch2 = volfuse::testing::data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(ch2);
    const Scene s = parse(R"({"volumes": [{"file": ")" + fs::absolute(ch2).string() + R"("}]})");
    EXPECT_EQ(s.volumes[0].name, "ch2");
    EXPECT_EQ(s.volumes[0].volume->dims, glm::ivec3(181, 217, 181));
    EXPECT_EQ(s.volumes[0].window_lo, s.volumes[0].volume->min_value);
    EXPECT_EQ(s.volumes[0].window_hi, s.volumes[0].volume->max_value);
}

TEST(Procedural, KindsHaveTheirDocumentedValues) {
    using volfuse::scene::ProceduralKind;
    volfuse::scene::ProceduralSpec spec;
    spec.size = glm::ivec3(5, 5, 5);
    spec.spacing = glm::dvec3(2.0);
    spec.value = 10.0;

    spec.kind = ProceduralKind::Sphere;
    volfuse::Volume sphere = volfuse::scene::make_procedural(spec);
    EXPECT_FLOAT_EQ(sphere.at(2, 2, 2), 10.0f);              // the centre: r = 0
    EXPECT_FLOAT_EQ(sphere.at(4, 2, 2), 10.0f * (1 - 0.8f)); // r = 4 / 5 of the half extent
    EXPECT_FLOAT_EQ(sphere.at(0, 0, 0), 0.0f);               // outside the inscribed ball
    const volfuse::Box3 box = volfuse::world_bounds(sphere.world_from_index, sphere.dims);
    EXPECT_EQ(box.lo, glm::dvec3(-5.0)); // centred on the origin, 5 voxels of 2 units
    EXPECT_EQ(box.hi, glm::dvec3(5.0));
    EXPECT_EQ(sphere.spacing(), glm::dvec3(2.0));

    spec.kind = ProceduralKind::Ramp;
    volfuse::Volume ramp = volfuse::scene::make_procedural(spec);
    EXPECT_FLOAT_EQ(ramp.at(0, 3, 1), 0.0f);
    EXPECT_FLOAT_EQ(ramp.at(1, 0, 4), 2.5f);
    EXPECT_FLOAT_EQ(ramp.at(4, 4, 4), 10.0f);
    EXPECT_EQ(ramp.min_value, 0.0f);
    EXPECT_EQ(ramp.max_value, 10.0f);

    spec.kind = ProceduralKind::Constant;
    volfuse::Volume constant = volfuse::scene::make_procedural(spec);
    EXPECT_EQ(constant.min_value, 10.0f);
    EXPECT_EQ(constant.max_value, 10.0f);

    spec.kind = ProceduralKind::Blobs;
    spec.size = glm::ivec3(24);
    const volfuse::Volume a = volfuse::scene::make_procedural(spec);
    const volfuse::Volume b = volfuse::scene::make_procedural(spec);
    spec.seed = 2;
    const volfuse::Volume c = volfuse::scene::make_procedural(spec);
    EXPECT_EQ(a.values.to_floats(), b.values.to_floats()); // deterministic
    EXPECT_NE(a.values.to_floats(), c.values.to_floats()); // the seed moves the blobs
    EXPECT_GE(a.min_value, 0.0f);
    EXPECT_LE(a.max_value, 10.0f);
    EXPECT_GT(a.max_value, 5.0f); // a blob's peak (amplitude >= 0.5) lies inside the box
    EXPECT_EQ(a.source, "procedural:blobs 24x24x24");
}

TEST(DemoScene, TwoOverlappingDifferentlyOrientedVolumesInView) {
    const Scene s = volfuse::demo_scene();
    EXPECT_EQ(s.source, "demo");
    ASSERT_GE(s.volumes.size(), 2u);
    const volfuse::SceneVolume& a = s.volumes[0];
    const volfuse::SceneVolume& b = s.volumes[1];
    EXPECT_NE(a.volume->dims, b.volume->dims);
    // Different orientation: some index axis of b is not parallel to any axis of a.
    const glm::dmat3 la(a.world_from_index()), lb(b.world_from_index());
    double best = 0.0;
    for (int i = 0; i < 3; ++i)
        best = std::max(best, std::abs(glm::dot(glm::normalize(la[i]), glm::normalize(lb[0]))));
    EXPECT_LT(best, 0.99);
    // Overlap: the centre of b's box lies inside a's box, and both are non-empty there.
    const glm::dvec3 centre_b(b.world_from_index() *
                              glm::dvec4(glm::dvec3(b.volume->dims - 1) * 0.5, 1));
    const glm::dvec3 in_a =
        glm::dvec3(glm::inverse(a.world_from_index()) * glm::dvec4(centre_b, 1));
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GT(in_a[axis], -0.5);
        EXPECT_LT(in_a[axis], a.volume->dims[axis] - 0.5);
    }
    EXPECT_GT(
        b.normalize(volfuse::sample_trilinear(*b.volume, glm::dvec3(b.volume->dims - 1) * 0.5)),
        0.9);
    // In view: both box centres project into the middle 60% of the 512x512 image.
    EXPECT_EQ(s.width, 512);
    EXPECT_EQ(s.height, 512);
    const glm::dmat4 clip_from_world =
        volfuse::projection_matrix(s.camera, s.width, s.height, 1.0, 1e4) *
        volfuse::view_matrix(s.camera);
    for (const volfuse::SceneVolume* v : {&a, &b}) {
        const glm::dvec3 centre(v->world_from_index() *
                                glm::dvec4(glm::dvec3(v->volume->dims - 1) * 0.5, 1));
        const glm::dvec4 clip = clip_from_world * glm::dvec4(centre, 1);
        EXPECT_LT(std::abs(clip.x / clip.w), 0.6) << v->name;
        EXPECT_LT(std::abs(clip.y / clip.w), 0.6) << v->name;
    }
    EXPECT_GT(s.render.step, 0.0);
}
