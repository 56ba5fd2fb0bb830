// The BSP fusion tree of thesis 002 (Algorithms 1-3): every object (volume box, convex
// mesh, clip region, brick) enters the root as a volume fragment whose original faces
// are open. A node that is not complete splits on the plane of an open face that
// separates two of its fragments; fragments are sorted to the children, or split when
// they span the plane, and faces that come to lie on the plane are closed. A node whose
// fragments all coincide (no open face separates any pair) is a complete leaf: its
// hull is the space shared by the set of objects present there. All geometry is world
// space, double precision.
#pragma once

#include <vector>

#include "fusion/convex_polyhedron.hpp"

namespace volfuse::fusion {

// A piece of object `object`'s convex shape inside one BSP cell.
struct Fragment {
    int object = 0;         // caller's id (index of the volume, mesh, ...)
    ConvexPolyhedron shape; // faces carry the open / closed flags
};

enum class PlaneScheme {
    fast,               // first open face (in fragment order) that separates two fragments
    minimum_complexity, // open face plane splitting the fewest fragments, then
                        // separating the most whole fragments from the face's owner
};

struct BspOptions {
    PlaneScheme scheme = PlaneScheme::fast;
    // On-plane threshold as a fraction of the largest extent of all objects' bounds;
    // the absolute threshold (world units) is BspTree::epsilon().
    double relative_epsilon = 1e-9;
};

struct BspStats {
    int nodes = 0;      // internal nodes + leaves
    int leaves = 0;     // complete cells holding at least one object (queue entries)
    long fragments = 0; // fragments summed over all nodes, root included
    long polygons = 0;  // faces of those fragments
    double build_ms = 0.0;
};

struct BspNode {
    Plane plane;               // internal nodes only
    int front = -1, back = -1; // child node indices; both -1 for a leaf
    std::vector<int> objects;  // leaves: sorted ids of the objects present
    ConvexPolyhedron hull;     // leaves: the shape all those objects share
    bool is_leaf() const { return front < 0; }
};

class BspTree {
public:
    // Builds the tree over `objects`: object i is the fragment {ids[i], shapes[i]}
    // with all its faces opened. Shapes must be non-empty convex polyhedra.
    static BspTree build(const std::vector<ConvexPolyhedron>& shapes, const std::vector<int>& ids,
                         const BspOptions& options = {});

    const std::vector<BspNode>& nodes() const { return nodes_; } // nodes()[0] is the root
    const BspStats& stats() const { return stats_; }
    double epsilon() const { return epsilon_; } // world units

    // The leaf whose cell holds `p` (p exactly on a plane goes to the back). -1 when empty.
    int locate(const glm::dvec3& p) const;

private:
    std::vector<BspNode> nodes_;
    BspStats stats_;
    double epsilon_ = 0.0;
};

} // namespace volfuse::fusion
