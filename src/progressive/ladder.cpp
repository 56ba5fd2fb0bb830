// The quality ladder and the scenes of its rungs (include/volfuse/progressive.hpp).
#include <algorithm>
#include <cstdio>

#include <volfuse/progressive.hpp>

namespace volfuse {
namespace {

// Rungs coarser than this per volume axis (voxels) or image axis (pixels) show too little
// to be worth a frame.
constexpr int kMinVoxels = 16;
constexpr int kMinPixels = 16;

// The coarsest level at which every axis of every volume keeps kMinVoxels.
int deepest_level(const Scene& scene) {
    int deepest = 8;
    for (const SceneVolume& sv : scene.volumes) {
        const glm::ivec3 d = sv.volume->dims;
        int smallest = std::min({d.x, d.y, d.z}), level = 0;
        while (smallest / 2 >= kMinVoxels) {
            smallest /= 2;
            ++level;
        }
        deepest = std::min(deepest, level);
    }
    return scene.volumes.empty() ? 0 : deepest;
}

int largest_divisor(const Scene& scene) {
    int d = 1;
    while (std::min(scene.width, scene.height) / (2 * d) >= kMinPixels)
        d *= 2;
    return d;
}

} // namespace

const std::map<std::string, Spacing>& spacing_names() {
    static const std::map<std::string, Spacing> names{{"uniform", Spacing::Uniform},
                                                      {"near", Spacing::Near}};
    return names;
}

const char* spacing_name(Spacing spacing) {
    return spacing == Spacing::Near ? "near" : "uniform";
}

std::string rung_label(const Rung& rung) {
    char text[64];
    std::snprintf(text, sizeof(text), "L%d s%g%s /%d", rung.level, rung.step_scale,
                  rung.spacing == Spacing::Near ? " near" : "", rung.image_divisor);
    return text;
}

std::vector<Rung> default_ladder(const Scene& scene, Spacing spacing) {
    const int level = deepest_level(scene), divisor = largest_divisor(scene);
    std::vector<Rung> ladder;
    for (Rung r : {Rung{2, 4, 4}, Rung{1, 2, 4}, Rung{1, 2, 2}, Rung{0, 1, 2}, Rung{0, 1, 1}}) {
        r.level = std::min(r.level, level);
        r.image_divisor = std::min(r.image_divisor, divisor);
        if (scene.volumes.empty())
            r.step_scale = 1.0;
        else if (r != Rung{})
            r.spacing = spacing;
        if (ladder.empty() || !(ladder.back() == r))
            ladder.push_back(r);
    }
    return ladder;
}

Scene rung_scene(const Scene& scene, const Rung& rung,
                 const std::vector<std::shared_ptr<const Volume>>& coarse) {
    Scene s = scene;
    const auto scaled = [&](int size) {
        return std::max(1, (size + rung.image_divisor - 1) / rung.image_divisor);
    };
    s.width = scaled(scene.width);
    s.height = scaled(scene.height);
    s.render.step = scene.render.step * rung.step_scale;
    if (rung.level > 0)
        for (std::size_t i = 0; i < s.volumes.size(); ++i)
            s.volumes[i].volume = coarse.at(i);
    if (rung != Rung{})
        s.render.oracle = rung.spacing == Spacing::Near ? OracleMode::Depth : OracleMode::None;
    return s;
}

} // namespace volfuse
