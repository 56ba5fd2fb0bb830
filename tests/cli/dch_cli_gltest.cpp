// `volfuse dch` end to end on the A-buffer: two nested spheres seen by an orthographic camera
// (known pixel counts at depth 0, 2 and 4 in the CSV and JSON, the ppAO groups of the scene's
// thresholds), the two figures' sizes and known colours, --size, its exit codes with nothing
// left behind on failure, and the fragments a fixed array drops as `bench` reports them.
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include <volfuse/image.hpp>
#include <volfuse/plot.hpp>

#include "run_cli.hpp"
#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::testing::CliResult;
using volfuse::testing::contains;
using volfuse::testing::run_cli;
using volfuse::testing::scratch_dir;

namespace {

// Spheres of radius 40 and 20 (icospheres of 5120 faces) at the origin, 100 x 100 pixels
// over 100 x 100 world units: pixel centres within 20 of the centre cross 4 surfaces, those
// within 20..40 cross 2, the rest none. Thresholds 2 and 8: groups 1-2, 3-8 and 9+.
constexpr const char* kNestedSpheres = R"({
  "camera": {"projection": "orthographic", "eye": [0, 0, 200], "target": [0, 0, 0],
             "up": [0, 1, 0], "height": 100},
  "image": {"size": [100, 100]},
  "meshes": [
    {"name": "outer", "shape": {"kind": "sphere", "radius": 40, "subdivisions": 4},
     "color": [0.9, 0.6, 0.2], "opacity": 0.3},
    {"name": "inner", "shape": {"kind": "sphere", "radius": 20, "subdivisions": 4},
     "color": [0.2, 0.5, 0.9], "opacity": 0.3}
  ],
  "render": {"renderer": "raycast", "abuffer": {"arrays": [2, 8]}}
})";

// Pixel counts by area, pi r^2 in world units = pixels. The inscribed icospheres' silhouettes
// are up to 0.2% smaller in radius, and edge pixels go either way: 2% is ample and still far
// from any other answer.
constexpr double kInner = M_PI * 20.0 * 20.0;           // depth 4: 1257
constexpr double kRing = M_PI * (40.0 * 40.0) - kInner; // depth 2: 3770
constexpr double kOutside = 100.0 * 100.0 - kInner - kRing;

fs::path write_scene(const fs::path& dir) {
    const fs::path path = dir / "spheres.json";
    std::ofstream(path) << kNestedSpheres;
    return path;
}

// The CSV as pixels by depth; checks the header and that the rows count 0, 1, 2, ...
std::vector<double> read_csv(const fs::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "depth,pixels");
    std::vector<double> pixels;
    while (std::getline(in, line)) {
        const std::size_t comma = line.find(',');
        EXPECT_EQ(std::stoul(line.substr(0, comma)), pixels.size()) << line;
        pixels.push_back(std::stod(line.substr(comma + 1)));
    }
    return pixels;
}

void expect_colour(const volfuse::Image& image, int x, int y, glm::vec4 expected) {
    const glm::vec4 p = image.at(x, y);
    EXPECT_LE(glm::length(glm::vec3(p - expected)), 1.5f / 255.0f)
        << "pixel (" << x << ", " << y << ")";
}

} // namespace

