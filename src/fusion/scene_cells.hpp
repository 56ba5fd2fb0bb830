// A scene's objects for the BSP fusion tree and the cells it makes (thesis 002 §2.3,
// §3.3.1-3.3.2): every volume enters as its box cut by its clip planes, every mesh as the
// convex polyhedron it bounds (Algorithm 6: a mesh is inserted "as any other volume").
// Object ids: volume i is i, mesh j is volume_count + j. A leaf's hull faces that lie on
// a mesh's surface are that mesh's polygons inside the cell; the cell renderers draw them
// where a ray enters or leaves the cell.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <volfuse/scene.hpp>

#include "fusion/bsp.hpp"

namespace volfuse::fusion {

// The box of volume `v` (world space) cut by its clip planes; the cap on clip plane c has
// boundary 6 + c. Empty when the clip planes remove all of it.
ConvexPolyhedron volume_shape(const SceneVolume& v);

// The solid a closed convex mesh bounds, as the intersection of its triangles' planes
// (coplanar triangles merge into one face; boundary k is the mesh's k-th distinct plane,
// k from 0). nullopt, with `why` set, when the mesh is not closed (every edge shared by
// exactly two triangles, once each way) or not convex (a vertex in front of a triangle's
// plane by more than 1e-7 of the mesh's size).
std::optional<ConvexPolyhedron> convex_mesh_shape(const SceneMesh& mesh, std::string& why);

struct Cell {
    int node = -1;            // the BSP leaf
    std::vector<int> volumes; // scene volume indices present, increasing
    std::vector<int> meshes;  // scene mesh indices whose solid holds the cell, increasing
    // Per hull face: the scene mesh whose surface the face lies on, or -1.
    std::vector<int> face_mesh;
};

struct SceneCells {
    BspTree tree;
    int volume_count = 0;
    std::vector<Cell> cells;  // one per non-empty leaf, in node order
    std::vector<int> cell_of; // node index -> index into cells, or -1
    // The planes of each scene mesh's solid (outward), for matching hull faces.
    std::vector<std::vector<Plane>> mesh_planes;

    const Cell& cell_at_node(int node) const {
        return cells[std::size_t(cell_of[std::size_t(node)])];
    }
};

// Builds the tree over the scene's volumes and meshes. Volumes wholly clipped away are
// left out. Throws InputError naming the scene and the mesh when a mesh is not a closed
// convex solid.
SceneCells build_scene_cells(const Scene& scene, const BspOptions& options = {});

} // namespace volfuse::fusion
