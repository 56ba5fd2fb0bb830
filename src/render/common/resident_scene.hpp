// Which bricks of a scene's volumes a GL renderer keeps on the GPU, and from which level of
// their pyramids, under its GPU memory budget (RenderSettings::gpu_memory, DESIGN.md §1
// "Bricks and levels"). When every volume fits at full resolution nothing is planned: the
// atlas takes them as they are. Otherwise every volume is bricked (render.brick_size, or
// bricks of sampling::kDefaultBrickSize), bricks that no sample can see under the transfer
// function are left out, and sampling::plan_residency gives every other brick the finest
// level that fits, refining first the bricks nearest the camera, and again for each frame's
// camera (follow) within the volume's share of the budget. Level l is
// downsample(level l - 1, 2), a 2x2x2 box average in the voxels' own type, built once and
// only as far as the plan asks; the levels drawn, the time the plan and the levels took
// and their host memory are reported in the frame statistics.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <volfuse/scene.hpp>

#include "sampling/brick_layout.hpp"
#include "sampling/residency.hpp"

namespace volfuse::render {

// The budget for `settings`: gpu_memory when set, else three quarters of the device's
// dedicated memory where the driver reports it, else kDefaultGpuMemory.
std::uint64_t gpu_memory_budget(const RenderSettings& settings);

// A planned volume: its pyramid and, per level-0 brick, the level drawn.
struct VolumeLevels {
    sampling::BrickLayout layout;                       // level 0's bricks
    std::vector<std::shared_ptr<const Volume>> pyramid; // levels 0 .. the coarsest drawn
    std::vector<sampling::BrickLayout> level_layouts;   // per level in `pyramid`
    std::vector<int> brick_level; // per level-0 brick: its level, or sampling::kEmptyBrick
    std::vector<float> brick_min; // per level-0 brick: its smallest value (an empty one's)
    std::vector<std::vector<std::int64_t>> resident; // per level: its bricks drawn from
    std::vector<glm::dvec3> centres;                 // per level-0 brick: its centre in the world
    // A volume of several bricks: GPU bytes of a slot (level 0's brick) and the slots it
    // has, which hold its bricks at any level; 0 for a volume of one brick, packed as it is.
    std::int64_t slot_bytes = 0;
    std::int64_t slots = 0;
};

class ResidentScene {
public:
    ResidentScene() = default;
    // Throws InputError naming the scene and `who` (the renderer) when even the coarsest
    // levels do not fit the budget.
    ResidentScene(const Scene& scene, const char* who);

    // What the renderer draws; valid while the scene given lives (DESIGN: renderers keep
    // the scene alive).
    const Scene& scene() const { return *scene_; }
    // Per volume: its plan, or null when it is drawn whole at full resolution.
    const VolumeLevels* levels_of(std::size_t volume) const {
        return planned_.empty() ? nullptr : &planned_[volume];
    }
    // Plans the bricks of every volume of several bricks again, nearest `eye` first, each
    // within its slots; true when any brick changed level (VolumeAtlas::follow_camera then
    // uploads what is missing).
    bool follow(const glm::dvec3& eye);

    const std::vector<int>& levels() const { return levels_; } // per volume, its finest drawn
    // Resident bricks per level (index), over all planned volumes; empty when none is.
    const std::vector<std::uint64_t>& brick_levels() const { return brick_levels_; }
    double pyramid_ms() const { return pyramid_ms_; } // the budget's work in set_scene
    std::uint64_t pyramid_bytes() const { return pyramid_bytes_; }

private:
    void apply(std::size_t volume, std::vector<int> brick_level); // and its resident lists
    void summarize();                                             // levels_, brick_levels_

    const Scene* scene_ = nullptr;
    std::vector<VolumeLevels> planned_; // per volume, when the budget asks for a plan
    std::vector<sampling::ResidencyVolume> inputs_;
    glm::dvec3 last_eye_{0.0}; // the eye the plan was last made for
    std::vector<int> levels_;
    std::vector<std::uint64_t> brick_levels_;
    double pyramid_ms_ = 0.0;
    std::uint64_t pyramid_bytes_ = 0; // host bytes of the levels built
};

} // namespace volfuse::render
