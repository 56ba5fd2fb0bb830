// The one place where progressive refinement plugs into the viewer.
//
// Until the library's ProgressiveRenderer (include/volfuse/progressive.hpp) lands, a ladder
// has one rung, full quality, drawn by Renderer::render(camera). With it: rung_count() is
// ladder().size(), first_rung() is ProgressiveRenderer::first_rung(budget_ms) during a drag,
// render_rung() is ProgressiveRenderer::render(camera, rung), and the UI climbs a rung each
// job while the view rests (viewer.cpp, next_rung()).
#pragma once

#include <cstddef>

#include <volfuse/renderer.hpp>

namespace volfuse::viewer {

// Rungs of the quality ladder for a renderer; the last is full quality.
inline std::size_t rung_count(const Renderer&) {
    return 1;
}

// The coarsest rung expected to finish within `budget_ms` (during a drag).
inline std::size_t first_rung(const Renderer&, double /*budget_ms*/) {
    return 0;
}

inline Frame render_rung(Renderer& renderer, const Camera& camera, std::size_t /*rung*/) {
    return renderer.render(camera);
}

} // namespace volfuse::viewer
