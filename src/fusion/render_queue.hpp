// The render queue of thesis 002 §3.2.1: the complete leaves of a BspTree in
// front-to-back order for one eye, read off the tree without sorting. Each entry
// holds the leaf's hull (world space) and the ids of the objects present there.
#pragma once

#include <vector>

#include "fusion/bsp.hpp"

namespace volfuse::fusion {

struct QueueEntry {
    const ConvexPolyhedron* hull = nullptr; // owned by the tree; valid while it lives
    const std::vector<int>* objects = nullptr;
    int node = -1; // index into BspTree::nodes()
};

// Front to back for a perspective eye at `eye` (world space).
std::vector<QueueEntry> render_queue_perspective(const BspTree& tree, const glm::dvec3& eye);

// Front to back for an orthographic view looking along `direction` (world space, from
// the eye into the scene; need not be unit).
std::vector<QueueEntry> render_queue_orthographic(const BspTree& tree, const glm::dvec3& direction);

} // namespace volfuse::fusion
