// Loading the scene and applying the viewer's edits (scene_state.hpp).
#include "scene_state.hpp"

#include <algorithm>

#include <volfuse/scene_loader.hpp>

namespace volfuse::viewer {

SceneState SceneState::load(const std::string& path, int width, int height) {
    SceneState state;
    state.path_ = path;
    if (path == "demo") {
        Scene demo = demo_scene(); // its camera is given, so no framing depends on the size
        if (width > 0 && height > 0) {
            demo.width = width;
            demo.height = height;
        }
        state.loaded_ = std::make_shared<const Scene>(std::move(demo));
    } else {
        SceneOverrides overrides;
        overrides.width = width;
        overrides.height = height;
        state.loaded_ = std::make_shared<const Scene>(load_scene(path, {}, overrides));
    }
    for (const SceneVolume& v : state.loaded_->volumes) {
        VolumeEdit e;
        e.window_lo = v.window_lo;
        e.window_hi = v.window_hi;
        e.points = v.tf.points();
        e.opacity_unit = v.tf.opacity_unit();
        state.volumes.push_back(std::move(e));
    }
    for (const SceneMesh& m : state.loaded_->meshes) {
        MeshEdit e;
        e.opacity = m.opacity;
        e.color = m.color;
        state.meshes.push_back(e);
    }
    return state;
}

std::shared_ptr<const Scene> SceneState::edited() {
    if (edited_)
        return edited_;
    auto scene = std::make_shared<Scene>(*loaded_);
    scene->volumes.clear();
    scene->meshes.clear();
    for (std::size_t i = 0; i < volumes.size(); ++i) {
        const VolumeEdit& e = volumes[i];
        if (!e.visible)
            continue;
        SceneVolume v = loaded_->volumes[i];
        v.window_lo = e.window_lo;
        v.window_hi = std::max(e.window_hi, e.window_lo + 1e-6 * (1.0 + std::abs(e.window_lo)));
        std::vector<ControlPoint> points = e.points;
        for (ControlPoint& p : points)
            p.rgba.a = std::clamp(p.rgba.a * e.opacity, 0.0, 1.0);
        v.tf = TransferFunction(std::move(points), e.opacity_unit);
        scene->volumes.push_back(std::move(v));
    }
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const MeshEdit& e = meshes[i];
        if (!e.visible)
            continue;
        SceneMesh m = loaded_->meshes[i];
        m.opacity = e.opacity;
        m.color = e.color;
        scene->meshes.push_back(std::move(m));
    }
    edited_ = std::move(scene);
    return edited_;
}

std::vector<double> value_histogram(const Volume& volume, double lo, double hi, int bins) {
    std::vector<double> counts(std::size_t(std::max(bins, 1)), 0.0);
    const std::size_t n = volume.voxel_count();
    if (n == 0 || !(hi > lo))
        return counts;
    const std::size_t stride = std::max<std::size_t>(1, n / 2000000);
    const double scale = double(bins) / (hi - lo);
    for (std::size_t i = 0; i < n; i += stride) {
        const double v = volume.values[i];
        if (!(v >= lo && v <= hi))
            continue;
        const int b = std::min(bins - 1, int((v - lo) * scale));
        counts[std::size_t(b)] += 1.0;
    }
    return counts;
}

} // namespace volfuse::viewer
