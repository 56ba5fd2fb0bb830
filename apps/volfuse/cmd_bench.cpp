// volfuse bench: frame times of one renderer on one scene while the camera orbits the target
// about its up axis. set_scene() runs once; then `warmup` frames at the start pose are rendered
// and dropped, and `frames` frames are timed at orbit angles orbit * i / frames.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include <volfuse/image.hpp>
#include <volfuse/renderer.hpp>

#include "commands.hpp"

namespace volfuse::cli {

namespace {

struct BenchOptions {
    std::string scene;
    bool demo = false;
    std::string renderer;
    int frames = 10;
    std::string size;
    double orbit_deg = 360.0;
    int warmup = 1;
    std::string json;
    std::string save_first;
};

struct Summary {
    double median = 0.0, min = 0.0, max = 0.0;
};

Summary summarize(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {median, v.front(), v.back()};
}

nlohmann::ordered_json to_json(const Summary& s) {
    return {{"median", s.median}, {"min", s.min}, {"max", s.max}};
}

int run_bench(const BenchOptions& o) {
    const PreparedScene prepared = prepare_scene(o.scene, o.demo, o.renderer, o.size);
    const Scene& scene = prepared.scene;
    Renderer* const renderer = prepared.renderer.get();
    const double load_ms = prepared.load_ms, setup_ms = prepared.setup_ms;
    for (int i = 0; i < o.warmup; ++i)
        renderer->render(scene.camera);

    std::vector<double> gpu_ms, wall_ms;
    std::vector<std::uint64_t> samples;
    std::uint64_t total_samples = 0, total_rays = 0, programs = 0, switches = 0, cells = 0;
    std::uint64_t fragments = 0, dropped = 0, max_depth = 0, uploads = 0, syntheses = 0;
    RenderStats last; // the last frame's, for what does not change from frame to frame
    std::vector<std::pair<std::string, std::vector<double>>> stage_ms; // in the frames' order
    for (int i = 0; i < o.frames; ++i) {
        const Camera camera = orbit(scene.camera, o.orbit_deg * double(i) / double(o.frames));
        const Frame frame = renderer->render(camera);
        if (i == 0 && !o.save_first.empty())
            write_png(o.save_first, frame.image);
        gpu_ms.push_back(frame.stats.gpu_ms);
        wall_ms.push_back(frame.stats.wall_ms);
        samples.push_back(frame.stats.samples);
        total_samples += frame.stats.samples;
        total_rays += frame.stats.rays;
        programs += frame.stats.programs_compiled;
        switches += frame.stats.program_switches;
        cells += frame.stats.cells;
        fragments += frame.stats.fragments;
        syntheses += frame.stats.syntheses;
        dropped += frame.stats.dropped;
        uploads += frame.stats.bricks_uploaded;
        max_depth = std::max<std::uint64_t>(max_depth, frame.stats.max_depth);
        last = frame.stats;
        for (const auto& [name, ms] : frame.stats.stages) {
            auto it = std::find_if(stage_ms.begin(), stage_ms.end(),
                                   [&](const auto& s) { return s.first == name; });
            if (it == stage_ms.end())
                it = stage_ms.insert(stage_ms.end(), {name, {}});
            it->second.push_back(ms);
        }
    }
    const Summary gpu = summarize(gpu_ms), wall = summarize(wall_ms);
    const double mean_samples = double(total_samples) / double(o.frames);
    const double mean_fragments = double(fragments) / double(o.frames);
    const double mean_dropped = double(dropped) / double(o.frames);

    std::printf("%s, %s, %dx%d, %d frames over %g degrees (%d warm-up)\n", scene.source.c_str(),
                std::string(renderer->name()).c_str(), scene.width, scene.height, o.frames,
                o.orbit_deg, o.warmup);
    if (const std::string device = gl_device_of(*renderer); !device.empty())
        std::printf("gl: %s\n", device.c_str());
    std::printf("gpu ms:   median %.3f  min %.3f  max %.3f\n", gpu.median, gpu.min, gpu.max);
    std::printf("wall ms:  median %.3f  min %.3f  max %.3f\n", wall.median, wall.min, wall.max);
    nlohmann::ordered_json stages_json = nlohmann::ordered_json::object();
    if (!stage_ms.empty()) {
        std::printf("stage gpu ms (median):");
        for (const auto& [name, ms] : stage_ms) {
            const Summary s = summarize(ms);
            std::printf("  %s %.3f", name.c_str(), s.median);
            stages_json[name] = to_json(s);
        }
        std::printf("\n");
    }
    std::printf("samples per frame: %.0f (mean)\n", mean_samples);
    if (syntheses > 0)
        std::printf("fragments per frame: %.0f, syntheses per frame: %.0f (means)\n",
                    mean_fragments, double(syntheses) / double(o.frames));
    else if (fragments > 0)
        std::printf("fragments per frame: %.0f, dropped by a fixed array: %.0f (means)\n",
                    mean_fragments, mean_dropped);
    if (cells > 0)
        std::printf("cells per frame: %.1f, program switches per frame: %.1f\n",
                    double(cells) / o.frames, double(switches) / o.frames);
    if (last.atlases > 0) {
        std::printf("volumes on the GPU: %llu bricks in %llu atlases, %.1f MiB, levels",
                    static_cast<unsigned long long>(last.bricks),
                    static_cast<unsigned long long>(last.atlases),
                    double(last.volume_bytes) / double(1 << 20));
        for (int l : last.levels)
            std::printf(" %d", l);
        if (!last.brick_levels.empty()) {
            std::printf(", bricks per level");
            for (std::uint64_t b : last.brick_levels)
                std::printf(" %llu", static_cast<unsigned long long>(b));
            std::printf(" (last frame), %.1f uploaded per frame following the camera",
                        double(uploads) / double(o.frames));
        }
        std::printf("\n");
    }
    std::printf("load %.1f ms, set_scene %.1f ms\n", load_ms, setup_ms);
    std::fflush(stdout);

    if (!o.json.empty()) {
        const nlohmann::ordered_json j =
            run_stats_json(scene, *renderer,
                           {
                               {"frames", o.frames},
                               {"warmup", o.warmup},
                               {"orbit_deg", o.orbit_deg},
                               {"gpu_ms", to_json(gpu)},
                               {"stage_gpu_ms", stages_json},
                               {"wall_ms", to_json(wall)},
                               {"samples_per_frame", mean_samples},
                               {"rays_per_frame", double(total_rays) / double(o.frames)},
                               {"programs_compiled", programs},
                               {"cells_per_frame", double(cells) / double(o.frames)},
                               {"fragments_per_frame", mean_fragments},
                               {"fragments_dropped_per_frame", mean_dropped},
                               {"syntheses_per_frame", double(syntheses) / double(o.frames)},
                               {"max_depth_complexity", max_depth},
                               {"bricks", last.bricks},
                               {"atlases", last.atlases},
                               {"volume_bytes", last.volume_bytes},
                               {"levels", last.levels},
                               {"brick_levels", last.brick_levels},
                               {"oracle_ms", last.oracle_ms},
                               {"preintegration_ms", last.preintegration_ms},
                               {"bricks_uploaded_per_frame", double(uploads) / double(o.frames)},
                               {"pyramid_ms", last.pyramid_ms},
                               {"pyramid_bytes", last.pyramid_bytes},
                               {"program_switches_per_frame", double(switches) / double(o.frames)},
                               {"load_ms", load_ms},
                               {"setup_ms", setup_ms},
                               {"frame_gpu_ms", gpu_ms},
                               {"frame_wall_ms", wall_ms},
                               {"frame_samples", samples},
                           });
        PendingTextFile out(o.json, j.dump(2) + "\n");
        out.commit();
    }
    return 0;
}

} // namespace

Command add_bench_command(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    CLI::App* sub = app.add_subcommand(
        "bench", "Time a renderer over frames of a camera orbiting the scene's target");
    sub->add_option("scene", o->scene, "Scene file (JSON)")->type_name("SCENE");
    sub->add_flag("--demo", o->demo, "Use the built-in demo scene (no SCENE)");
    sub->add_option("--renderer", o->renderer, "Renderer (default: the scene's)")
        ->check(renderer_validator());
    sub->add_option("--frames", o->frames, "Timed frames")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    sub->add_option("--size", o->size, "Image size (default: the scene's)")
        ->check(size_validator());
    sub->add_option("--orbit", o->orbit_deg, "Total orbit over the timed frames, degrees")
        ->type_name("DEG")
        ->capture_default_str();
    sub->add_option("--warmup", o->warmup, "Untimed frames rendered first")
        ->check(CLI::Range(0, 100000))
        ->capture_default_str();
    sub->add_option("--json", o->json, "Write the results as JSON")->type_name("JSON");
    sub->add_option("--save-first", o->save_first, "Write the first timed frame as a PNG")
        ->type_name("PNG");
    sub->footer(example("volfuse bench bench/scenes/colin27.json --renderer raycast --frames 20 "
                        "--json bench.json"));
    return {sub, [o] { return run_bench(*o); }};
}

} // namespace volfuse::cli
