// The render worker: one thread that owns the library's OpenGL context (made by the first
// make_renderer() on it, current on it for good) and every renderer, and renders the newest
// RenderJob pane by pane. The UI thread never waits for it: submit() replaces a job not yet
// started, a job under way is abandoned before its next pane when a newer one arrives, and
// finished panes are collected with take_results().
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "progressive_seam.hpp"
#include "render_job.hpp"

namespace volfuse::viewer {

class RenderWorker {
public:
    // `wake` is called on the worker thread after each finished pane (glfwPostEmptyEvent, so
    // the UI's wait for events returns). Starts the thread.
    explicit RenderWorker(std::function<void()> wake);
    ~RenderWorker(); // abandons the job under way after its pane, frees the renderers, joins

    RenderWorker(const RenderWorker&) = delete;
    RenderWorker& operator=(const RenderWorker&) = delete;

    void submit(RenderJob job);
    std::vector<PaneFrame> take_results();
    // A job is waiting or being rendered, or frames wait for take_results().
    bool busy() const;
    // The OpenGL device of the worker's context ("" until the first GL renderer was made, or
    // the GlError message when none could be made).
    std::string device() const;

private:
    struct Slot {
        std::unique_ptr<PaneRenderer> renderer;
        std::shared_ptr<const Scene> scene; // the scene it was made for (kept alive for it)
        Spacing spacing = Spacing::Uniform; // and the spacing of its ladder
        std::string error;                  // making it failed for `scene`
    };
    void run();
    PaneFrame render_pane(const RenderJob& job, std::size_t pane);
    bool newer_job_waiting();

    std::function<void()> wake_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::optional<RenderJob> pending_;
    bool working_ = false;
    bool stop_ = false;
    std::vector<PaneFrame> results_;
    std::string device_;
    std::map<std::string, Slot> slots_; // worker thread only
    std::thread thread_;
};

} // namespace volfuse::viewer
