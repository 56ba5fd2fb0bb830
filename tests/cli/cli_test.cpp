// The volfuse binary end to end: exit codes (0 ok, 1 bad input, 2 usage), messages prefixed
// "volfuse: ", every command's --help with an example, `-o` one output file everywhere,
// --version, `info` on a real volume, `diff` known answers, `render --demo` with the CPU
// reference, and that a failing render leaves no output behind.
#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <volfuse/image.hpp>

#include "run_cli.hpp"
#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::testing::contains;
using volfuse::testing::run_cli;
using volfuse::testing::scratch_dir;

TEST(Cli, HelpExitsZeroAndShowsAnExampleOnEveryCommand) {
    const volfuse::testing::CliResult top = run_cli("--help");
    EXPECT_EQ(top.exit_code, 0) << top.output;
    EXPECT_TRUE(contains(top.output, "--version")) << top.output;
    for (const std::string command : {"render", "info", "diff", "bench", "bsp", "dch"}) {
        EXPECT_TRUE(contains(top.output, command)) << top.output;
        const volfuse::testing::CliResult r = run_cli(command + " --help");
        EXPECT_EQ(r.exit_code, 0) << command << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "Usage")) << command << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "Example:\n  volfuse " + command + " "))
            << command << ": " << r.output;
    }
    EXPECT_TRUE(contains(run_cli("render --help").output, "--demo"));
    // dch writes three files: their prefix is --prefix, and -o (one file elsewhere) is not shown.
    const std::string dch = run_cli("dch --help").output;
    EXPECT_TRUE(contains(dch, "--prefix PREFIX")) << dch;
    EXPECT_FALSE(contains(dch, "-o,") || contains(dch, "--output")) << dch;
}

// `-o` names one output file in every command that has it: render and bsp write their PNG
// there; dch, which writes three files, takes --prefix and says so when given -o.
TEST(Cli, DashOIsOneFileInEveryCommand) {
    for (const char* command : {"render", "bsp"}) {
        const std::string help = run_cli(std::string(command) + " --help").output;
        EXPECT_TRUE(contains(help, "-o,--output PNG")) << command << ": " << help;
    }
    const volfuse::testing::CliResult dch = run_cli("dch --demo -o colin");
    EXPECT_EQ(dch.exit_code, 2) << dch.output;
    EXPECT_TRUE(contains(dch.output, "volfuse: dch: -o names one output file in every command"))
        << dch.output;
    EXPECT_TRUE(contains(dch.output, "--prefix colin")) << dch.output;
    const volfuse::testing::CliResult none = run_cli("dch --demo");
    EXPECT_EQ(none.exit_code, 2) << none.output;
    EXPECT_TRUE(contains(none.output, "--prefix is required")) << none.output;
}

// --version: CMake's project version, the git revision the binary was built from (or
// "unknown" outside a git checkout) and the OpenGL line, exit 0 even without a context.
TEST(Cli, VersionPrintsVersionRevisionAndOpenGl) {
    const volfuse::testing::CliResult r = run_cli("--version");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.rfind(std::string("volfuse ") + VOLFUSE_VERSION + "\ngit revision: ", 0), 0u)
        << r.output;
    const std::size_t revision = r.output.find("git revision: ") + 14;
    const std::string rev = r.output.substr(revision, r.output.find('\n', revision) - revision);
    EXPECT_FALSE(rev.empty()) << r.output;
    EXPECT_EQ(rev.find_first_of(" \t"), std::string::npos) << r.output;
    EXPECT_TRUE(contains(r.output, "\nOpenGL: ")) << r.output;

    // No EGL vendor library (glvnd finds none): no context, said on the OpenGL line, exit 0.
    const volfuse::testing::CliResult no_gl =
        run_cli("--version", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json");
    EXPECT_EQ(no_gl.exit_code, 0) << no_gl.output;
    EXPECT_TRUE(contains(no_gl.output, "\nOpenGL: no context (EGL: ")) << no_gl.output;
}

