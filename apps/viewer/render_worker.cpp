// The render worker's thread (render_worker.hpp).
#include "render_worker.hpp"

#include <volfuse/error.hpp>
#include <volfuse/fusion.hpp>

namespace volfuse::viewer {

namespace {

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

} // namespace

RenderWorker::RenderWorker(std::function<void()> wake)
    : wake_(std::move(wake)), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        pending_.reset();
    }
    changed_.notify_all();
    thread_.join();
}

void RenderWorker::submit(RenderJob job) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_ = std::move(job);
    }
    changed_.notify_all();
}

std::vector<PaneFrame> RenderWorker::take_results() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<PaneFrame> out = std::move(results_);
    results_.clear();
    return out;
}

bool RenderWorker::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return working_ || pending_.has_value() || !results_.empty();
}

std::string RenderWorker::device() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return device_;
}

bool RenderWorker::newer_job_waiting() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pending_.has_value() || stop_;
}

void RenderWorker::run() {
    for (;;) {
        RenderJob job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            working_ = false;
            changed_.wait(lock, [this] { return stop_ || pending_.has_value(); });
            if (stop_)
                break;
            job = std::move(*pending_);
            pending_.reset();
            working_ = true;
        }
        for (std::size_t pane = 0; pane < job.renderers.size(); ++pane) {
            if (job.renderers[pane].empty())
                continue;
            PaneFrame frame = render_pane(job, pane);
            if (frame.abandoned)
                break; // the newest input came mid-rung; its job draws this pane again
            {
                std::lock_guard<std::mutex> lock(mutex_);
                results_.push_back(std::move(frame));
            }
            if (wake_)
                wake_();
            if (newer_job_waiting())
                break; // the newest input abandons the rest of this job
        }
    }
    slots_.clear(); // GL objects go while the context is current on this thread
}

PaneFrame RenderWorker::render_pane(const RenderJob& job, std::size_t pane) {
    PaneFrame out;
    out.job = job.id;
    out.pane = pane;
    out.renderer = job.renderers[pane];
    out.scene = job.scene;
    out.camera = job.camera;
    out.submitted = job.submitted;
    out.moving = job.moving;
    out.spacing = job.spacing;
    out.started = Clock::now();
    try {
        if (out.renderer == kBspCells) {
            CellImageOptions options;
            options.width = job.scene->width;
            options.height = job.scene->height;
            out.frame.image =
                render_cell_image(*job.scene, job.camera, job.scene->render.bsp, options);
            out.frame.stats.wall_ms = ms_between(out.started, Clock::now());
        } else {
            Slot& slot = slots_[out.renderer];
            if (slot.scene != job.scene || slot.spacing != job.spacing) {
                // The uploads of this pane's last renderer, else of another pane's: the new
                // renderer draws from them where its scene allows (a renderer switch, a
                // transfer-function edit), so they are kept while it is made. The rest of
                // the old renderer's GL objects go first.
                LevelResources shared = slot.renderer ? slot.renderer->levels() : LevelResources{};
                for (const auto& entry : slots_)
                    if (shared.uploads.empty() && entry.second.renderer)
                        shared = entry.second.renderer->levels();
                slot.renderer.reset();
                slot.scene = job.scene;
                slot.spacing = job.spacing;
                slot.error.clear();
                try {
                    slot.renderer = std::make_unique<PaneRenderer>(
                        out.renderer, *job.scene, kDragBudgetMs, job.spacing, std::move(shared));
                    if (out.renderer != "reference") {
                        std::lock_guard<std::mutex> lock(mutex_);
                        if (device_.empty())
                            device_ = gl_device();
                    }
                } catch (const std::exception& e) {
                    slot.renderer.reset();
                    slot.error = e.what();
                }
                out.set_scene_ms = ms_between(out.started, Clock::now());
            }
            if (!slot.error.empty())
                throw InputError("", slot.error);
            out.rungs = slot.renderer->rungs();
            const long asked = pane < job.rungs.size() ? job.rungs[pane] : kFirstRung;
            out.rung = asked == kFirstRung ? slot.renderer->first_rung()
                                           : std::min(std::size_t(asked), out.rungs - 1);
            // A rung climbed while the view rests gives way to new input mid-rung; the first
            // rung of a new view does not, or a drag whose steps come faster than that rung
            // would never see an image.
            Interrupt interrupted;
            if (asked != kFirstRung)
                interrupted = [this] { return newer_job_waiting(); };
            std::optional<Frame> drawn = slot.renderer->render(job.camera, out.rung, interrupted);
            out.abandoned = !drawn;
            if (drawn)
                out.frame = std::move(*drawn);
        }
    } catch (const std::exception& e) {
        out.error = e.what();
        out.frame = Frame{};
    }
    out.finished = Clock::now();
    return out;
}

} // namespace volfuse::viewer
