// What the UI thread asks the render worker for, and what comes back (render_worker.hpp).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/progressive.hpp>
#include <volfuse/renderer.hpp>
#include <volfuse/scene.hpp>

namespace volfuse::viewer {

using Clock = std::chrono::steady_clock;

// The pseudo-renderer that draws the BSP fusion cells (render_cell_image(), on the CPU).
inline constexpr const char* kBspCells = "bsp-cells";

// The time a frame of a new view may take (its first rung is chosen to fit it).
inline constexpr double kDragBudgetMs = 30.0;
inline constexpr long kFirstRung = -1;

// One view of the scene for every pane. Only the newest job matters: a job the worker has not
// started is replaced by the next, and a job under way is abandoned between panes.
struct RenderJob {
    std::uint64_t id = 0;               // increasing
    std::shared_ptr<const Scene> scene; // never null; a new pointer after every edit
    Camera camera;                      // replaces scene->camera
    std::vector<std::string> renderers; // per pane: a make_renderer() name, kBspCells or ""
    bool moving = false;                // made during a drag (for the log)
    // Progressive (progressive_seam.hpp), per pane: the rung to draw, or kFirstRung for a new
    // view (the first rung predicted within kDragBudgetMs); the UI climbs one rung a job
    // while the view rests.
    std::vector<long> rungs;
    Spacing spacing = Spacing::Uniform; // of the rungs below the last
    Clock::time_point submitted = Clock::now();
};

// One pane's finished frame (or its error).
struct PaneFrame {
    std::uint64_t job = 0;
    std::size_t pane = 0;
    std::string renderer;
    std::shared_ptr<const Scene> scene;
    Camera camera; // the camera it was rendered with
    Frame frame;   // image empty when `error` is set
    std::string error;
    double set_scene_ms = 0.0; // make_renderer + set_scene before this frame (0: had the scene)
    std::size_t rung = 0, rungs = 1;
    Spacing spacing = Spacing::Uniform;
    bool moving = false;    // the job was made during a drag
    bool abandoned = false; // newer input arrived mid-rung: no image, the newer job redraws
    Clock::time_point submitted, started, finished;
};

} // namespace volfuse::viewer
