// volfuse render: one frame of a scene (or the demo) to a PNG, with optional statistics JSON.
// Nothing is written unless the whole frame succeeded: the statistics are prepared beside their
// target first, the PNG is written atomically, then the statistics are renamed into place.
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include <volfuse/image.hpp>
#include <volfuse/renderer.hpp>

#include "commands.hpp"

namespace volfuse::cli {

namespace {

struct RenderOptions {
    std::string scene;
    std::string output;
    std::string renderer;
    std::string size;
    std::string stats;
    std::string progressive;
    double budget_ms = 30.0;
    Spacing spacing = Spacing::Uniform;
    bool demo = false;
};

int run_render(const RenderOptions& o) {
    if (!o.progressive.empty()) {
        if (!o.stats.empty())
            throw UsageError("--stats: not with --progressive (its table has the statistics)");
        double load_ms = 0.0;
        const Scene scene = load_cli_scene(o.scene, o.demo, o.renderer, o.size, load_ms);
        return run_progressive(scene, scene.render.renderer, o.progressive, o.budget_ms, o.spacing,
                               o.output);
    }
    if (o.output.empty())
        throw UsageError("-o,--output: required (or --progressive DIR)");
    const PreparedScene prepared = prepare_scene(o.scene, o.demo, o.renderer, o.size);
    const Scene& scene = prepared.scene;
    Renderer* const renderer = prepared.renderer.get();
    const double load_ms = prepared.load_ms, setup_ms = prepared.setup_ms;
    const Frame frame = renderer->render(scene.camera);
    const RenderStats& st = frame.stats;

    std::unique_ptr<PendingTextFile> stats;
    if (!o.stats.empty()) {
        const nlohmann::ordered_json j =
            run_stats_json(scene, *renderer,
                           {
                               {"gpu_ms", st.gpu_ms},
                               {"wall_ms", st.wall_ms},
                               {"rays", st.rays},
                               {"samples", st.samples},
                               {"programs_compiled", st.programs_compiled},
                               {"program_switches", st.program_switches},
                               {"cells", st.cells},
                               {"fragments", st.fragments},
                               {"syntheses", st.syntheses},
                               {"max_depth_complexity", st.max_depth},
                               {"fills", st.fills},
                               {"fragments_dropped", st.dropped},
                               {"bricks", st.bricks},
                               {"atlases", st.atlases},
                               {"volume_bytes", st.volume_bytes},
                               {"levels", st.levels},
                               {"brick_levels", st.brick_levels},
                               {"oracle_ms", st.oracle_ms},
                               {"preintegration_ms", st.preintegration_ms},
                               {"pyramid_ms", st.pyramid_ms},
                               {"pyramid_bytes", st.pyramid_bytes},
                               {"load_ms", load_ms},
                               {"setup_ms", setup_ms},
                           });
        stats = std::make_unique<PendingTextFile>(o.stats, j.dump(2) + "\n");
    }
    write_png(o.output, frame.image);
    if (stats)
        stats->commit();
    std::cout << o.output << ": " << scene.width << "x" << scene.height << ", " << renderer->name()
              << ", " << st.wall_ms << " ms wall, " << st.gpu_ms << " ms GPU, " << st.samples
              << " samples";
    if (st.syntheses > 0)
        std::cout << ", " << st.fragments << " fragments, " << st.syntheses << " syntheses";
    else if (st.fragments > 0)
        std::cout << ", " << st.fragments << " fragments (deepest pixel " << st.max_depth << ")";
    if (st.cells > 0)
        std::cout << ", " << st.cells << " cells, " << st.programs_compiled
                  << " shader variants compiled, " << st.program_switches << " program switches";
    if (!st.brick_levels.empty()) {
        std::cout << ", " << st.bricks << " bricks on the GPU by level (render.gpu_memory):";
        for (std::uint64_t b : st.brick_levels)
            std::cout << " " << b;
        std::cout << " (planned and levels built in " << st.pyramid_ms << " ms, "
                  << (st.pyramid_bytes >> 20) << " MiB)";
    }
    std::cout << "\n";
    if (st.dropped > 0) // the image is what the scene asked for, but not the whole scene
        std::cerr << "volfuse: warning: " << st.dropped << " of " << st.fragments
                  << " fragments dropped: pixels deeper than render.abuffer.arrays' largest ("
                  << scene.render.abuffer.arrays.back()
                  << ") are cut there when render.abuffer.paging is false\n";
    return 0;
}

} // namespace

Command add_render_command(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* sub = app.add_subcommand("render", "Render one frame of a scene to a PNG");
    sub->add_option("scene", o->scene, "Scene file (JSON, docs/scene-format.md)")
        ->type_name("SCENE");
    sub->add_option("-o,--output", o->output, "Output PNG (with --progressive: the last rung)")
        ->type_name("PNG");
    sub->add_option("--renderer", o->renderer, "Renderer (default: the scene's)")
        ->check(renderer_validator());
    sub->add_option("--size", o->size, "Image size (default: the scene's)")
        ->check(size_validator());
    sub->add_option("--stats", o->stats, "Write frame statistics as JSON")->type_name("JSON");
    sub->add_option("--progressive", o->progressive,
                    "Draw every rung of the quality ladder (seed 001) into DIR: rung-K.png and "
                    "progressive.csv, with times and PSNR against the last rung")
        ->type_name("DIR");
    sub->add_option("--budget", o->budget_ms,
                    "Frame budget of --progressive in ms: its first rung after a view change")
        ->check(CLI::PositiveNumber)
        ->default_val(30.0);
    sub->add_option("--spacing", o->spacing,
                    "Sample spacing of --progressive's rungs below the last: uniform, or near "
                    "(denser near the eye, render.oracle \"depth\")")
        ->transform(CLI::CheckedTransformer(spacing_names()))
        ->default_str("uniform");
    sub->add_flag("--demo", o->demo, "Render the built-in demo scene (no SCENE)");
    sub->footer(example(
        "volfuse render scenes/two-heads.json -o out.png --renderer raycast "
        "--size 512x512 --stats stats.json\n"
        "volfuse render scenes/two-heads.json --progressive rungs/ --budget 30 --spacing near"));
    return {sub, [o] { return run_render(*o); }};
}

} // namespace volfuse::cli
