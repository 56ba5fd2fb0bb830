// Bricks and levels under the GPU memory budget (see resident_scene.hpp).
#include "render/common/resident_scene.hpp"

#include <cassert>
#include <chrono>
#include <string>

#include <volfuse/error.hpp>
#include <volfuse/progress.hpp>

#include "gl/context.hpp"
#include "render/common/volume_atlas.hpp"
#include "sampling/levels.hpp"
#include "sampling/residency.hpp"

namespace volfuse::render {

namespace {

// Voxels past which building a level shows a progress bar (about a second of work).
constexpr std::size_t kProgressVoxels = std::size_t(1) << 26;

// The plan's inputs for one volume: its level-0 layout and, per level, the layout and bytes
// of a brick; which level-0 bricks are empty and their distance to the camera's eye.
sampling::ResidencyVolume residency_input(const SceneVolume& sv, const Scene& scene,
                                          VolumeLevels& levels, const char* who) {
    const BrickStorage st = VolumeAtlas::storage(sv, scene.render, true);
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
    sampling::ResidencyVolume in;
    levels.layout = st.layout;
    in.grid = st.layout.grid;
    // A volume of several bricks keeps them in slots of level 0's brick size, whatever their
    // level, so that it can follow the camera (VolumeAtlas::follow_camera): each brick costs a
    // slot. A volume of one brick is packed as it is.
    const glm::ivec3 s0 = st.layout.stored();
    levels.slot_bytes = st.layout.whole() ? 0 : std::int64_t(s0.x) * s0.y * s0.z * st.texel_bytes;
    for (const glm::ivec3& d : sampling::pyramid_dims(sv.volume->dims)) {
        const sampling::BrickLayout layout =
            sampling::make_brick_layout(d, st.layout.core.x, max_size);
        const glm::ivec3 s = layout.stored();
        levels.level_layouts.push_back(layout);
        in.level_grid.push_back(layout.grid);
        in.brick_bytes.push_back(levels.slot_bytes > 0
                                     ? levels.slot_bytes
                                     : std::int64_t(s.x) * s.y * s.z * st.texel_bytes);
    }
    const std::vector<glm::vec2> ranges =
        sampling::brick_value_ranges(*sv.volume, st.layout,
                                     sv.volume->voxel_count() > kProgressVoxels
                                         ? terminal_progress(std::string(who) + ": empty bricks")
                                         : Progress());
    const glm::dmat4 m = sv.world_from_index();
    for (std::int64_t b = 0; b < st.layout.brick_count(); ++b) {
        const glm::vec2 r = ranges[std::size_t(b)];
        in.empty.push_back(!sv.tf.any_extinction(sv.normalize(r.x), sv.normalize(r.y)));
        levels.brick_min.push_back(r.x);
        const glm::ivec3 p = st.layout.position(b);
        const glm::dvec3 centre =
            glm::min(glm::dvec3(p * st.layout.core) + 0.5 * glm::dvec3(st.layout.core),
                     glm::dvec3(sv.volume->dims)) -
            0.5;
        levels.centres.push_back(glm::dvec3(m * glm::dvec4(centre, 1.0)));
        in.priority.push_back(glm::length(levels.centres.back() - scene.camera.eye));
    }
    return in;
}

} // namespace

std::uint64_t gpu_memory_budget(const RenderSettings& settings) {
    if (settings.gpu_memory > 0)
        return settings.gpu_memory;
    const std::uint64_t device = gl::GlContext::instance().dedicated_memory();
    return device > 0 ? device / 4 * 3 : kDefaultGpuMemory;
}

ResidentScene::ResidentScene(const Scene& scene, const char* who) : scene_(&scene) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = scene.volumes.size();
    const std::uint64_t budget = gpu_memory_budget(scene.render);
    levels_.assign(n, 0);
    std::uint64_t whole = 0;
    for (const SceneVolume& sv : scene.volumes) {
        const BrickStorage st = VolumeAtlas::storage(sv, scene.render, false);
        const glm::ivec3 s = st.layout.stored();
        whole += std::uint64_t(st.layout.brick_count()) * std::uint64_t(s.x) * std::uint64_t(s.y) *
                 std::uint64_t(s.z) * std::uint64_t(st.texel_bytes);
    }
    if (whole <= budget)
        return;

