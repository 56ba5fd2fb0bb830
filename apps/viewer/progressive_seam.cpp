// Progressive or plain pane renderers (progressive_seam.hpp).
#include "progressive_seam.hpp"

#include <algorithm>
#include <chrono>

namespace volfuse::viewer {

PaneRenderer::PaneRenderer(const std::string& name, const Scene& scene, double budget_ms,
                           Spacing spacing, LevelResources shared)
    : budget_ms_(budget_ms) {
    const auto start = std::chrono::steady_clock::now();
    if (name == "reference") { // CPU, minutes a frame: no ladder to measure
        plain_ = make_renderer(name);
        plain_->set_scene(scene);
    } else {
        progressive_ = std::make_unique<ProgressiveRenderer>(
            scene, name, budget_ms_, default_ladder(scene, spacing), Progress{}, std::move(shared));
    }
    setup_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::size_t PaneRenderer::first_rung() const {
    return progressive_ ? progressive_->costs().first_within(budget_ms_) : 0;
}

std::optional<Frame> PaneRenderer::render(const Camera& camera, std::size_t rung,
                                          const Interrupt& interrupted) {
    if (!progressive_)
        return plain_->render(camera);
    return progressive_->render(camera, std::min(rung, rungs() - 1), interrupted);
}

} // namespace volfuse::viewer
