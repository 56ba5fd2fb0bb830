// The volfuse binary with the GL raycaster: `render --demo` matches the CPU reference
// (through `diff`), `bench` reports timings, the stats carry GPU time and samples, and
// --version names the GL device.
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <volfuse/image.hpp>

#include "run_cli.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

TEST(CliGl, DemoRaycastMatchesTheReference) {
    const auto dir = scratch_dir("demo-gl");
    const CliResult gl = run_cli("render --demo --size 64x64 -o " + (dir / "gl.png").string() +
                                 " --stats " + (dir / "gl.json").string());
    ASSERT_EQ(gl.exit_code, 0) << gl.output;
    const CliResult ref =
        run_cli("render --demo --renderer reference --size 64x64 -o " + (dir / "ref.png").string());
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
    // 8-bit PNGs of two renderers that agree to ~1e-4 in float: rounding leaves at most
    // 1/255 per channel, so 40 dB (the issue's bar) is met with a wide margin.
    EXPECT_TRUE(images_match("cli-demo", read_png(dir / "gl.png"), read_png(dir / "ref.png"),
                             {40.0, 0.01, 2.0 / 255.0}));
    const auto stats = nlohmann::json::parse(std::ifstream(dir / "gl.json"));
    EXPECT_EQ(stats.at("renderer"), "raycast");
    EXPECT_GT(stats.at("gpu_ms").get<double>(), 0.0);
    // GPU time is part of the wall time of a synchronous frame.
    EXPECT_LE(stats.at("gpu_ms").get<double>(), stats.at("wall_ms").get<double>() * 1.05);
    EXPECT_GT(stats.at("samples").get<double>(), 0.0);
}

// Where a context can be made, --version's last line is the device the renderers draw on.
TEST(CliGl, VersionNamesTheOpenGlDevice) {
    const CliResult r = run_cli("--version");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::size_t gl = r.output.find("\nOpenGL: ");
    ASSERT_NE(gl, std::string::npos) << r.output;
    const std::string line = r.output.substr(gl + 9, r.output.find('\n', gl + 1) - gl - 9);
    EXPECT_EQ(line.rfind("no context", 0), std::string::npos) << r.output;
    EXPECT_TRUE(contains(line, ", EGL ")) << r.output; // "RENDERER, VERSION, EGL PLATFORM"
}

TEST(CliGl, BenchPrintsMedianMinMax) {
    const auto dir = scratch_dir("bench-gl");
    const CliResult r =
        run_cli("bench --demo --renderer raycast --frames 3 --warmup 1 --size 48x48 "
                "--json " +
                (dir / "bench.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "median")) << r.output;
    const auto j = nlohmann::json::parse(std::ifstream(dir / "bench.json"));
    EXPECT_EQ(j.at("frames"), 3);
    EXPECT_LE(j.at("gpu_ms").at("min").get<double>(), j.at("gpu_ms").at("median").get<double>());
    EXPECT_LE(j.at("gpu_ms").at("median").get<double>(), j.at("gpu_ms").at("max").get<double>());
}

// With no renderer named, the fastest that draws the scene is taken and said on stderr:
// raycast for volumes alone, cell-raycast with a convex mesh, abuffer with a mesh that is
// not convex (an isosurface of blobs) or meshes alone.
TEST(CliGl, TheDefaultRendererFitsTheScene) {
    const auto dir = scratch_dir("default-renderer");
    const std::string volume =
        R"({"name": "v", "file": "procedural", "procedural": {"kind": "ramp"}})";
    const std::string sphere = R"({"shape": {"kind": "sphere", "radius": 0.3}, "opacity": 0.5})";
    const std::pair<std::string, std::string> cases[] = {
        {R"({"volumes": [)" + volume + "]}", "raycast"},
        {R"({"volumes": [)" + volume + R"(], "meshes": [)" + sphere + "]}", "cell-raycast"},
        {R"({"volumes": [{"name": "b", "file": "procedural", "procedural": {"kind": "blobs"}}],
            "isosurfaces": [{"volume": "b", "value": 0.5}]})",
         "abuffer"},
        {R"({"meshes": [)" + sphere + "]}", "abuffer"},
    };
    for (const auto& [scene, expected] : cases) {
        std::ofstream(dir / "scene.json") << scene;
        const CliResult r = run_cli("render " + (dir / "scene.json").string() +
                                    " --size 32x32 -o " + (dir / "out.png").string());
        ASSERT_EQ(r.exit_code, 0) << scene << "\n" << r.output;
        EXPECT_TRUE(contains(r.output, "volfuse: renderer " + expected + " (the scene names none"))
            << scene << "\n"
            << r.output;
    }
}

// --progressive writes every rung, a table with a row per rung, and the last rung as the
// frame a plain render gives; without it -o is required.
TEST(CliGl, ProgressiveWritesEveryRungAndTheTable) {
    const auto dir = scratch_dir("progressive");
    const CliResult r = run_cli("render --demo --size 64x64 --progressive " +
                                (dir / "rungs").string() + " -o " + (dir / "last.png").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "| rung |")) << r.output;
    std::ifstream csv(dir / "rungs" / "progressive.csv");
    std::string line;
    int rows = -1; // the header
    while (std::getline(csv, line))
        ++rows;
    EXPECT_GE(rows, 3);
    for (int k = 0; k < rows; ++k)
        EXPECT_TRUE(std::filesystem::exists(dir / "rungs" / ("rung-" + std::to_string(k) + ".png")))
            << k;
    const CliResult plain =
        run_cli("render --demo --size 64x64 -o " + (dir / "plain.png").string());
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_TRUE(images_match("cli-progressive-last", read_png(dir / "last.png"),
                             read_png(dir / "plain.png"), {200.0, 0.0, 0.0}));
    const CliResult neither = run_cli("render --demo --size 64x64");
    EXPECT_EQ(neither.exit_code, 2) << neither.output;
    EXPECT_TRUE(contains(neither.output, "--progressive")) << neither.output;
}

} // namespace
} // namespace volfuse::testing
