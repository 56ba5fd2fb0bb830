// The CLI on scenes past a renderer's limits (docs/errors.md): each is bad input, exit 1, whose
// message names the scene file, the key and the way around, and leaves no image behind. Before
// issue 14 the cell renderers' face limits and the A-buffer's pool limit were "OpenGL" failures
// (exit 3) and a GPU out of memory an "incomplete render target".
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "run_cli.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

namespace fs = std::filesystem;

// A 64-voxel ramp around a sphere of 320 faces (an icosahedron subdivided twice), so the BSP
// cell inside the sphere has 320 faces; `extra` is added to the top level.
std::string ball_scene(const std::string& extra) {
    return R"({"volumes": [{"file": "procedural", "procedural": {"kind": "ramp"}}],
               "meshes": [{"name": "ball", "shape": {"kind": "sphere", "radius": 20,
                           "subdivisions": 2}, "opacity": 0.5}])" +
           extra + "}";
}

// Runs `render SCENE -o out.png` on `scene` in scratch folder `name`; expects exit 1, a message
// holding each of `parts`, and no image written.
void expect_input_error(const std::string& name, const std::string& scene,
                        const std::string& options, const std::vector<std::string>& parts) {
    const fs::path dir = scratch_dir(name);
    std::ofstream(dir / "scene.json") << scene;
    const CliResult r = run_cli("render " + (dir / "scene.json").string() + " -o " +
                                (dir / "out.png").string() + " " + options);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "volfuse: " + (dir / "scene.json").string() + ": ")) << r.output;
    for (const std::string& part : parts)
        EXPECT_TRUE(contains(r.output, part)) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

bool on_llvmpipe() {
    return contains(run_cli("--version").output, "llvmpipe");
}

// What a renderer draws is a limit of the scene too: the message names the renderers that do.
TEST(ErrorsCli, ARendererThatCannotDrawTheSceneSaysWhichCan) {
    expect_input_error("raycast-mesh", ball_scene(""), "--renderer raycast --size 16x16",
                       {"meshes: the raycast renderer draws volumes only; use cell-raycast"});
    expect_input_error(
        "adaptive-two",
        R"({"volumes": [{"file": "procedural", "procedural": {"kind": "ramp"}},
                        {"file": "procedural", "procedural": {"kind": "sphere"}}]})",
        "--renderer adaptive --size 16x16",
        {"volumes: the adaptive renderer draws one volume (seed 000's method), the scene has 2; "
         "use raycast, cell-raycast or abuffer for several"});
    expect_input_error(
        "cell-raycast-isosurface",
        R"({"volumes": [{"name": "b", "file": "procedural", "procedural": {"kind": "blobs"}}],
            "isosurfaces": [{"volume": "b", "value": 0.5}]})",
        "--renderer cell-raycast --size 16x16",
        {"meshes[0] (", "): the cell renderers take closed convex meshes only, and "});
}

// llvmpipe runs a loop of at most about 60 000 iterations (docs/llvmpipe.md): a step that
// asks for more is refused, naming the step that fits.
TEST(ErrorsCli, AdaptiveStepPastLlvmpipesLoopLimitNamesTheStepThatFits) {
    if (!on_llvmpipe())
        GTEST_SKIP() << "not on llvmpipe: no loop limit";
    expect_input_error(
        "adaptive-step",
        R"({"volumes": [{"file": "procedural", "procedural": {"kind": "ramp"}}],
            "render": {"step": 0.001}})",
        "--renderer adaptive --size 16x16",
        {"render.step: the adaptive renderer would walk 64001 slices of 0.001 through this volume",
         "take a step of at least 0.00984 or another renderer"});
}

// Was `OpenGL: cell-slice: a cell has 320 faces, at most 64 supported`, exit 3.
TEST(ErrorsCli, CellSliceFaceLimitIsAnInputError) {
    expect_input_error("cell-slice-faces", ball_scene(""), "--renderer cell-slice --size 16x16",
                       {"a BSP cell of the cell-slice renderer has 320 faces "
                        "(meshes[0] (\"ball\") gives it 320), at most 64 fit its shader",
                        "give the meshes fewer faces", "or use cell-raycast or abuffer"});
}

// cell-raycast draws that cell from outside, and caps it when the eye is inside.
TEST(ErrorsCli, CellRaycastCapFaceLimitIsAnInputError) {
    expect_input_error(
        "cell-raycast-cap", ball_scene(R"(, "camera": {"eye": [0, 0, 0], "target": [0, 1, 0]})"),
        "--renderer cell-raycast --size 16x16",
        {"camera.eye: the near plane cuts a BSP cell of 320 faces (meshes[0] (\"ball\") gives "
         "it 320), at most 64 fit the cell-raycast renderer's cap shader",
         "move the eye out of that cell"});
}

// Was `OpenGL: abuffer: the frame needs ... fragments`, exit 3.
TEST(ErrorsCli, ABufferPoolLimitIsAnInputError) {
    expect_input_error("abuffer-pool",
                       ball_scene(R"(, "render": {"abuffer": {"initial_pool": 4000000000}})"),
                       "--renderer abuffer --size 16x16",
                       {"render.abuffer.initial_pool: the abuffer renderer's fragment pool would "
                        "hold 4000000000 fragments, more than the driver's storage blocks hold",
                        "lower it"});
}

// llvmpipe refuses a texture over about 2 GiB with GL_OUT_OF_MEMORY (DESIGN.md §5): a
// 16384x16384 image's ray bounds (RG32F, one layer per volume) take 4 GiB. Was `OpenGL:
// raycast: the ray-bounds target is incomplete (RG32F needed)`, exit 3. A GPU with that much
// memory renders the image instead, so the test runs on llvmpipe only.
TEST(ErrorsCli, GpuOutOfMemoryNamesTheAllocationAndTheKey) {
    if (!on_llvmpipe())
        GTEST_SKIP() << "not on llvmpipe: the GPU may hold a 4 GiB texture";
    const fs::path dir = scratch_dir("gpu-memory");
    const CliResult r = run_cli("render --demo --renderer raycast --size 16384x16384 -o " +
                                (dir / "out.png").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output,
                         "volfuse: demo: image.size: the GPU ran out of memory allocating "
                         "4096.0 MiB for the raycast renderer's ray bounds (16384x16384 "
                         "RG32F, 2 layers); render a smaller image (image.size or "
                         "--size)"))
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

} // namespace
} // namespace volfuse::testing
