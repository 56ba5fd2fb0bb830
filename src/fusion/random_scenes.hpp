// Deterministic random scenes of volume boxes for the BSP tests and benchmarks: rotated boxes of
// random size, with the awkward cases mixed in on purpose (identical boxes, boxes
// sharing a face plane, faces within the on-plane threshold, nested boxes).
#pragma once

#include <glm/glm.hpp>
#include <random>
#include <vector>

#include "fusion/convex_polyhedron.hpp"

namespace volfuse::fusion {

struct BoxDesc {
    glm::dmat4 world_from_index{1.0};
    glm::ivec3 dims{1};
};

enum class Density {
    dense,   // centres in [-0.5, 0.5]^3, sizes up to ~2: almost all boxes overlap
    sparse,  // centres in [-4, 4]^3: few overlaps
    enclosed // box 0 is the axis-aligned cube [-6.5, 6.5]^3, the others are placed as
             // in `sparse` and lie inside it (unless special cases move them out):
             // thesis 002 Figure 4.1(c)
};

// `count` boxes; with `special_cases` some boxes copy, abut, nudge (by `nudge` world
// units, meant to be inside the on-plane threshold) or nest inside an earlier one.
// The same `rng` state gives the same boxes.
std::vector<BoxDesc> random_boxes(std::mt19937_64& rng, int count, Density density,
                                  bool special_cases, double nudge = 2e-10);

std::vector<ConvexPolyhedron> shapes_of(const std::vector<BoxDesc>& boxes);

// 0, 1, ..., n - 1.
std::vector<int> iota_ids(std::size_t n);

} // namespace volfuse::fusion