    planned_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        inputs_.push_back(residency_input(scene.volumes[i], scene, planned_[i], who));
    const auto plan = sampling::plan_residency(inputs_, std::int64_t(budget));
    if (!plan)
        throw InputError(scene.source, "render.gpu_memory: the " + std::string(who) +
                                           " renderer cannot fit the scene's volumes in " +
                                           std::to_string(budget >> 20) +
                                           " MiB even at their coarsest levels; raise it");
    const std::int64_t spare = std::int64_t(budget) - plan->bytes;
    for (std::size_t i = 0; i < n; ++i) {
        VolumeLevels& v = planned_[i];
        apply(i, plan->level[i]);
        // The level layouts and the pyramid as far as the coarsest level drawn: following
        // the camera only ever refines (its budget is at least what this plan takes).
        int coarsest = 0;
        for (int l : v.brick_level)
            coarsest = std::max(coarsest, l);
        v.level_layouts.resize(std::size_t(coarsest) + 1);
        inputs_[i].level_grid.resize(v.level_layouts.size());
        inputs_[i].brick_bytes.resize(v.level_layouts.size());
        // Slots: the bricks drawn, and the volume's share of what the plan leaves.
        if (v.slot_bytes > 0) {
            std::int64_t drawn = 0;
            for (const auto& bricks : v.resident)
                drawn += std::int64_t(bricks.size());
            const double share =
                plan->bytes > 0 ? double(drawn * v.slot_bytes) / double(plan->bytes) : 0.0;
            v.slots = drawn + std::int64_t(double(spare) * share) / v.slot_bytes;
        }
        v.pyramid = {scene.volumes[i].volume};
        while (int(v.pyramid.size()) <= coarsest) {
            const Volume& last = *v.pyramid.back();
            const Progress progress = last.voxel_count() > kProgressVoxels
                                          ? terminal_progress(std::string(who) + ": level " +
                                                              std::to_string(v.pyramid.size()))
                                          : Progress();
            auto next = std::make_shared<Volume>(downsample(last, 2, progress));
            pyramid_bytes_ += next->values.bytes();
            v.pyramid.push_back(std::move(next));
        }
    }
    summarize();
    last_eye_ = scene.camera.eye; // what the priorities above were measured from
    pyramid_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void ResidentScene::apply(std::size_t i, std::vector<int> brick_level) {
    VolumeLevels& v = planned_[i];
    v.brick_level = std::move(brick_level);
    std::vector<std::vector<std::uint8_t>> drawn(v.level_layouts.size());
    for (std::size_t l = 0; l < drawn.size(); ++l)
        drawn[l].assign(std::size_t(v.level_layouts[l].brick_count()), 0);
    for (std::size_t b = 0; b < v.brick_level.size(); ++b) {
        const int l = v.brick_level[b];
        if (l == sampling::kEmptyBrick)
            continue;
        const sampling::BrickLayout& at = v.level_layouts[std::size_t(l)];
        drawn[std::size_t(l)][std::size_t(
            at.index(sampling::parent_brick(v.layout.position(std::int64_t(b)), l, at.grid)))] = 1;
    }
    v.resident.assign(drawn.size(), {});
    for (std::size_t l = 0; l < drawn.size(); ++l)
        for (std::size_t b = 0; b < drawn[l].size(); ++b)
            if (drawn[l][b])
                v.resident[l].push_back(std::int64_t(b));
}

void ResidentScene::summarize() {
    brick_levels_.clear();
    for (std::size_t i = 0; i < planned_.size(); ++i) {
        const VolumeLevels& v = planned_[i];
        int finest = -1, coarsest = -1;
        for (int l : v.brick_level)
            if (l != sampling::kEmptyBrick) {
                finest = finest < 0 ? l : std::min(finest, l);
                coarsest = std::max(coarsest, l);
            }
        levels_[i] = std::max(finest, 0);
        brick_levels_.resize(std::max(brick_levels_.size(), std::size_t(coarsest + 1)), 0);
        for (std::size_t l = 0; l < v.resident.size(); ++l)
            brick_levels_[l] += v.resident[l].size();
    }
}

bool ResidentScene::follow(const glm::dvec3& eye) {
    if (planned_.empty() || eye == last_eye_)
        return false; // the plan for this eye stands
    last_eye_ = eye;
    bool changed = false;
    for (std::size_t i = 0; i < planned_.size(); ++i) {
        VolumeLevels& v = planned_[i];
        if (v.slot_bytes == 0)
            continue;
        sampling::ResidencyVolume& in = inputs_[i];
        for (std::size_t b = 0; b < v.centres.size(); ++b)
            in.priority[b] = glm::length(v.centres[b] - eye);
        auto plan = sampling::plan_residency({in}, v.slots * v.slot_bytes);
        assert(plan && "ResidentScene::follow(): the volume's slots hold less than before");
        if (plan->level[0] == v.brick_level)
            continue;
        apply(i, std::move(plan->level[0]));
        changed = true;
    }
    if (changed)
        summarize();
    return changed;
}

} // namespace volfuse::render
