// volfuse-view: the interactive viewer. Exit codes: 0 ok (a scene that did not load is shown
// in the window, not an exit code), 1 a file the viewer writes at the end could not be
// written, 2 usage (the command line, or a script that does not parse), 3 no display or no
// OpenGL context for the window, 5 a script's wait_until_refined timed out (4 is left to
// internal errors, as in the CLI).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>

#include <volfuse/error.hpp>

#include "viewer.hpp"

int main(int argc, char** argv) {
    volfuse::viewer::ViewerOptions options;
    CLI::App app{"volfuse-view: turn and edit a volfuse scene interactively (F1 in the window "
                 "lists the mouse and keys)"};
    app.add_option("scene", options.scene, "scene file (JSON), or 'demo' for the built-in scene");
    std::string size, window;
    app.add_option("--size", size, "render size WxH (default: the scene's image.size)");
    app.add_option("--window", window, "window size WxH (default 1280x800)");
    app.add_option("--split", options.split, "panes at the start, 1-4")->check(CLI::Range(1, 4));
    app.add_option("--renderer", options.renderers,
                   "renderer of each pane in turn (a volfuse renderer, 'difference' or "
                   "'bsp-cells'; default: by the scene's content)");
    app.add_option("--script", options.script,
                   "play the events of this JSON file into the window, then exit "
                   "(apps/viewer/script.hpp lists them)");
    app.add_option("--screenshot", options.screenshot,
                   "with --script: write the panes as shown (no panels) to this PNG at the end");
    app.add_option("--save-scene", options.save_scene,
                   "with --script: write the edited scene with the camera it ended at");
    app.add_option("--log", options.log, "write per-frame timings (JSON) at exit");
    app.add_option("--spacing", options.spacing,
                   "sample spacing of the refining rungs: uniform, or near (denser near the eye)")
        ->transform(CLI::CheckedTransformer(volfuse::spacing_names()))
        ->default_str("uniform");
    app.footer("Example:\n  volfuse-view scenes/three-skulls.json --split 4\n"
               "  xvfb-run -a -s \"-screen 0 1280x1024x24\" volfuse-view "
               "scene.json --script events.json --screenshot out.png --log frames.json");
    try {
        app.parse(argc, argv);
        auto parse_size = [](const std::string& text, int& w, int& h, const char* flag) {
            if (text.empty())
                return;
            if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 ||
                h > 16384)
                throw CLI::ValidationError(flag, "expected WxH, e.g. 512x512, got " + text);
        };
        parse_size(size, options.width, options.height, "--size");
        parse_size(window, options.window_width, options.window_height, "--window");
        if (options.script.empty() && (!options.screenshot.empty() || !options.save_scene.empty()))
            throw CLI::ValidationError("--screenshot/--save-scene", "need --script");
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        volfuse::viewer::Viewer viewer(options);
        return viewer.run();
    } catch (const volfuse::InputError& e) {
        std::fprintf(stderr, "volfuse-view: %s\n", e.what());
        return 2;
    } catch (const volfuse::GlError& e) {
        std::fprintf(stderr, "volfuse-view: %s\n", e.what());
        return 3;
    }
}
