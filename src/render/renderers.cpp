// make_renderer: the renderers by name (include/volfuse/renderer.hpp).
#include <volfuse/error.hpp>
#include <volfuse/renderer.hpp>

#include "abuffer/abuffer_renderer.hpp"
#include "adaptive/adaptive_renderer.hpp"
#include "fusion/scene_cells.hpp"
#include "gl/context.hpp"
#include "raycast/cell_raycast_renderer.hpp"
#include "raycast/raycast_renderer.hpp"
#include "reference/reference_renderer.hpp"
#include "slice/cell_slice_renderer.hpp"

namespace volfuse {

std::vector<std::string> renderer_names() {
    return {"raycast", "cell-raycast", "cell-slice", "abuffer", "adaptive", "reference"};
}

std::string gl_device() {
    const gl::GlContext& context = gl::GlContext::instance();
    return context.renderer() + ", " + context.version() + ", EGL " + context.platform();
}

std::string default_renderer(const Scene& scene) {
    if (scene.meshes.empty())
        return "raycast";
    if (scene.volumes.empty())
        return "abuffer";
    for (const SceneMesh& mesh : scene.meshes) {
        std::string why;
        if (!fusion::convex_mesh_shape(mesh, why))
            return "abuffer";
    }
    return "cell-raycast";
}

std::unique_ptr<Renderer> make_renderer(std::string_view name) {
    if (name == "raycast")
        return render::make_raycast_renderer();
    if (name == "abuffer")
        return render::make_abuffer_renderer();
    if (name == "cell-raycast")
        return render::make_cell_raycast_renderer();
    if (name == "adaptive")
        return render::make_adaptive_renderer();
    if (name == "cell-slice")
        return render::make_cell_slice_renderer();
    if (name == "reference") // slow: draws a progress bar when stderr is a terminal
        return make_reference_renderer(
            {.max_step = 0.0, .threads = 0, .progress = terminal_progress("reference")});
    std::string known;
    for (const std::string& n : renderer_names())
        known += (known.empty() ? "" : ", ") + n;
    throw InputError("", "unknown renderer '" + std::string(name) + "' (known: " + known + ")");
}

} // namespace volfuse