TEST(Cli, UsageErrorsExitTwo) {
    for (const char* args :
         {"", "frobnicate", "render --bogus -o x.png", "render -o",
          "render --demo -o x.png --size 12", "diff a.png",
          "render --demo -o x.png --renderer warp", "render -o x.png", "bench --demo --frames 0"}) {
        const volfuse::testing::CliResult r = run_cli(args);
        EXPECT_EQ(r.exit_code, 2) << "volfuse " << args << "\n" << r.output;
        EXPECT_EQ(r.output.rfind("volfuse: ", 0), 0u) << "volfuse " << args << "\n" << r.output;
    }
}

TEST(Cli, BadInputExitsOneAndWritesNothing) {
    const fs::path dir = scratch_dir("bad-input");
    const volfuse::testing::CliResult missing = run_cli("info " + (dir / "absent.nii").string());
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
    EXPECT_EQ(missing.output.rfind("volfuse: ", 0), 0u) << missing.output;
    EXPECT_TRUE(contains(missing.output, "absent.nii")) << missing.output;

    std::ofstream(dir / "bad.json") << R"({"volumes": [{"file": "procedural",
        "procedural": {"kind": "ramp"}, "shading": {"enable": true}}]})";
    const volfuse::testing::CliResult bad =
        run_cli("render " + (dir / "bad.json").string() + " -o " + (dir / "out.png").string());
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_TRUE(contains(bad.output, "volumes[0].shading.enable: unknown key")) << bad.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));

    std::ofstream(dir / "bad-tf.json") << R"({"volumes": [{"file": "procedural",
        "procedural": {"kind": "ramp"}, "transfer_function": {"preset": "nope"}}]})";
    const volfuse::testing::CliResult tf =
        run_cli("render " + (dir / "bad-tf.json").string() + " -o " + (dir / "out.png").string());
    EXPECT_EQ(tf.exit_code, 1) << tf.output;
    EXPECT_TRUE(contains(tf.output, "volumes[0].transfer_function.preset")) << tf.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));

    std::ofstream(dir / "bad-renderer.json") << R"({"volumes": [{"file": "procedural",
        "procedural": {"kind": "ramp"}}], "render": {"renderer": "warp"}})";
    const volfuse::testing::CliResult renderer = run_cli(
        "render " + (dir / "bad-renderer.json").string() + " -o " + (dir / "out.png").string());
    EXPECT_EQ(renderer.exit_code, 1) << renderer.output;
    EXPECT_TRUE(contains(renderer.output, "render.renderer: unknown renderer 'warp'"))
        << renderer.output;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

TEST(Cli, InfoPrintsTheDimensionsOfColin27) {
    const fs::path ch2 = fs::absolute(volfuse::testing::data_path("mricron/ch2.nii.gz"));
    VOLFUSE_REQUIRE_DATA(ch2);
    const volfuse::testing::CliResult r = run_cli("info " + ch2.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "181 x 217 x 181")) << r.output;
    EXPECT_TRUE(contains(r.output, "uint8")) << r.output;
    EXPECT_TRUE(contains(r.output, "spacing:      1 x 1 x 1")) << r.output;
}

