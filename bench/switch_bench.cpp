// What a renderer switch (or a new pane) costs with and without the first renderer's
// uploads shared (SceneResources): set_scene and first-frame wall times per renderer, for a
// scene file; with --progressive, what the viewer's switch costs: a ProgressiveRenderer made
// alone against one given the first's level copies and uploads (LevelResources), both
// including the same cost-model frames. Usage: volfuse_switch_bench [--progressive] SCENE
// [RENDERER...] (default: raycast then cell-raycast, cell-slice, abuffer).
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <volfuse/progressive.hpp>
#include <volfuse/renderer.hpp>
#include <volfuse/scene_loader.hpp>

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

int progressive_switches(const volfuse::Scene& scene, const std::vector<std::string>& names) {
    auto start = std::chrono::steady_clock::now();
    const volfuse::ProgressiveRenderer first(scene, names[0]);
    std::printf("| renderer | progressive set-up alone ms | given the levels ms | saved ms |\n"
                "|---|---|---|---|\n| %s (first) | %.1f | - | - |\n",
                names[0].c_str(), ms_since(start));
    for (std::size_t i = 1; i < names.size(); ++i) {
        double alone_ms = 0.0;
        {
            start = std::chrono::steady_clock::now();
            const volfuse::ProgressiveRenderer alone(scene, names[i]);
            alone_ms = ms_since(start);
        }
        start = std::chrono::steady_clock::now();
        const volfuse::ProgressiveRenderer given(scene, names[i], 30.0, {}, {}, first.levels());
        const double given_ms = ms_since(start);
        std::printf("| %s | %.1f | %.1f | %.1f |\n", names[i].c_str(), alone_ms, given_ms,
                    alone_ms - given_ms);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) try {
    const bool progressive = argc > 1 && std::string(argv[1]) == "--progressive";
    if (argc < 2 + int(progressive)) {
        std::fprintf(stderr, "usage: volfuse_switch_bench [--progressive] SCENE [RENDERER...]\n");
        return 2;
    }
    std::vector<std::string> names(argv + 2 + int(progressive), argv + argc);
    if (names.empty())
        names = {"raycast", "cell-raycast", "cell-slice", "abuffer"};
    const volfuse::Scene scene = volfuse::load_scene(argv[1 + int(progressive)]);
    if (progressive)
        return progressive_switches(scene, names);
    auto first = volfuse::make_renderer(names[0]);
    auto start = std::chrono::steady_clock::now();
    first->set_scene(scene);
    std::printf("| renderer | set_scene alone ms | set_scene shared ms | first frame ms |\n"
                "|---|---|---|---|\n| %s (first) | %.1f | - | ",
                names[0].c_str(), ms_since(start));
    start = std::chrono::steady_clock::now();
    first->render(scene.camera);
    std::printf("%.1f |\n", ms_since(start));
    for (std::size_t i = 1; i < names.size(); ++i) {
        double alone_ms = 0.0, shared_ms = 0.0;
        {
            auto alone = volfuse::make_renderer(names[i]);
            start = std::chrono::steady_clock::now();
            alone->set_scene(scene);
            alone_ms = ms_since(start);
        }
        auto shared = volfuse::make_renderer(names[i]);
        start = std::chrono::steady_clock::now();
        shared->set_scene(scene, first->resources());
        shared_ms = ms_since(start);
        start = std::chrono::steady_clock::now();
        shared->render(scene.camera);
        std::printf("| %s | %.1f | %.1f | %.1f |\n", names[i].c_str(), alone_ms, shared_ms,
                    ms_since(start));
    }
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "volfuse_switch_bench: %s\n", e.what());
    return 1;
}
