// The volfuse subcommands and what they share. Each cmd_*.cpp adds one subcommand to the CLI11
// app and returns the action main() runs once parsing succeeded. Actions report failures by
// throwing: volfuse::InputError (exit 1), UsageError (exit 2), volfuse::GlError (exit 3);
// main() turns them into "volfuse: ..." on stderr by report_current_exception().
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include <volfuse/progressive.hpp>
#include <volfuse/renderer.hpp>
#include <volfuse/scene.hpp>

#include "exit_codes.hpp"

namespace volfuse::cli {

struct Command {
    CLI::App* app;            // the subcommand, owned by the parent app
    std::function<int()> run; // returns the exit code
};

Command add_render_command(CLI::App& app);
Command add_info_command(CLI::App& app);
Command add_diff_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_bsp_command(CLI::App& app);
Command add_dch_command(CLI::App& app);

// --- shared helpers (cli_common.cpp) ---

struct ImageSize {
    int width = 0;
    int height = 0;
};
// "WxH" with both in 1..16384; nullopt otherwise.
std::optional<ImageSize> parse_size(const std::string& text);
// A CLI11 check for WxH options.
CLI::Validator size_validator();
// A CLI11 check that accepts the names of renderer_names().
CLI::Validator renderer_validator();
// The footer of a command's --help: "Example:" and `command_lines` (one or more, split at
// newlines) indented below it.
std::string example(const std::string& command_lines);

// The scene from SCENE or, with `demo`, demo_scene(); exactly one must be given (UsageError).
// Applies --renderer and --size overrides (empty keeps the scene's; --size is the image size
// the scene's default camera is framed for), and checks the scene's renderer name. `load_ms`
// gets the wall time of loading.
Scene load_cli_scene(const std::string& scene_path, bool demo, const std::string& renderer,
                     const std::string& size, double& load_ms);

double elapsed_ms(std::chrono::steady_clock::time_point since);

// A scene loaded as load_cli_scene() does and its renderer after set_scene(), with the wall
// times (ms) of both steps.
struct PreparedScene {
    Scene scene;
    std::unique_ptr<Renderer> renderer;
    double load_ms = 0.0;
    double setup_ms = 0.0;
};
PreparedScene prepare_scene(const std::string& scene_path, bool demo, const std::string& renderer,
                            const std::string& size);

// render --progressive: the default ladder's rungs, spaced by `spacing` below the last, into
// `dir` (progressive_run.cpp); `final_png`, when not empty, gets the last rung.
int run_progressive(const Scene& scene, const std::string& renderer, const std::string& dir,
                    double budget_ms, Spacing spacing, const std::string& final_png);

// The GL device `renderer` draws on (gl_device()), or "" for the CPU reference.
std::string gl_device_of(const Renderer& renderer);

// The statistics JSON of render and bench: "scene", "renderer", "width", "height",
// "gl_device" (GL renderers), then the members of `rest` (an object) in their order.
nlohmann::ordered_json run_stats_json(const Scene& scene, const Renderer& renderer,
                                      const nlohmann::ordered_json& rest);

// A text file written to a temporary file beside `path` at construction and renamed over
// `path` by commit(); removed if never committed. Throws InputError naming the file.
class PendingTextFile {
public:
    PendingTextFile(std::filesystem::path path, const std::string& text);
    ~PendingTextFile();
    PendingTextFile(const PendingTextFile&) = delete;
    PendingTextFile& operator=(const PendingTextFile&) = delete;
    void commit();

private:
    std::filesystem::path path_;
    std::filesystem::path temp_;
    bool committed_ = false;
};

} // namespace volfuse::cli
