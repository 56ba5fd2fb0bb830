// volfuse dch: the depth complexity of a scene through the A-buffer (seed 003 §3.1, Figures 3
// and 5): one frame with the abuffer renderer, then PREFIX-depth.png (the depth complexity
// image with a colour bar), PREFIX-histogram.png (the DCH, log scale, with the ppAO thresholds),
// PREFIX-histogram.csv (depth,pixels for every depth 0..max), optionally the statistics as
// JSON, and a summary on stdout. Every file is first written beside its target under a
// temporary name and all are renamed into place at the end, so a failure leaves none of them.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <volfuse/error.hpp>
#include <volfuse/image.hpp>
#include <volfuse/renderer.hpp>

#include "commands.hpp"
#include "dch_figures.hpp"

namespace volfuse::cli {

namespace {

namespace fs = std::filesystem;

struct DchOptions {
    std::string scene;
    bool demo = false;
    std::string prefix;
    std::string output; // -o, refused: it names one file in every command, dch writes three
    std::string size;
    std::string json;
};

// A PNG written under a temporary name beside `path` at construction and renamed over `path`
// by commit(); removed if never committed. Throws InputError naming the file.
class PendingPng {
public:
    PendingPng(fs::path path, const Image& image) : path_(std::move(path)) {
        const fs::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
        std::string temp = (dir / ("." + path_.filename().string() + ".XXXXXX")).string();
        const int fd = ::mkstemp(temp.data()); // reserves a unique name; write_png replaces it
        if (fd < 0)
            throw InputError(path_.string(), "cannot create a file in " + dir.string() + ": " +
                                                 std::strerror(errno));
        ::close(fd);
        temp_ = temp;
        write_png(temp_, image);
    }
    ~PendingPng() {
        if (!committed_ && !temp_.empty())
            std::remove(temp_.c_str());
    }
    PendingPng(const PendingPng&) = delete;
    PendingPng& operator=(const PendingPng&) = delete;
    void commit() {
        std::error_code ec;
        fs::rename(temp_, path_, ec);
        if (ec)
            throw InputError(path_.string(),
                             "cannot rename " + temp_.string() + " into place: " + ec.message());
        committed_ = true;
    }

private:
    fs::path path_;
    fs::path temp_;
    bool committed_ = false;
};

std::string histogram_csv(const std::vector<std::uint64_t>& histogram) {
    std::string csv = "depth,pixels\n";
    for (std::size_t d = 0; d < histogram.size(); ++d)
        csv += std::to_string(d) + "," + std::to_string(histogram[d]) + "\n";
    return csv;
}

struct DepthSummary {
    std::uint64_t pixels = 0;  // in the image
    std::uint64_t covered = 0; // with at least one fragment
    std::uint64_t fragments = 0;
    std::uint32_t max_depth = 0;
    double mean_covered() const { return covered ? double(fragments) / double(covered) : 0.0; }
};

DepthSummary summarize(const std::vector<std::uint64_t>& histogram) {
    DepthSummary s;
    s.max_depth = std::uint32_t(histogram.size() - 1);
    for (std::size_t d = 0; d < histogram.size(); ++d) {
        s.pixels += histogram[d];
        s.covered += d > 0 ? histogram[d] : 0;
        s.fragments += d * histogram[d];
    }
    return s;
}

nlohmann::ordered_json stats_json(const Scene& scene, const Renderer& renderer, const Frame& frame,
                                  const DepthSummary& s, const std::vector<DepthGroup>& groups,
                                  const std::vector<std::uint64_t>& histogram) {
    nlohmann::ordered_json group_list = nlohmann::ordered_json::array();
    for (const DepthGroup& g : groups)
        group_list.push_back({{"first", g.first},
                              {"last", g.last},
                              {"pixels", g.pixels},
                              {"beyond_arrays", g.beyond}});
    return run_stats_json(scene, renderer,
                          {
                              {"wall_ms", frame.stats.wall_ms},
                              {"gpu_ms", frame.stats.gpu_ms},
                              {"fragments", s.fragments},
                              {"fills", frame.stats.fills},
                              {"pixels_with_fragments", s.covered},
                              {"mean_depth", s.mean_covered()},
                              {"max_depth", s.max_depth},
                              {"arrays", scene.render.abuffer.arrays},
                              {"paging", scene.render.abuffer.paging},
                              {"groups", group_list},
                              {"histogram", histogram},
                          });
}

void print_summary(const Scene& scene, const Frame& frame, const DepthSummary& s,
                   const std::vector<DepthGroup>& groups, const std::string& prefix) {
    const auto share = [](std::uint64_t n, std::uint64_t of) {
        return of ? 100.0 * double(n) / double(of) : 0.0;
    };
    std::printf("scene:      %s\n", scene.source.c_str());
    std::printf("image:      %dx%d, abuffer, %.1f ms wall\n", scene.width, scene.height,
                frame.stats.wall_ms);
    std::printf("fragments:  %llu (%llu fill%s)\n", (unsigned long long)s.fragments,
                (unsigned long long)frame.stats.fills, frame.stats.fills == 1 ? "" : "s");
    std::printf("covered:    %llu of %llu pixels have fragments (%.1f%%)\n",
                (unsigned long long)s.covered, (unsigned long long)s.pixels,
                share(s.covered, s.pixels));
    std::printf("depth:      mean %.2f over those pixels, max %u\n", s.mean_covered(), s.max_depth);
    std::printf("ppAO groups (render.abuffer.arrays), share of the pixels with fragments:\n");
    for (const DepthGroup& g : groups) {
        std::printf("  %-9s %10llu px  %5.1f%%", group_label(g).c_str(),
                    (unsigned long long)g.pixels, share(g.pixels, s.covered));
        if (g.beyond)
            std::printf("  %s", scene.render.abuffer.paging ? "resolved in pages (ppDP)"
                                                            : "cut to the largest array");
        std::printf("\n");
    }
    std::printf("wrote:      %s-depth.png, %s-histogram.png, %s-histogram.csv\n", prefix.c_str(),
                prefix.c_str(), prefix.c_str());
    std::fflush(stdout);
}

int run_dch(const DchOptions& o) {
    if (!o.output.empty())
        throw UsageError("dch: -o names one output file in every command, and dch writes three; "
                         "give their prefix with --prefix " +
                         o.output);
    if (o.prefix.empty())
        throw UsageError("dch: --prefix is required (dch writes PREFIX-depth.png, "
                         "PREFIX-histogram.png and PREFIX-histogram.csv)");
    const PreparedScene prepared = prepare_scene(o.scene, o.demo, "abuffer", o.size);
    const Scene& scene = prepared.scene;
    const Frame frame = prepared.renderer->render(scene.camera);
    if (frame.depth_complexity.size() != std::size_t(scene.width) * std::size_t(scene.height))
        throw std::logic_error("run_dch(): the abuffer frame has no depth complexity image");

    const std::vector<std::uint64_t> histogram = depth_histogram(frame.depth_complexity);
    const std::vector<DepthGroup> groups = ppao_groups(histogram, scene.render.abuffer);
    const DepthSummary summary = summarize(histogram);
    const std::string title =
        "Depth complexity histogram: " + fs::path(scene.source).filename().string() + ", " +
        std::to_string(scene.width) + "x" + std::to_string(scene.height);

    PendingTextFile csv(o.prefix + "-histogram.csv", histogram_csv(histogram));
    std::unique_ptr<PendingTextFile> json;
    if (!o.json.empty())
        json = std::make_unique<PendingTextFile>(
            o.json,
            stats_json(scene, *prepared.renderer, frame, summary, groups, histogram).dump(2) +
                "\n");
    PendingPng depth(o.prefix + "-depth.png",
                     depth_complexity_figure(frame.depth_complexity, scene.width, scene.height));
    PendingPng plot(o.prefix + "-histogram.png",
                    histogram_figure(histogram, groups, scene.render.abuffer, title));
    depth.commit();
    plot.commit();
    csv.commit();
    if (json)
        json->commit();
    print_summary(scene, frame, summary, groups, o.prefix);
    return 0;
}

} // namespace

Command add_dch_command(CLI::App& app) {
    auto o = std::make_shared<DchOptions>();
    CLI::App* sub = app.add_subcommand(
        "dch", "Render a scene's depth complexity with the A-buffer: the depth complexity "
               "image, its histogram (DCH) as a plot and as CSV");
    sub->add_option("scene", o->scene, "Scene file (JSON, docs/scene-format.md)")
        ->type_name("SCENE");
    sub->add_flag("--demo", o->demo, "Use the built-in demo scene (no SCENE)");
    sub->add_option("--prefix", o->prefix,
                    "Write PREFIX-depth.png, PREFIX-histogram.png and PREFIX-histogram.csv "
                    "(required)")
        ->type_name("PREFIX");
    sub->add_option("-o,--output", o->output)->group(""); // hidden: run_dch() says why not
    sub->add_option("--size", o->size, "Image size (default: the scene's)")
        ->check(size_validator());
    sub->add_option("--json", o->json, "Write the statistics and the histogram as JSON")
        ->type_name("JSON");
    sub->footer(example("volfuse dch bench/scenes/colin27-spheres.json --prefix colin "
                        "--json dch.json"));
    return {sub, [o] { return run_dch(*o); }};
}

} // namespace volfuse::cli
