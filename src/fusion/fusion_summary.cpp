// The BSP statistics and render queue of a scene for users (see include/volfuse/fusion.hpp).
#include <volfuse/fusion.hpp>

#include "fusion/cell_sets.hpp"

namespace volfuse {

const char* bsp_scheme_name(BspScheme scheme) {
    return scheme == BspScheme::Fast ? "fast" : "minimum-complexity";
}

FusionSummary summarize_fusion(const Scene& scene, const Camera& camera, BspScheme scheme) {
    const fusion::SceneCells cells =
        fusion::build_scene_cells(scene, {fusion::plane_scheme(scheme)});
    fusion::CellSets sets = fusion::cell_sets(scene, cells);
    const fusion::BspStats& st = cells.tree.stats();
    FusionSummary out;
    out.scheme = scheme;
    out.nodes = st.nodes;
    out.leaves = st.leaves;
    out.fragments = st.fragments;
    out.polygons = st.polygons;
    out.build_ms = st.build_ms;
    for (const fusion::QueueEntry& e : fusion::camera_queue(cells, camera)) {
        const int c = cells.cell_of[std::size_t(e.node)];
        out.queue.push_back(
            {sets.set_of_cell[std::size_t(c)], e.hull->volume(), int(e.hull->faces().size())});
    }
    std::vector<bool> present(scene.volumes.size(), false);
    for (const FusionSet& s : sets.sets)
        for (int v : s.volume_indices)
            present[std::size_t(v)] = true;
    for (std::size_t v = 0; v < present.size(); ++v)
        if (!present[v])
            out.absent_volumes.push_back(int(v));
    out.sets = std::move(sets.sets);
    return out;
}

FusionSummary summarize_fusion(const Scene& scene, BspScheme scheme) {
    return summarize_fusion(scene, scene.camera, scheme);
}

} // namespace volfuse
