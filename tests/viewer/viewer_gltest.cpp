// volfuse-view end to end, under xvfb-run (a GLX window on Xvfb beside the library's EGL
// context, both on llvmpipe), driven by --script: (a) an orbit by a drag, refined, matches
// `volfuse render` of the camera the viewer saved; (b) the first frames after a drag arrive
// within their budgets (the timing log); (c) a bad scene file is shown in the window, the
// script runs on and the exit code is 0; (d) four panes render (two renderers, their
// difference, the BSP cells).
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <volfuse/image.hpp>

#include "run_cli.hpp"
#include "testing.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using volfuse::testing::CliResult;
using volfuse::testing::run_shell;

// volfuse-view ARGS in a 1280x1024 Xvfb screen.
CliResult view(const std::string& args) {
    return run_shell(std::string(VOLFUSE_XVFB_RUN) + " -a -s \"-screen 0 1280x1024x24\" " +
                     VOLFUSE_VIEW + " " + args);
}

fs::path scratch_path(const std::string& name) {
    return fs::absolute(volfuse::testing::output_dir() / ("viewer-" + name));
}

// scratch_path(name), emptied.
fs::path scratch(const std::string& name) {
    const fs::path dir = scratch_path(name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

Json read_json(const fs::path& path) {
    std::ifstream in(path);
    return Json::parse(in);
}

class Viewer : public ::testing::Test {
protected:
    void SetUp() override {
        // CI installs xvfb (scripts/install-deps): its absence is a failure, not a skip.
        ASSERT_TRUE(std::string(VOLFUSE_XVFB_RUN).find("NOTFOUND") == std::string::npos)
            << "xvfb-run is missing: apt-get install xvfb xauth (scripts/install-deps)";
    }
};

} // namespace

// (a) A drag of 120 x 40 pixels turns Colin27 by 48 and 16 degrees; once refined, the
// screenshot of the pane is the raycaster's image through the camera the viewer ended at,
// as `volfuse render` draws it from the saved scene: the same renderer and camera, so only
// the 8-bit round trip through the window's texture and linear filtering at texel centres
// differ (40 dB is far below what that costs and far above any other camera: one degree
// off gives about 25 dB).
void orbit_matches_the_cli(const std::string& name, const std::string& options) {
    const fs::path scene = fs::path(VOLFUSE_SOURCE_DIR) / "bench" / "scenes" / "colin27.json";
    VOLFUSE_REQUIRE_DATA(volfuse::testing::data_path("mricron/ch2better.nii.gz"));
    const fs::path dir = scratch(name);
    write(dir / "events.json", R"([
      {"drag": {"from": [300, 300], "to": [420, 340], "button": "left", "frames": 20}},
      {"wait_until_refined": {"timeout_ms": 60000}}
    ])");
    const CliResult r = view(
        scene.string() + " --renderer raycast " + options + " --script " +
        (dir / "events.json").string() + " --screenshot " + (dir / "viewer.png").string() +
        " --save-scene " + (dir / "ended.json").string() + " --log " + (dir / "log.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Json saved = read_json(dir / "ended.json");
    const Json original = read_json(scene);
    EXPECT_NE(saved["camera"]["eye"], original["camera"]["eye"]) << "the drag did not orbit";
    EXPECT_EQ(saved["render"]["renderer"], "raycast");
    const CliResult cli =
        run_shell(std::string(VOLFUSE_CLI) + " render " + (dir / "ended.json").string() + " -o " +
                  (dir / "cli.png").string());
    ASSERT_EQ(cli.exit_code, 0) << cli.output;
    const volfuse::Image shown = volfuse::read_png(dir / "viewer.png");
    const volfuse::Image expected = volfuse::read_png(dir / "cli.png");
    EXPECT_TRUE(volfuse::testing::images_match("viewer_" + name, shown, expected,
                                               {40.0, 0.01, 4.0 / 255.0}));
}

TEST_F(Viewer, OrbitMatchesTheCli) {
    orbit_matches_the_cli("orbit", "");
}

// The same with the refining rungs spaced near the eye: every frame logged says so, some of
// them are refining rungs, and the last rung is the scene's image still.
TEST_F(Viewer, NearSpacingRefinesToTheSameImage) {
    orbit_matches_the_cli("orbit-near", "--spacing near");
    const Json log = read_json(scratch_path("orbit-near") / "log.json");
    int near_rungs = 0;
    for (const Json& f : log["frames"]) {
        EXPECT_EQ(f["spacing"], "near");
        near_rungs += f["rung"].get<int>() + 1 < f["rungs"].get<int>() ? 1 : 0;
    }
    EXPECT_GT(near_rungs, 0);
}

// (b) The demo scene at 256x256, refined, then a drag of 60 window frames. The window keeps
// drawing while it runs (the last image as a billboard turned to each camera): its first frame
// after the drag began comes within 250 ms (a window frame takes a few ms; the margin is for
// llvmpipe sharing two cores with the render worker and other work). Every camera of the drag
// is a new view, drawn at the first rung predicted within the 30 ms budget (progressive.hpp),
// and no frame is under way when the drag begins (the view was refined): the first rendered
// image comes within 250 ms too (30 ms and the same margin; the full-quality frame takes
// about 0.5 s here), and the drag gets more than three times as many rendered frames a second
// as full quality would give.
TEST_F(Viewer, FirstFrameAfterADragIsInBudget) {
    const fs::path dir = scratch("latency");
    write(dir / "events.json", R"([
      {"wait_until_refined": {"timeout_ms": 60000}},
      {"drag": {"from": [200, 300], "to": [500, 300], "button": "left", "frames": 60}},
      {"wait_until_refined": {"timeout_ms": 60000}}
    ])");
    const CliResult r = view("demo --size 256x256 --script " + (dir / "events.json").string() +
                             " --log " + (dir / "log.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Json log = read_json(dir / "log.json");
    ASSERT_EQ(log["drags"].size(), 1u) << log.dump(2);
    const Json& drag = log["drags"][0];
    double resting_ms = 0.0;
    int moving = 0;
    for (const Json& f : log["frames"]) {
        if (f["rung"].get<int>() + 1 == f["rungs"].get<int>()) // full quality
            resting_ms = std::max(resting_ms, f["render_ms"].get<double>());
        moving += f["moving"].get<bool>();
    }
    ASSERT_GT(resting_ms, 0.0) << log.dump(2);
    EXPECT_GT(moving, 0) << "no frame was rendered during the drag";
    std::printf("drag: first window frame %.1f ms, first render %.1f ms, window %.1f fps, "
                "renders %.2f fps; resting (full-quality) frame %.1f ms\n",
                drag["first_ui_frame_ms"].get<double>(), drag["first_render_ms"].get<double>(),
                drag["ui_fps"].get<double>(), drag["render_fps"].get<double>(), resting_ms);
    EXPECT_GE(drag["first_ui_frame_ms"].get<double>(), 0.0);
    EXPECT_LT(drag["first_ui_frame_ms"].get<double>(), 250.0);
    EXPECT_GE(drag["first_render_ms"].get<double>(), 0.0);
    EXPECT_LT(drag["first_render_ms"].get<double>(), 250.0);
    EXPECT_GT(drag["render_fps"].get<double>(), 3.0 * 1000.0 / resting_ms);
    // About 60 when the machine is quiet; 20 measured with three builds beside it.
    EXPECT_GT(drag["ui_fps"].get<double>(), 5.0) << "the window stalled during the drag";
}

// (c) A scene file naming a missing volume: the window shows the loader's message (the file,
// the JSON path), input on an empty view does nothing, a second bad file (invalid JSON) gives
// its own message, the script ends and the exit code is 0.
TEST_F(Viewer, BadSceneIsShownNotFatal) {
    const fs::path dir = scratch("bad");
    const fs::path missing =
        write(dir / "missing.json", R"({"volumes": [{"file": "nowhere.nii.gz"}]})");
    const fs::path broken = write(dir / "broken.json", "{\"volumes\": [,]}");
    write(dir / "events.json", R"([
      {"wait_ms": 200},
      {"drag": {"from": [100, 100], "to": [300, 200], "frames": 5}},
      {"scroll": {"at": [200, 200], "clicks": 2}},
      {"key": "R"}, {"key": "4"}, {"key": "F1"},
      {"load": ")" + broken.string() +
                                   R"("},
      {"wait_until_refined": {"timeout_ms": 5000}},
      {"screenshot": ")" + (dir / "none.png").string() +
                                   R"("}
    ])");
    const CliResult r = view(missing.string() + " --script " + (dir / "events.json").string() +
                             " --log " + (dir / "log.json").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Json log = read_json(dir / "log.json");
    ASSERT_GE(log["errors"].size(), 2u) << log.dump(2);
    const std::string first = log["errors"][0];
    EXPECT_NE(first.find("missing.json: volumes[0].file: no such file or directory"),
              std::string::npos)
        << first;
    const std::string second = log["errors"][1];
    EXPECT_NE(second.find("broken.json:1:"), std::string::npos) << second;
    EXPECT_NE(second.find("invalid JSON"), std::string::npos) << second;
    EXPECT_FALSE(fs::exists(dir / "none.png"));
}

// (d) Four panes of the demo scene at 128x128: raycast | cell-slice | their difference x100 |
// the BSP cells. Every pane renders without an error, also after a drag (whose jobs leave
// some panes to later ones: the difference pairs its panes by view, not by job), the
// screenshot is the 2x2 composite, and each quadrant holds a picture (not the background).
TEST_F(Viewer, FourPanesRender) {
    const fs::path dir = scratch("split");
    write(dir / "events.json", R"([
      {"split": 4},
      {"wait_until_refined": {"timeout_ms": 90000}},
      {"drag": {"from": [300, 300], "to": [340, 300], "frames": 4}},
      {"wait_until_refined": {"timeout_ms": 90000}}
    ])");
    const CliResult r =
        view("demo --size 128x128 --renderer raycast --renderer cell-slice --script " +
             (dir / "events.json").string() + " --screenshot " + (dir / "split.png").string() +
             " --log " + (dir / "log.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Json log = read_json(dir / "log.json");
    std::array<bool, 4> rendered{};
    for (const Json& f : log["frames"]) {
        EXPECT_FALSE(f.contains("error")) << f.dump();
        rendered[f["pane"].get<std::size_t>()] = true;
    }
    EXPECT_TRUE(rendered[0] && rendered[1] && rendered[3]) << log.dump(2);
    const volfuse::Image image = volfuse::read_png(dir / "split.png");
    ASSERT_EQ(image.width, 256);
    ASSERT_EQ(image.height, 256);
    for (int q = 0; q < 4; ++q) {
        const int x0 = (q % 2) * 128, y0 = (q / 2) * 128;
        const glm::vec4 corner = image.at(x0, y0);
        int differing = 0;
        for (int y = y0; y < y0 + 128; ++y)
            for (int x = x0; x < x0 + 128; ++x)
                differing += glm::length(glm::vec3(image.at(x, y) - corner)) > 0.02f;
        EXPECT_GT(differing, 128 * 128 / 50) << "quadrant " << q << " is empty";
    }
}
