// Pyramid levels under the GPU memory budget (see resident_scene.hpp).
#include "render/common/resident_scene.hpp"

#include <chrono>
#include <string>

#include <volfuse/error.hpp>

#include "gl/context.hpp"
#include "render/common/volume_atlas.hpp"
#include "sampling/levels.hpp"

namespace volfuse::render {

std::uint64_t gpu_memory_budget(const RenderSettings& settings) {
    if (settings.gpu_memory > 0)
        return settings.gpu_memory;
    const std::uint64_t device = gl::GlContext::instance().dedicated_memory();
    return device > 0 ? device / 4 * 3 : kDefaultGpuMemory;
}

ResidentScene::ResidentScene(const Scene& scene, const char* who) : scene_(&scene) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = scene.volumes.size();
    // pyramids[i][l]: level l of volume i, level 0 the scene's own.
    std::vector<std::vector<std::shared_ptr<const Volume>>> pyramids(n);
    std::vector<int> coarsest(n);
    for (std::size_t i = 0; i < n; ++i) {
        pyramids[i] = {scene.volumes[i].volume};
        const glm::ivec3 d = scene.volumes[i].volume->dims;
        coarsest[i] = sampling::coarsest_level(d.x, d.y, d.z);
    }
    auto bytes = [&](std::size_t i, int level) {
        auto& levels = pyramids[i];
        while (int(levels.size()) <= level) {
            auto next = std::make_shared<Volume>(downsample(*levels.back(), 2));
            pyramid_bytes_ += next->values.bytes();
            levels.push_back(std::move(next));
        }
        SceneVolume sv = scene.volumes[i];
        sv.volume = levels[std::size_t(level)];
        return VolumeAtlas::estimate_bytes(sv, scene.render);
    };
    const std::uint64_t budget = gpu_memory_budget(scene.render);
    const auto chosen = sampling::choose_levels(bytes, coarsest, std::int64_t(budget));
    if (!chosen)
        throw InputError(scene.source, "render.gpu_memory: the " + std::string(who) +
                                           " renderer cannot fit the scene's volumes in " +
                                           std::to_string(budget >> 20) +
                                           " MiB even at their coarsest levels; raise it");
    levels_ = *chosen;
    bool coarser = false;
    for (int l : levels_)
        coarser = coarser || l > 0;
    if (coarser) {
        copy_ = std::make_unique<Scene>(scene);
        for (std::size_t i = 0; i < n; ++i)
            copy_->volumes[i].volume = pyramids[i][std::size_t(levels_[i])];
    }
    pyramid_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace volfuse::render
