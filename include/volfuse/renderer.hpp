// The renderer interface every method implements, and the frame it returns.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/image.hpp>
#include <volfuse/scene.hpp>

namespace volfuse {

struct RenderStats {
    double gpu_ms = 0.0;       // GPU time of the frame from timer queries (0 for CPU renderers)
    double wall_ms = 0.0;      // wall-clock time of render(), including the read-back
    std::uint64_t rays = 0;    // rays (pixels) that were marched
    std::uint64_t samples = 0; // volume sample positions evaluated
    std::uint64_t programs_compiled = 0; // shader variants compiled for this frame (GL)
    std::uint64_t program_switches = 0;  // glUseProgram calls that changed the program (GL)
    std::uint64_t cells = 0;             // BSP cells drawn (cell renderers)
    // A-buffer fragments stored; adaptive: pixel-level work items (a pixel of a pyramid level
    // on a slice that it synthesises, samples or composites)
    std::uint64_t fragments = 0;
    std::uint64_t syntheses = 0;    // adaptive: pyramid pixels synthesised from coarser ones
    std::uint64_t fills = 0;        // A-buffer fill passes (> 1 when the pool grew)
    std::uint64_t dropped = 0;      // A-buffer fragments a fixed array left out
    std::uint32_t max_depth = 0;    // A-buffer: the largest fragment count of a pixel
    std::uint64_t bricks = 0;       // GL: volume bricks on the GPU
    std::uint64_t atlases = 0;      // GL: 3D textures holding them
    std::uint64_t volume_bytes = 0; // GL: bytes of those textures (values and gradients)
    // GL: per scene volume, the finest pyramid level drawn (0: full resolution; the GPU
    // memory budget, RenderSettings::gpu_memory, may ask for coarser ones).
    std::vector<int> levels;
    // GL, under a budget that asked for levels: the bricks on the GPU per level (index),
    // over all volumes; empty when every volume is drawn as it is.
    std::vector<std::uint64_t> brick_levels;
    // GL: bricks uploaded before this frame because its camera asked for other levels.
    std::uint64_t bricks_uploaded = 0;
    double oracle_ms = 0.0; // time set_scene spent on the sampling oracle (render.oracle)
    // GL: time set_scene spent on pre-integration tables (transfer_function.preintegrated).
    double preintegration_ms = 0.0;
    double pyramid_ms = 0.0;         // GL: time set_scene spent on the budget and its levels
    std::uint64_t pyramid_bytes = 0; // GL: host bytes of the coarser levels built
    // GPU ms per stage of the frame, in order (A-buffer: bounds, fill, classify, resolve).
    std::vector<std::pair<std::string, double>> stages;
};

struct Frame {
    Image image; // the final picture, background composited under
    RenderStats stats;
    // Fragments per pixel, row 0 at the top (A-buffer renderer; empty for the others).
    std::vector<std::uint32_t> depth_complexity;
};

// A scene's data made ready for the GL renderers: its volumes on the GPU (bricks, levels,
// page tables) and, once a cell renderer asks, its BSP cells. Renderers of one scene share
// them instead of each uploading and building its own (render/common/scene_resources.hpp).
class SceneResources;

// Asked between the parts of an interruptible frame (Renderer::render_interruptible); true
// abandons the frame, as new input does a progressive rung that no longer matters.
using Interrupt = std::function<bool()>;

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual std::string_view name() const = 0;
    // Takes the scene's data (uploads textures, builds acceleration structures). The scene
    // must stay alive while the renderer uses it. May be called again with another scene.
    void set_scene(const Scene& scene) { set_scene(scene, nullptr); }
    // The same, drawing from `shared` (another renderer's resources()) instead of making its
    // own: `scene` may differ from the scene they were made for only in the renderer,
    // render.step, the image size, the camera, the background, the settings of one
    // renderer (oracle, adaptive, abuffer, shaders, pre-integration) and, where the volumes
    // fit the GPU budget whole, the transfer functions; anything else is a caller's bug
    // (std::logic_error). CPU renderers ignore it.
    virtual void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) = 0;
    // What this renderer draws from, for others to share; null for CPU renderers and before
    // set_scene.
    virtual std::shared_ptr<SceneResources> resources() const { return nullptr; }
    // Renders the scene set last through `camera` at the scene's image size.
    virtual Frame render(const Camera& camera) = 0;
    // render(camera), asking `interrupted` (when set) between the parts of the frame where
    // the renderer can split it, each part drawn to the end first: raycast and adaptive by
    // bands of rows, cell-raycast and cell-slice by cells, abuffer by stages (ray bounds,
    // fill, classification) and bands of each depth group's pixels in the resolve.
    // nullopt when it abandoned the frame. The same pixels as render() when it is not.
    virtual std::optional<Frame> render_interruptible(const Camera& camera,
                                                      const Interrupt& interrupted) {
        (void)interrupted;
        return render(camera);
    }
};

// Renderer names the CLI accepts.
std::vector<std::string> renderer_names();
// The OpenGL device the GL renderers draw on: GL_RENDERER, GL_VERSION and the EGL platform.
// Makes the process's context if there is none yet; throws GlError when that fails.
std::string gl_device();
// Empty when renderers of `scene` can draw from `resources` (Renderer::set_scene), else the
// first thing that differs ("volumes[1]: transform", "render.brick_size", ...).
std::string resources_mismatch(const SceneResources& resources, const Scene& scene);
// The fastest renderer that draws everything in `scene`: raycast for volumes alone,
// cell-raycast where every mesh is closed and convex and there are volumes, else abuffer.
std::string default_renderer(const Scene& scene);
// Makes a renderer by name; throws InputError for an unknown name and GlError when a GL renderer
// cannot get an OpenGL 4.5 context.
std::unique_ptr<Renderer> make_renderer(std::string_view name);

} // namespace volfuse
