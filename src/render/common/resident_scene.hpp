// The scene a GL renderer draws under its GPU memory budget (RenderSettings::gpu_memory,
// DESIGN.md §1 "Bricks and levels"): the scene itself when its volumes' bricks fit, else a
// copy in which volumes are replaced by coarser levels of their pyramids, chosen by
// sampling::choose_levels (the volume taking the most bytes goes one level coarser until
// all fit). Level l is downsample(volume, 2^l), built from level l - 1 by a 2x2x2 box
// average, only as far as the budget asks; the levels built and the time they took are
// reported in the frame statistics.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <volfuse/scene.hpp>

namespace volfuse::render {

// The budget for `settings`: gpu_memory when set, else three quarters of the device's
// dedicated memory where the driver reports it, else kDefaultGpuMemory.
std::uint64_t gpu_memory_budget(const RenderSettings& settings);

class ResidentScene {
public:
    ResidentScene() = default;
    // Throws InputError naming the scene and `who` (the renderer) when even the coarsest
    // levels do not fit the budget.
    ResidentScene(const Scene& scene, const char* who);

    // What the renderer draws; valid while the scene given lives (DESIGN: renderers keep
    // the scene alive) and this object does.
    const Scene& scene() const { return copy_ ? *copy_ : *scene_; }
    const std::vector<int>& levels() const { return levels_; } // per volume
    double pyramid_ms() const { return pyramid_ms_; }          // the budget's work in set_scene
    std::uint64_t pyramid_bytes() const { return pyramid_bytes_; }

private:
    const Scene* scene_ = nullptr;
    std::unique_ptr<Scene> copy_; // the scene with coarser levels, when the budget asks
    std::vector<int> levels_;     // per volume
    double pyramid_ms_ = 0.0;
    std::uint64_t pyramid_bytes_ = 0; // host bytes of the levels built
};

} // namespace volfuse::render
