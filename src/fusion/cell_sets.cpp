// Object sets of cells and their palette (see cell_sets.hpp).
#include "fusion/cell_sets.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace volfuse::fusion {

namespace {

// Hue h in [0, 1), saturation and value in [0, 1] to linear rgb.
glm::vec3 hsv(double h, double s, double v) {
    const double h6 = 6.0 * (h - std::floor(h));
    const int sector = int(h6) % 6;
    const double f = h6 - std::floor(h6);
    const double p = v * (1.0 - s), q = v * (1.0 - s * f), t = v * (1.0 - s * (1.0 - f));
    switch (sector) {
    case 0:
        return glm::vec3(v, t, p);
    case 1:
        return glm::vec3(q, v, p);
    case 2:
        return glm::vec3(p, v, t);
    case 3:
        return glm::vec3(p, q, v);
    case 4:
        return glm::vec3(t, p, v);
    default:
        return glm::vec3(v, p, q);
    }
}

// The i-th colour: ten saturated colours far apart in hue and lightness (so translucent
// layers of them stay tellable), then hues a golden-ratio step apart, value alternating
// every 8 colours.
glm::vec3 palette(int i) {
    static const unsigned kFirst[] = {0x2f7de1, 0xf58a1f, 0x2fb84a, 0xe0263a, 0x9450d8,
                                      0x19c2d8, 0xf2d31c, 0xf06fb8, 0x8c5a2b, 0x8a8f99};
    constexpr int kCount = int(sizeof kFirst / sizeof kFirst[0]);
    if (i < kCount) {
        const unsigned c = kFirst[i];
        return glm::vec3(float((c >> 16) & 0xff), float((c >> 8) & 0xff), float(c & 0xff)) / 255.0f;
    }
    const double golden = 0.6180339887498949;
    const double value = ((i - kCount) / 8) % 2 == 0 ? 0.9 : 0.65;
    return hsv(0.6 + golden * double(i - kCount), 0.7, value);
}

} // namespace

CellSets cell_sets(const Scene& scene, const SceneCells& cells) {
    using Key = std::pair<std::vector<int>, std::vector<int>>; // volumes, meshes
    const auto before = [](const Key& a, const Key& b) {
        const std::size_t na = a.first.size() + a.second.size();
        const std::size_t nb = b.first.size() + b.second.size();
        return na != nb ? na < nb : a < b;
    };
    std::map<Key, int, decltype(before)> index(before);
    for (const Cell& c : cells.cells)
        index.emplace(Key{c.volumes, c.meshes}, 0);
    CellSets out;
    for (auto& [key, i] : index) {
        i = int(out.sets.size());
        FusionSet s;
        s.volume_indices = key.first;
        s.mesh_indices = key.second;
        for (int v : key.first)
            s.volumes.push_back(scene.volumes[std::size_t(v)].name);
        for (int m : key.second)
            s.meshes.push_back(scene.meshes[std::size_t(m)].name);
        s.color = palette(i);
        out.sets.push_back(std::move(s));
    }
    for (const Cell& c : cells.cells) {
        const int i = index.at(Key{c.volumes, c.meshes});
        out.set_of_cell.push_back(i);
        ++out.sets[std::size_t(i)].cells;
    }
    return out;
}

PlaneScheme plane_scheme(BspScheme scheme) {
    return scheme == BspScheme::Fast ? PlaneScheme::fast : PlaneScheme::minimum_complexity;
}

std::vector<QueueEntry> camera_queue(const SceneCells& cells, const Camera& camera) {
    if (camera.projection == Projection::Perspective)
        return render_queue_perspective(cells.tree, camera.eye);
    return render_queue_orthographic(cells.tree, camera_basis(camera).forward);
}

} // namespace volfuse::fusion
