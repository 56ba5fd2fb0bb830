// The timing log (frame_log.hpp).
#include "frame_log.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include <volfuse/error.hpp>

namespace volfuse::viewer {

namespace {

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

} // namespace

FrameLog::FrameLog() : start_(Clock::now()) {}

double FrameLog::now_ms() const {
    return ms_between(start_, Clock::now());
}

void FrameLog::frame_shown(const PaneFrame& f, double upload_ms) {
    const double t = now_ms();
    shown_.push_back({f.job, f.pane, f.renderer, f.moving, f.rung, f.rungs, f.spacing,
                      f.frame.stats.samples, t, ms_between(f.submitted, f.started),
                      f.frame.stats.wall_ms, f.frame.stats.gpu_ms, f.set_scene_ms,
                      ms_between(f.submitted, Clock::now()), upload_ms, f.error});
    if (!drags_.empty() && f.pane == 0 && f.job >= drags_.back().first_job && f.error.empty()) {
        Drag& d = drags_.back();
        if (d.first_render_ms < 0)
            d.first_render_ms = t - d.start_ms;
        if (d.end_ms < 0)
            ++d.rendered_frames;
    }
    for (Switch& s : switches_)
        if (s.ms < 0 && s.pane == f.pane && f.job >= s.job && f.renderer == s.to)
            s.ms = t - s.start_ms;
}

void FrameLog::ui_frame() {
    ++ui_frames_;
    if (dragging_) {
        Drag& d = drags_.back();
        ++d.ui_frames;
        if (d.first_ui_frame_ms < 0)
            d.first_ui_frame_ms = now_ms() - d.start_ms;
    }
}

void FrameLog::drag_moved(std::uint64_t job) {
    if (dragging_)
        return;
    dragging_ = true;
    Drag d;
    d.start_ms = now_ms();
    d.first_job = job;
    drags_.push_back(d);
}

void FrameLog::drag_ended() {
    if (!dragging_)
        return;
    dragging_ = false;
    drags_.back().end_ms = now_ms();
}

void FrameLog::renderer_switched(std::size_t pane, const std::string& from, const std::string& to,
                                 std::uint64_t job) {
    switches_.push_back({pane, from, to, job, now_ms()});
}

void FrameLog::error_shown(const std::string& message) {
    errors_.push_back(message);
}

void FrameLog::set_info(const std::string& scene, const std::string& device) {
    scene_ = scene;
    device_ = device;
}

void FrameLog::write(const std::filesystem::path& path) const {
    using Json = nlohmann::ordered_json;
    Json doc;
    doc["scene"] = scene_;
    doc["device"] = device_;
    doc["duration_ms"] = now_ms();
    doc["ui_frames"] = ui_frames_;
    Json frames = Json::array();
    for (const Shown& s : shown_) {
        Json f{{"job", s.job},
               {"pane", s.pane},
               {"renderer", s.renderer},
               {"moving", s.moving},
               {"rung", s.rung},
               {"rungs", s.rungs},
               {"spacing", spacing_name(s.spacing)},
               {"samples", s.samples},
               {"t_ms", s.t_ms},
               {"queue_ms", s.queue_ms},
               {"render_ms", s.render_ms},
               {"gpu_ms", s.gpu_ms},
               {"set_scene_ms", s.set_scene_ms},
               {"latency_ms", s.latency_ms},
               {"upload_ms", s.upload_ms}};
        if (!s.error.empty())
            f["error"] = s.error;
        frames.push_back(std::move(f));
    }
    doc["frames"] = std::move(frames);
    Json drags = Json::array();
    for (const Drag& d : drags_) {
        const double seconds = ((d.end_ms >= 0 ? d.end_ms : now_ms()) - d.start_ms) / 1000.0;
        drags.push_back(Json{{"start_ms", d.start_ms},
                             {"duration_ms", seconds * 1000.0},
                             {"ui_frames", d.ui_frames},
                             {"ui_fps", seconds > 0 ? d.ui_frames / seconds : 0.0},
                             {"rendered_frames", d.rendered_frames},
                             {"render_fps", seconds > 0 ? d.rendered_frames / seconds : 0.0},
                             {"first_ui_frame_ms", d.first_ui_frame_ms},
                             {"first_render_ms", d.first_render_ms}});
    }
    doc["drags"] = std::move(drags);
    Json switches = Json::array();
    for (const Switch& s : switches_)
        switches.push_back(Json{{"pane", s.pane}, {"from", s.from}, {"to", s.to}, {"ms", s.ms}});
    doc["renderer_switches"] = std::move(switches);
    doc["errors"] = errors_;
    std::ofstream out(path);
    out << doc.dump(2) << "\n";
    if (!out)
        throw InputError(path.string(), "cannot write the log");
}

} // namespace volfuse::viewer
