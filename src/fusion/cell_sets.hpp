// The distinct object sets of a scene's cells and the colour each gets, shared by the
// fusion summary and the cell image so both agree (see include/volfuse/fusion.hpp).
#pragma once

#include <vector>

#include <volfuse/fusion.hpp>

#include "fusion/render_queue.hpp"
#include "fusion/scene_cells.hpp"

namespace volfuse::fusion {

struct CellSets {
    std::vector<FusionSet> sets;  // ordered and coloured as FusionSummary::sets says
    std::vector<int> set_of_cell; // per SceneCells::cells: index into sets
};

CellSets cell_sets(const Scene& scene, const SceneCells& cells);

PlaneScheme plane_scheme(BspScheme scheme);

// The front-to-back queue of `cells` for `camera` (perspective eye or orthographic direction).
std::vector<QueueEntry> camera_queue(const SceneCells& cells, const Camera& camera);

} // namespace volfuse::fusion
