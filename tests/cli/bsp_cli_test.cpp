// `volfuse bsp` end to end: the statistics, sets and queue it prints and writes as JSON for
// two overlapping procedural boxes (known cells), the cell image's colours at known pixels,
// the --scheme and --size options, its exit codes, and the two-heads example scene.
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <volfuse/image.hpp>

#include "run_cli.hpp"
#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::testing::CliResult;
using volfuse::testing::contains;
using volfuse::testing::run_cli;
using volfuse::testing::scratch_dir;

namespace {

// A = [0,2]^3 and B = [1.5,4] x [0,2] x [0,2] (procedural boxes of 0.25-unit voxels, centred
// on the origin before the translation), seen from above by an orthographic camera whose
// 128 x 64 image covers x in [-2, 6] and y in [-1, 3]: 16 pixels a world unit.
constexpr const char* kTwoBoxes = R"({
  "camera": {"projection": "orthographic", "eye": [2, 1, 10], "target": [2, 1, 0],
             "up": [0, 1, 0], "height": 4},
  "image": {"size": [128, 64]},
  "volumes": [
    {"name": "A", "file": "procedural",
     "procedural": {"kind": "constant", "size": [8, 8, 8], "spacing": [0.25, 0.25, 0.25]},
     "transform": {"translate": [1, 1, 1]}},
    {"name": "B", "file": "procedural",
     "procedural": {"kind": "constant", "size": [10, 8, 8], "spacing": [0.25, 0.25, 0.25]},
     "transform": {"translate": [2.75, 1, 1]}}
  ]
})";

fs::path write_scene(const fs::path& dir, const std::string& name, const std::string& text) {
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    return path;
}

nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

glm::vec3 from_hex(const std::string& hex) {
    const unsigned v = unsigned(std::stoul(hex.substr(1), nullptr, 16));
    return glm::vec3(float(v >> 16 & 0xff), float(v >> 8 & 0xff), float(v & 0xff)) / 255.0f;
}

} // namespace

