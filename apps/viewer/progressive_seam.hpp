// The one place where progressive refinement (include/volfuse/progressive.hpp) meets the
// viewer: each pane's GL renderer is a ProgressiveRenderer over the pane's scene; a job for a
// new view (a drag's step, an edit) draws the first rung predicted within kDragBudgetMs, and
// each later job while the view rests draws the next rung, up to the last (the scene as it
// is). The CPU renderers (reference) have one rung.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include <volfuse/progressive.hpp>
#include <volfuse/renderer.hpp>

namespace volfuse::viewer {

// A pane's renderer for one scene: progressive for the GL renderers, plain for the CPU one.
class PaneRenderer {
public:
    // `scene` must stay alive while this is used; its level copies and uploads come from
    // `shared` (another pane's, or this pane's before an edit) where they serve the scene.
    // Throws what make_renderer and set_scene throw.
    PaneRenderer(const std::string& name, const Scene& scene, double budget_ms, Spacing spacing,
                 LevelResources shared);

    std::size_t rungs() const { return progressive_ ? progressive_->ladder().size() : 1; }
    // The finest rung predicted to take at most the budget (a new view starts there).
    std::size_t first_rung() const;
    // Draws `rung` (clamped to the last) at the scene's image size; nullopt when
    // `interrupted` abandoned it mid-rung.
    std::optional<Frame> render(const Camera& camera, std::size_t rung,
                                const Interrupt& interrupted);
    // Set-up time (level copies, uploads, the cost model's measurements).
    double setup_ms() const { return setup_ms_; }
    // Its level copies and uploads, for the next renderer of this scene (none for the CPU
    // reference).
    LevelResources levels() const {
        return progressive_ ? progressive_->levels() : LevelResources{};
    }

private:
    std::unique_ptr<ProgressiveRenderer> progressive_;
    std::unique_ptr<Renderer> plain_;
    double budget_ms_;
    double setup_ms_ = 0.0;
};

} // namespace volfuse::viewer
