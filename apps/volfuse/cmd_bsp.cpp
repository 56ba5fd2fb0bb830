// volfuse bsp: the BSP fusion tree of a scene (thesis 002 §4.5-4.6): its statistics, the
// object sets with their colours, the render queue front to back for the scene camera, and
// optionally the picture of the cells coloured by set (Figures 4.6-4.7) and the same as JSON.
// Nothing is written unless everything succeeded (the JSON is renamed into place last).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include <volfuse/fusion.hpp>
#include <volfuse/image.hpp>

#include "commands.hpp"

namespace volfuse::cli {

namespace {

struct BspOptions {
    std::string scene;
    bool demo = false;
    std::string scheme; // empty: the scene's render.bsp
    std::string output;
    std::string json;
    std::string size;
};

// "#rrggbb" of a linear colour as the PNG stores it (values written as they are).
std::string hex_color(const glm::vec3& c) {
    char text[8];
    const auto byte = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
    return text;
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : " + ") + n;
    return out.empty() ? "-" : out;
}

nlohmann::ordered_json summary_json(const Scene& scene, const FusionSummary& s) {
    nlohmann::ordered_json sets = nlohmann::ordered_json::array();
    for (const FusionSet& set : s.sets)
        sets.push_back({{"volumes", set.volumes},
                        {"meshes", set.meshes},
                        {"color", hex_color(set.color)},
                        {"cells", set.cells}});
    nlohmann::ordered_json queue = nlohmann::ordered_json::array();
    for (const FusionCell& c : s.queue) {
        const FusionSet& set = s.sets[std::size_t(c.set)];
        queue.push_back({{"set", c.set},
                         {"volumes", set.volumes},
                         {"meshes", set.meshes},
                         {"volume", c.volume_world},
                         {"faces", c.faces}});
    }
    nlohmann::ordered_json absent = nlohmann::ordered_json::array();
    for (int v : s.absent_volumes)
        absent.push_back(scene.volumes[std::size_t(v)].name);
    return {
        {"scene", scene.source},    {"scheme", bsp_scheme_name(s.scheme)},
        {"nodes", s.nodes},         {"leaves", s.leaves},
        {"fragments", s.fragments}, {"polygons", s.polygons},
        {"build_ms", s.build_ms},   {"sets", sets},
        {"queue", queue},           {"absent_volumes", absent},
    };
}

void print_summary(const Scene& scene, const FusionSummary& s) {
    std::printf("scene:      %s\n", scene.source.c_str());
    std::printf("scheme:     %s\n", bsp_scheme_name(s.scheme));
    std::printf("nodes:      %d\n", s.nodes);
    std::printf("leaves:     %d\n", s.leaves);
    std::printf("fragments:  %ld\n", s.fragments);
    std::printf("polygons:   %ld\n", s.polygons);
    std::printf("build:      %.3f ms\n", s.build_ms);
    for (int v : s.absent_volumes)
        std::printf("absent:     %s (clipped away)\n", scene.volumes[std::size_t(v)].name.c_str());

    std::size_t name_width = 7; // "volumes"
    for (const FusionSet& set : s.sets)
        name_width = std::max(name_width, joined(set.volumes).size());
    std::size_t mesh_width = 6; // "meshes"
    for (const FusionSet& set : s.sets)
        mesh_width = std::max(mesh_width, joined(set.meshes).size());
    const int nw = int(name_width), mw = int(mesh_width);

    std::printf("\nsets (colour in the cell image):\n");
    std::printf("  %-3s %-7s  %-*s  %-*s  %s\n", "set", "colour", nw, "volumes", mw, "meshes",
                "cells");
    for (std::size_t i = 0; i < s.sets.size(); ++i) {
        const FusionSet& set = s.sets[i];
        std::printf("  %-3zu %-7s  %-*s  %-*s  %d\n", i, hex_color(set.color).c_str(), nw,
                    joined(set.volumes).c_str(), mw, joined(set.meshes).c_str(), set.cells);
    }
    std::printf("\nqueue (front to back from the scene camera):\n");
    std::printf("  %4s  %-3s  %-*s  %-*s  %14s  %5s\n", "#", "set", nw, "volumes", mw, "meshes",
                "volume", "faces");
    for (std::size_t i = 0; i < s.queue.size(); ++i) {
        const FusionCell& c = s.queue[i];
        const FusionSet& set = s.sets[std::size_t(c.set)];
        std::printf("  %4zu  %-3d  %-*s  %-*s  %14.6g  %5d\n", i, c.set, nw,
                    joined(set.volumes).c_str(), mw, joined(set.meshes).c_str(), c.volume_world,
                    c.faces);
    }
    std::printf("(volume in world units cubed)\n");
}

int run_bsp(const BspOptions& o) {
    double load_ms = 0.0;
    const Scene scene = load_cli_scene(o.scene, o.demo, "", o.size, load_ms);
    const BspScheme scheme =
        o.scheme.empty() ? scene.render.bsp
                         : (o.scheme == "fast" ? BspScheme::Fast : BspScheme::MinimumComplexity);
    const FusionSummary summary = summarize_fusion(scene, scheme);

    std::unique_ptr<PendingTextFile> json;
    if (!o.json.empty())
        json =
            std::make_unique<PendingTextFile>(o.json, summary_json(scene, summary).dump(2) + "\n");
    double image_ms = 0.0;
    if (!o.output.empty()) {
        CellImageOptions options;
        options.width = scene.width;
        options.height = scene.height;
        const auto start = std::chrono::steady_clock::now();
        const Image image = render_cell_image(scene, scene.camera, scheme, options);
        image_ms = elapsed_ms(start);
        write_png(o.output, image);
    }
    if (json)
        json->commit();
    print_summary(scene, summary);
    if (!o.output.empty())
        std::printf("\n%s: %dx%d cell image, %.1f ms\n", o.output.c_str(), scene.width,
                    scene.height, image_ms);
    std::fflush(stdout);
    return 0;
}

} // namespace

Command add_bsp_command(CLI::App& app) {
    auto o = std::make_shared<BspOptions>();
    CLI::App* sub = app.add_subcommand(
        "bsp", "Print a scene's BSP fusion tree (statistics, object sets, render queue) and "
               "draw its cells coloured by object set");
    sub->add_option("scene", o->scene, "Scene file (JSON, docs/scene-format.md)")
        ->type_name("SCENE");
    sub->add_flag("--demo", o->demo, "Use the built-in demo scene (no SCENE)");
    sub->add_option("--scheme", o->scheme, "Plane selection (default: the scene's render.bsp)")
        ->check(CLI::IsMember({"fast", "minimum-complexity"}));
    sub->add_option("-o,--output", o->output, "Write the cell image as a PNG")->type_name("PNG");
    sub->add_option("--json", o->json, "Write the statistics, sets and queue as JSON")
        ->type_name("JSON");
    sub->add_option("--size", o->size, "Cell image size (default: the scene's)")
        ->check(size_validator());
    sub->footer(example("volfuse bsp scenes/three-skulls.json -o cells.png --json bsp.json"));
    return {sub, [o] { return run_bsp(*o); }};
}

} // namespace volfuse::cli
