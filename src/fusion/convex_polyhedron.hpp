// A convex polyhedron in world space (double precision) held as its list of planar
// polygon faces. Each face remembers where it came from (original boundary k of its
// object, or a cut made by the BSP) and whether it is still "open" (an original
// boundary of a volume fragment that does not yet lie on a plane bounding its BSP
// cell, thesis 002 §2.3.1). The polyhedron owns its vertices (each face keeps its own
// copy, counter-clockwise seen from outside); faces with fewer than 3 vertices never
// occur.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "fusion/plane.hpp"

namespace volfuse::fusion {

// Boundary index of a face made by a cutting plane rather than taken from the object.
inline constexpr int kCutFace = -1;

struct Face {
    std::vector<glm::dvec3> vertices; // world space, CCW seen from outside, >= 3
    Plane plane;                      // outward normal; all vertices on it
    int boundary = kCutFace;          // original face index k of the object, or kCutFace
    bool open = false;                // original boundary not yet on a cell plane
};

struct Bounds3 {
    glm::dvec3 lo{0.0};
    glm::dvec3 hi{0.0};
};

class ConvexPolyhedron {
public:
    ConvexPolyhedron() = default;
    explicit ConvexPolyhedron(std::vector<Face> faces) : faces_(std::move(faces)) {}

    // The box of a volume: index space [-0.5, dims - 0.5] mapped by `world_from_index`
    // (DESIGN.md §1). Faces 0..5 are -i, +i, -j, +j, -k, +k, all open. The matrix must
    // be affine and invertible (a mirroring one is fine); dims >= 1.
    static ConvexPolyhedron from_box(const glm::dmat4& world_from_index, const glm::ivec3& dims);

    // The axis-aligned box [lo, hi] with faces -x, +x, -y, +y, -z, +z (boundaries 0..5, open).
    static ConvexPolyhedron from_bounds(const Bounds3& bounds);

    // The part of `bounds` behind every plane in `halfspaces` (each keeps the side its
    // normal points away from). Face boundary indices: the clip planes are 6 + their
    // index, the box faces 0..5. May be empty().
    static ConvexPolyhedron from_halfspaces(const Bounds3& bounds,
                                            const std::vector<Plane>& halfspaces);

    const std::vector<Face>& faces() const { return faces_; }
    std::vector<Face>& faces() { return faces_; }
    bool empty() const { return faces_.empty(); }

    double volume() const;       // world units cubed, >= 0
    glm::dvec3 centroid() const; // mean of the face vertices (inside for convex shapes)
    Bounds3 bounds() const;      // axis-aligned bounds of the vertices; empty() -> zero box
    bool has_open_face() const;

    // True when `p` is behind every face plane by more than -tolerance (tolerance in world
    // units; a positive tolerance accepts points slightly outside).
    bool contains(const glm::dvec3& p, double tolerance = 0.0) const;

    // Signed distances of all vertices from `plane`: the smallest and the largest.
    void distance_range(const Plane& plane, double& lo, double& hi) const;

private:
    std::vector<Face> faces_;
};

// The outward plane of a planar CCW polygon (Newell's normal); polygon area must be > 0.
Plane polygon_plane(const std::vector<glm::dvec3>& vertices);

} // namespace volfuse::fusion