TEST(BspCli, PrintsStatisticsSetsAndQueueOfTwoBoxes) {
    const fs::path dir = scratch_dir("bsp-two-boxes");
    const fs::path scene = write_scene(dir, "two-boxes.json", kTwoBoxes);
    const CliResult r = run_cli("bsp " + scene.string() + " --json " + (dir / "bsp.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "scheme:     fast")) << r.output;
    EXPECT_TRUE(contains(r.output, "nodes:      5")) << r.output;
    EXPECT_TRUE(contains(r.output, "leaves:     3")) << r.output;
    EXPECT_TRUE(contains(r.output, "A + B")) << r.output;
    EXPECT_FALSE(fs::exists(dir / "cells.png")); // no -o: no image

    const nlohmann::json j = read_json(dir / "bsp.json");
    EXPECT_EQ(j["scheme"], "fast");
    EXPECT_EQ(j["leaves"], 3);
    ASSERT_EQ(j["sets"].size(), 3u);
    EXPECT_EQ(j["sets"][2]["volumes"], nlohmann::json({"A", "B"}));
    // Front to back looking down -z all three cells are side by side; the BSP still
    // orders them, each of the known volume.
    ASSERT_EQ(j["queue"].size(), 3u);
    double total = 0.0;
    for (const nlohmann::json& c : j["queue"]) {
        const std::size_t n = c["volumes"].size();
        const double expected = n == 2 ? 2.0 : (c["volumes"][0] == "A" ? 6.0 : 8.0);
        EXPECT_NEAR(c["volume"].get<double>(), expected, 1e-9) << c;
        EXPECT_EQ(c["faces"], 6);
        total += c["volume"].get<double>();
    }
    EXPECT_NEAR(total, 16.0, 1e-9); // the union: 2 x 2 x 4
}

TEST(BspCli, CellImageHasEachSetsColourAtKnownPixels) {
    const fs::path dir = scratch_dir("bsp-image");
    const fs::path scene = write_scene(dir, "two-boxes.json", kTwoBoxes);
    const CliResult r =
        run_cli("bsp " + scene.string() + " --scheme minimum-complexity -o " +
                (dir / "cells.png").string() + " --json " + (dir / "bsp.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "scheme:     minimum-complexity")) << r.output;
    EXPECT_TRUE(contains(r.output, "128x64 cell image")) << r.output;
    const volfuse::Image image = volfuse::read_png(dir / "cells.png");
    ASSERT_EQ(image.width, 128);
    ASSERT_EQ(image.height, 64);
    const nlohmann::json j = read_json(dir / "bsp.json");
    // Straight down through one cell, far from its edges: 0.4 of the set's colour (the
    // default fill opacity, entering head on) over the white background.
    const auto expected = [&](int set) {
        return 0.4f * from_hex(j["sets"][std::size_t(set)]["color"]) + 0.6f * glm::vec3(1.0f);
    };
    const auto pixel = [&](double x, double y) {
        return glm::vec3(image.at(int((x + 2.0) * 16.0), int((3.0 - y) * 16.0)));
    };
    const float tolerance = 1.5f / 255.0f; // the colour's hex and the PNG each round to 8 bits
    const double centre_x[3] = {0.75, 3.0, 1.75}; // sets {A}, {B}, {A, B}
    for (int set = 0; set < 3; ++set) {
        const glm::vec3 got = pixel(centre_x[set], 1.0), want = expected(set);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(got[c], want[c], tolerance) << "set " << set << " channel " << c;
    }
    EXPECT_EQ(glm::vec3(image.at(120, 32)), glm::vec3(1.0f)); // outside both boxes
    const glm::vec3 edge(image.at(32, 32));                   // on A's left side, x = 0
    EXPECT_LT(std::max({edge.r, edge.g, edge.b}), 0.5f);

    const CliResult small =
        run_cli("bsp " + scene.string() + " --size 40x30 -o " + (dir / "small.png").string());
    ASSERT_EQ(small.exit_code, 0) << small.output;
    const volfuse::Image s = volfuse::read_png(dir / "small.png");
    EXPECT_EQ(s.width, 40);
    EXPECT_EQ(s.height, 30);
}

TEST(BspCli, ErrorsExitWithTheAppsCodesAndWriteNothing) {
    const fs::path dir = scratch_dir("bsp-errors");
    const fs::path scene = write_scene(dir, "two-boxes.json", kTwoBoxes);
    const CliResult help = run_cli("bsp --help");
    EXPECT_EQ(help.exit_code, 0) << help.output;
    EXPECT_TRUE(contains(help.output, "--scheme")) << help.output;
    EXPECT_TRUE(contains(run_cli("--help").output, "bsp"));
    for (const std::string& args :
         {std::string("bsp"), "bsp " + scene.string() + " --scheme slow",
          "bsp " + scene.string() + " --size 0x10", "bsp " + scene.string() + " --demo"}) {
        const CliResult r = run_cli(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_EQ(r.output.rfind("volfuse: ", 0), 0u) << args << "\n" << r.output;
    }
    const fs::path out = dir / "cells.png", json = dir / "bsp.json";
    const CliResult missing =
        run_cli("bsp " + (dir / "absent.json").string() + " -o " + out.string());
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
    EXPECT_TRUE(contains(missing.output, "absent.json")) << missing.output;
    const fs::path bad = write_scene(dir, "bad.json", R"({"volumes": [{"file": "procedural",
        "procedural": {"kind": "constant"}, "clip_plane": []}]})");
    const CliResult r =
        run_cli("bsp " + bad.string() + " -o " + out.string() + " --json " + json.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "volumes[0].clip_plane")) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(json));
}

TEST(BspCli, TwoHeadsScene) {
    VOLFUSE_REQUIRE_DATA(volfuse::testing::data_path("mricron/ch2better.nii.gz"));
    const fs::path dir = scratch_dir("bsp-two-heads");
    const CliResult r =
        run_cli("bsp " + std::string(VOLFUSE_SCENES_DIR) + "/two-heads.json --size 96x96 -o " +
                (dir / "cells.png").string() + " --json " + (dir / "bsp.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "colin27-1mm + colin27-0.5mm-rotated")) << r.output;
    const nlohmann::json j = read_json(dir / "bsp.json");
    // Two overlapping heads: each alone and both together.
    ASSERT_EQ(j["sets"].size(), 3u);
    EXPECT_EQ(j["sets"][2]["volumes"], nlohmann::json({"colin27-1mm", "colin27-0.5mm-rotated"}));
    EXPECT_EQ(j["queue"].size(), j["leaves"].get<std::size_t>());
    EXPECT_EQ(volfuse::read_png(dir / "cells.png").width, 96);
}