TEST(Cli, DiffPrintsKnownRmseAndPsnrAndWritesTheScaledDifference) {
    const fs::path dir = scratch_dir("diff");
    volfuse::write_png(dir / "a.png", volfuse::Image(8, 4, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
    volfuse::write_png(dir / "b.png", volfuse::Image(8, 4, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)));
    const volfuse::testing::CliResult r =
        run_cli("diff " + (dir / "a.png").string() + " " + (dir / "b.png").string() +
                " --diff-image " + (dir / "d.png").string() + " --scale 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Every channel is off by 51/255 = 0.2: RMSE 0.2, PSNR 20 log10(1 / 0.2) = 13.98 dB.
    EXPECT_TRUE(contains(r.output, "rmse:       0.200000")) << r.output;
    EXPECT_TRUE(contains(r.output, "psnr:       13.98 dB")) << r.output;
    EXPECT_TRUE(contains(r.output, "100.0000% of pixels (32 of 32)")) << r.output;
    const volfuse::Image d = volfuse::read_png(dir / "d.png");
    EXPECT_EQ(d.at(3, 2), glm::vec4(102, 102, 102, 255) / 255.0f); // 0.2 x 2

    const volfuse::testing::CliResult same =
        run_cli("diff " + (dir / "a.png").string() + " " + (dir / "a.png").string());
    EXPECT_TRUE(contains(same.output, "psnr:       inf dB")) << same.output;
    const volfuse::testing::CliResult loose = run_cli("diff " + (dir / "a.png").string() + " " +
                                                      (dir / "b.png").string() + " --threshold 60");
    EXPECT_TRUE(contains(loose.output, "0.0000% of pixels (0 of 32)")) << loose.output;

    volfuse::write_png(dir / "c.png", volfuse::Image(4, 4));
    const volfuse::testing::CliResult size =
        run_cli("diff " + (dir / "a.png").string() + " " + (dir / "c.png").string());
    EXPECT_EQ(size.exit_code, 1) << size.output;
    EXPECT_TRUE(contains(size.output, "differs")) << size.output;
}

TEST(Cli, RenderDemoWithTheReferenceWritesPngAndStats) {
    const fs::path dir = scratch_dir("render");
    const volfuse::testing::CliResult r =
        run_cli("render --demo --renderer reference --size 32x32 -o " +
                (dir / "demo.png").string() + " --stats " + (dir / "stats.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const volfuse::Image image = volfuse::read_png(dir / "demo.png");
    ASSERT_EQ(image.width, 32);
    ASSERT_EQ(image.height, 32);
    // The volumes cover the middle of the picture: it differs from the background corner.
    const glm::vec4 corner = image.at(0, 0);
    const glm::vec4 centre = image.at(16, 16);
    EXPECT_GT(glm::length(glm::vec3(centre) - glm::vec3(corner)), 0.05f)
        << "centre " << centre.r << "," << centre.g << "," << centre.b;

    std::ifstream in(dir / "stats.json");
    const nlohmann::json stats = nlohmann::json::parse(in);
    EXPECT_EQ(stats.at("renderer"), "reference");
    EXPECT_EQ(stats.at("width"), 32);
    EXPECT_EQ(stats.at("height"), 32);
    EXPECT_GT(stats.at("samples").get<double>(), 0.0);
    for (const char* key : {"gpu_ms", "wall_ms", "rays", "programs_compiled", "load_ms"})
        EXPECT_TRUE(stats.contains(key)) << key;
}

// --size is the image the scene's default camera is framed for: the same picture as the scene
// file giving that size (a tall image, where the horizontal angle is the tighter one).
TEST(Cli, SizeIsTheImageTheDefaultCameraFrames) {
    const fs::path dir = scratch_dir("size-framing");
    const std::string volume = R"("volumes": [{"file": "procedural",
        "procedural": {"kind": "sphere", "size": [8, 8, 8]}}])";
    std::ofstream(dir / "square.json") << "{" + volume + "}";
    std::ofstream(dir / "tall.json") << "{" + volume + R"(, "image": {"size": [12, 40]}})";
    const volfuse::testing::CliResult given =
        run_cli("render " + (dir / "square.json").string() +
                " --renderer reference --size 12x40 -o " + (dir / "given.png").string());
    ASSERT_EQ(given.exit_code, 0) << given.output;
    const volfuse::testing::CliResult written =
        run_cli("render " + (dir / "tall.json").string() + " --renderer reference -o " +
                (dir / "written.png").string());
    ASSERT_EQ(written.exit_code, 0) << written.output;
    const volfuse::Image a = volfuse::read_png(dir / "given.png");
    const volfuse::Image b = volfuse::read_png(dir / "written.png");
    ASSERT_EQ(a.width, 12);
    ASSERT_EQ(a.height, 40);
    EXPECT_EQ(a.pixels, b.pixels); // one renderer, one camera: the same deterministic image
}

TEST(Cli, FailedStatsLeaveNoImage) {
    const fs::path dir = scratch_dir("render-fail");
    const volfuse::testing::CliResult r =
        run_cli("render --demo --renderer reference --size 8x8 -o " + (dir / "demo.png").string() +
                " --stats " + (dir / "missing" / "stats.json").string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(r.output.rfind("volfuse: ", 0), 0u) << r.output;
    EXPECT_TRUE(fs::is_empty(dir));
}
