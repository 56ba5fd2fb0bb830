// The CPU reference renderer ("reference"): the DESIGN.md §1 model evaluated directly in
// double precision (ray_integrator.hpp states the exact rules), one ray per pixel centre,
// spread over threads by rows. Slow by design; every GL renderer is tested against it.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include <volfuse/progress.hpp>
#include <volfuse/renderer.hpp>

namespace volfuse {

namespace reference {
struct PreparedVolume;
struct PreparedMesh;
} // namespace reference

struct ReferenceOptions {
    // Longest sub-step along a ray in world units; 0 picks default_max_step(scene).
    double max_step = 0.0;
    // Threads rendering rows; 0 means std::thread::hardware_concurrency().
    unsigned threads = 0;
    // Called with the finished share of rows, from the thread that called render() only;
    // may be empty.
    Progress progress;
};

// The default sub-step, in world units: min(scene.render.step / 8, h / 16), or
// min(step / 8, h / 64) when any volume is shaded, with h the smallest voxel spacing of any
// volume. Chosen so that halving it changes no pixel by more than 1e-4 (DESIGN.md §1) in
// exact mode (no early termination); the sampling error scales with the voxel size.
// Largest pixel change from halving, measured when this was written on Colin27 (1 mm T1,
// mri-brain, window 0..255, front view, 16x16 to 40x40 pixels):
//   unshaded: h / 8 -> 1.8e-4, h / 16 -> 5.0e-5
//   shaded:   h / 16 -> 1.5e-3, h / 32 -> 2.4e-4, h / 64 -> 3.6e-5..4.4e-5
// (shaded needs the finer step because where the gradient passes near zero the normal
// g / sqrt(|g|^2 + eps^2) of shading.hpp turns within ~0.03 mm). convergence_test.cpp and
// reference_data_test.cpp hold this. With early termination the stopping sub-step moves
// with the step (a first-order effect, up to about 0.01 * sigma * step), which this
// criterion does not cover.
double default_max_step(const Scene& scene);

class ReferenceRenderer final : public Renderer {
public:
    // Throws std::invalid_argument when options.max_step is negative or not finite.
    explicit ReferenceRenderer(ReferenceOptions options = {});
    ~ReferenceRenderer() override;

    std::string_view name() const override { return "reference"; }
    // Throws InputError naming the scene and volume when a volume's world_from_index is
    // singular or not finite. It has nothing to share: `shared` is ignored.
    using Renderer::set_scene;
    void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) override;
    // Renders scene.width x scene.height; stats: rays = pixels, samples = sub-steps summed
    // over the volumes active in them, wall_ms. Throws std::logic_error without a scene.
    Frame render(const Camera& camera) override;

    // The sub-step length render() uses for the scene set last (options or default).
    double max_step() const { return max_step_; }

private:
    ReferenceOptions options_;
    const Scene* scene_ = nullptr;
    std::vector<reference::PreparedVolume> volumes_;
    std::vector<reference::PreparedMesh> meshes_;
    double max_step_ = 0.0;
};

std::unique_ptr<Renderer> make_reference_renderer(ReferenceOptions options = {});

} // namespace volfuse