TEST(DchCli, NestedSpheresHistogramFiguresAndJson) {
    const fs::path dir = scratch_dir("dch-spheres");
    const fs::path scene = write_scene(dir);
    const std::string prefix = (dir / "spheres").string();
    const CliResult r = run_cli("dch " + scene.string() + " --prefix " + prefix + " --json " +
                                (dir / "dch.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;

    const std::vector<double> csv = read_csv(prefix + "-histogram.csv");
    ASSERT_EQ(csv.size(), 5u); // depths 0..4
    EXPECT_NEAR(csv[0], kOutside, 0.02 * kOutside);
    EXPECT_NEAR(csv[2], kRing, 0.02 * kRing);
    EXPECT_NEAR(csv[4], kInner, 0.02 * kInner);
    EXPECT_LE(csv[1] + csv[3], 20.0); // only where a pixel centre meets a silhouette edge
    EXPECT_EQ(csv[0] + csv[1] + csv[2] + csv[3] + csv[4], 100.0 * 100.0);

    const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "dch.json"));
    EXPECT_EQ(j["renderer"], "abuffer"); // whatever the scene names
    EXPECT_EQ(j["max_depth"], 4);
    EXPECT_EQ(j["fragments"].get<double>(), csv[1] + 2 * csv[2] + 3 * csv[3] + 4 * csv[4]);
    EXPECT_EQ(j["histogram"][4].get<double>(), csv[4]);
    ASSERT_EQ(j["groups"].size(), 3u);
    EXPECT_EQ(j["groups"][0]["last"], 2);
    EXPECT_EQ(j["groups"][0]["pixels"].get<double>(), csv[1] + csv[2]);
    EXPECT_EQ(j["groups"][1]["pixels"].get<double>(), csv[3] + csv[4]);
    EXPECT_EQ(j["groups"][2]["pixels"], 0);
    EXPECT_EQ(j["groups"][2]["beyond_arrays"], true);

    EXPECT_TRUE(contains(r.output, "max 4")) << r.output;
    EXPECT_TRUE(contains(r.output, "3-8")) << r.output;
    EXPECT_TRUE(contains(r.output, "9+")) << r.output;

    // The depth image beside its colour bar, coloured by log2 of the count over log2 of the
    // maximum: 4 fragments at the top of viridis, 2 in its middle, none black.
    const volfuse::Image depth = volfuse::read_png(prefix + "-depth.png");
    EXPECT_EQ(depth.height, 100);
    EXPECT_GT(depth.width, 100);
    EXPECT_LT(depth.width, 200);
    expect_colour(depth, 50, 50, volfuse::viridis(1.0f));
    expect_colour(depth, 50 + 30, 50, volfuse::viridis(0.5f));
    expect_colour(depth, 3, 3, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const volfuse::Image plot = volfuse::read_png(prefix + "-histogram.png");
    EXPECT_EQ(plot.width, 1200);
    EXPECT_EQ(plot.height, 540);
}

// A fixed array of 2 (no paging) drops every fragment of a pixel after its second: `bench`
// reports as many per frame as `render --stats` counts and the histogram implies, exactly
// (the camera stays put: --orbit 0), and `render` warns.
TEST(DchCli, BenchCountsTheFragmentsAFixedArrayDrops) {
    const fs::path dir = scratch_dir("dch-dropped");
    std::string text = kNestedSpheres;
    const std::string arrays = R"("abuffer": {"arrays": [2, 8]})";
    text.replace(text.find(arrays), arrays.size(),
                 R"("abuffer": {"arrays": [2], "paging": false})");
    const fs::path scene = dir / "fixed2.json";
    std::ofstream(scene) << text;
    const std::string prefix = (dir / "fixed2").string();
    ASSERT_EQ(run_cli("dch " + scene.string() + " --prefix " + prefix).exit_code, 0);
    const std::vector<double> csv = read_csv(prefix + "-histogram.csv");
    double expected = 0.0;
    for (std::size_t depth = 3; depth < csv.size(); ++depth)
        expected += double(depth - 2) * csv[depth];
    ASSERT_GT(expected, 1000.0); // the inner sphere's pixels drop two each

    const CliResult bench =
        run_cli("bench " + scene.string() + " --renderer abuffer --frames 2 --warmup 0 --orbit 0 " +
                "--json " + (dir / "bench.json").string());
    ASSERT_EQ(bench.exit_code, 0) << bench.output;
    const nlohmann::json b = nlohmann::json::parse(std::ifstream(dir / "bench.json"));
    EXPECT_EQ(b.at("fragments_dropped_per_frame").get<double>(), expected);
    EXPECT_TRUE(contains(bench.output,
                         "dropped by a fixed array: " + std::to_string(std::llround(expected))))
        << bench.output;

    const CliResult render =
        run_cli("render " + scene.string() + " --renderer abuffer -o " +
                (dir / "fixed2.png").string() + " --stats " + (dir / "stats.json").string());
    ASSERT_EQ(render.exit_code, 0) << render.output;
    const nlohmann::json st = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
    EXPECT_EQ(st.at("fragments_dropped").get<double>(), expected);
    // The image is still written, with a warning that says why it is not the whole scene.
    EXPECT_TRUE(
        contains(render.output, "warning: " + std::to_string(std::llround(expected)) + " of "))
        << render.output;
    EXPECT_TRUE(contains(render.output, "render.abuffer.paging is false")) << render.output;
}

TEST(DchCli, SizeOverridesTheScene) {
    const fs::path dir = scratch_dir("dch-size");
    const std::string prefix = (dir / "small").string();
    const CliResult r =
        run_cli("dch " + write_scene(dir).string() + " --size 50x40 --prefix " + prefix);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<double> csv = read_csv(prefix + "-histogram.csv");
    double total = 0.0;
    for (double n : csv)
        total += n;
    EXPECT_EQ(total, 50.0 * 40.0);
    EXPECT_EQ(volfuse::read_png(prefix + "-depth.png").height, 40);
    EXPECT_TRUE(contains(r.output, "50x40")) << r.output;
}

TEST(DchCli, ExitCodesAndNothingLeftBehind) {
    const fs::path dir = scratch_dir("dch-errors");
    const fs::path scene = write_scene(dir);
    EXPECT_EQ(run_cli("dch " + scene.string()).exit_code, 2); // --prefix is required
    EXPECT_EQ(run_cli("dch " + scene.string() + " --prefix x --size 0x5").exit_code, 2);
    EXPECT_EQ(run_cli("dch --prefix " + (dir / "a").string()).exit_code, 2); // no SCENE
    const CliResult o = run_cli("dch " + scene.string() + " -o " + (dir / "d").string());
    EXPECT_EQ(o.exit_code, 2) << o.output; // -o is one file; dch writes three
    EXPECT_TRUE(contains(o.output, "--prefix " + (dir / "d").string())) << o.output;
    const CliResult missing =
        run_cli("dch " + (dir / "none.json").string() + " --prefix " + (dir / "b").string());
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
    EXPECT_TRUE(contains(missing.output, "none.json")) << missing.output;

    const CliResult no_dir =
        run_cli("dch " + scene.string() + " --prefix " + (dir / "absent" / "c").string());
    EXPECT_EQ(no_dir.exit_code, 1) << no_dir.output;
    EXPECT_TRUE(contains(no_dir.output, "volfuse: ")) << no_dir.output;
    // Only the scene is there: no output and no temporaries.
    int files = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        EXPECT_EQ(e.path().filename(), "spheres.json");
        ++files;
    }
    EXPECT_EQ(files, 1);
}
