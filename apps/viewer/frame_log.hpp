// The viewer's timing log (--log FILE.json): every pane frame shown, with its times (queue:
// submitted to started; set_scene: make_renderer and set_scene before it; render: render()'s
// wall ms; latency: submitted to shown; upload: to 8 bits and into the window's texture); every
// drag, with the UI's and the renderer's frames per second during it and the time to the first
// frame shown after it began (the reprojected billboard: first window frame; a new image: first
// rendered frame); every renderer switch, with the time from the switch to the new renderer's first
// image; and every error the window showed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render_job.hpp"

namespace volfuse::viewer {

class FrameLog {
public:
    FrameLog();

    // A pane frame reached the screen; its conversion to 8 bits and texture upload took
    // `upload_ms` on the UI thread.
    void frame_shown(const PaneFrame& frame, double upload_ms);
    // One window frame was drawn.
    void ui_frame();
    // The camera changed by a drag (the first call of a drag starts it).
    void drag_moved(std::uint64_t job);
    void drag_ended();
    void renderer_switched(std::size_t pane, const std::string& from, const std::string& to,
                           std::uint64_t job);
    void error_shown(const std::string& message);
    void set_info(const std::string& scene, const std::string& device);

    // Throws InputError naming the file when it cannot be written.
    void write(const std::filesystem::path& path) const;

private:
    double now_ms() const;
    struct Shown {
        std::uint64_t job;
        std::size_t pane;
        std::string renderer;
        bool moving;
        std::size_t rung, rungs;
        Spacing spacing;
        std::uint64_t samples;
        double t_ms, queue_ms, render_ms, gpu_ms, set_scene_ms, latency_ms, upload_ms;
        std::string error;
    };
    struct Drag {
        double start_ms = 0, end_ms = -1;
        std::uint64_t first_job = 0;
        int ui_frames = 0, rendered_frames = 0;
        double first_ui_frame_ms = -1, first_render_ms = -1;
    };
    struct Switch {
        std::size_t pane;
        std::string from, to;
        std::uint64_t job;
        double start_ms, ms = -1;
    };
    Clock::time_point start_;
    std::vector<Shown> shown_;
    std::vector<Drag> drags_;
    std::vector<Switch> switches_;
    std::vector<std::string> errors_;
    std::string scene_, device_;
    long ui_frames_ = 0;
    bool dragging_ = false;
};

} // namespace volfuse::viewer
