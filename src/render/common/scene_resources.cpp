// The resources GL renderers share (see scene_resources.hpp).
#include "render/common/scene_resources.hpp"

#include <chrono>
#include <stdexcept>

namespace volfuse {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

fusion::BspOptions bsp_options(const Scene& scene) {
    fusion::BspOptions o;
    o.scheme = scene.render.bsp == BspScheme::Fast ? fusion::PlaneScheme::fast
                                                   : fusion::PlaneScheme::minimum_complexity;
    return o;
}

// What the plan, the atlases and the cells read of a volume; the transfer function only
// decides which bricks a plan (`planned`, under a GPU budget) leaves out as empty.
std::string volume_mismatch(const SceneVolume& a, const SceneVolume& b, bool planned) {
    if (a.volume != b.volume)
        return "volume data";
    if (a.transform != b.transform)
        return "transform";
    if (a.window_lo != b.window_lo || a.window_hi != b.window_hi)
        return "window";
    if (planned && a.tf.table() != b.tf.table())
        return "transfer_function";
    if (!(a.shading == b.shading))
        return "shading";
    if (a.clip_planes != b.clip_planes)
        return "clip_planes";
    return {};
}

} // namespace

SceneResources::SceneResources(const Scene& scene, const char* who)
    : scene_(scene), resident_(scene_, who), atlas_() {
    const auto start = std::chrono::steady_clock::now();
    atlas_ = render::VolumeAtlas(scene_, resident_, who);
    setup_ms_ = resident_.pyramid_ms() + ms_since(start);
}

std::string SceneResources::mismatch(const Scene& scene) const {
    const Scene& own = scene_;
    if (scene.volumes.size() != own.volumes.size())
        return "volumes: their number";
    for (std::size_t i = 0; i < own.volumes.size(); ++i)
        if (std::string what = volume_mismatch(own.volumes[i], scene.volumes[i],
                                               resident_.levels_of(i) != nullptr);
            !what.empty())
            return "volumes[" + std::to_string(i) + "]: " + what;
    if (scene.meshes.size() != own.meshes.size())
        return "meshes: their number";
    for (std::size_t i = 0; i < own.meshes.size(); ++i)
        if (scene.meshes[i].mesh != own.meshes[i].mesh ||
            scene.meshes[i].transform != own.meshes[i].transform)
            return "meshes[" + std::to_string(i) + "]";
    const RenderSettings &a = own.render, &b = scene.render;
    if (a.brick_size != b.brick_size)
        return "render.brick_size";
    if (a.gradients != b.gradients)
        return "render.gradients";
    if (a.gpu_memory != b.gpu_memory)
        return "render.gpu_memory";
    if (a.early_termination != b.early_termination)
        return "render.early_termination";
    if (a.bsp != b.bsp)
        return "render.bsp";
    return {};
}

const fusion::SceneCells& SceneResources::cells() {
    if (!cells_) {
        const auto start = std::chrono::steady_clock::now();
        cells_ = fusion::build_scene_cells(scene_, bsp_options(scene_));
        setup_ms_ += ms_since(start);
    }
    return *cells_;
}

std::shared_ptr<const render::OccupancyBoundary>
SceneResources::occupancy_boundary(const Scene& scene, const char* who) {
    for (std::size_t i = 0; i < scene.volumes.size(); ++i)
        if (scene.volumes[i].tf.table() != scene_.volumes[i].tf.table())
            return std::make_shared<const render::OccupancyBoundary>(scene, who);
    if (!boundary_) {
        const auto start = std::chrono::steady_clock::now();
        boundary_ = std::make_shared<const render::OccupancyBoundary>(scene_, who);
        setup_ms_ += ms_since(start);
    }
    return boundary_;
}

std::string resources_mismatch(const SceneResources& resources, const Scene& scene) {
    return resources.mismatch(scene);
}

namespace render {

std::shared_ptr<SceneResources>
take_resources(const Scene& scene, std::shared_ptr<SceneResources> shared, const char* who) {
    if (!shared)
        return std::make_shared<SceneResources>(scene, who);
    if (const std::string what = shared->mismatch(scene); !what.empty())
        throw std::logic_error(std::string(who) +
                               ": the shared scene resources were made for a scene that differs "
                               "in " +
                               what);
    return shared;
}

} // namespace render
} // namespace volfuse
