// Splitting a convex polyhedron by a plane, with an on-plane threshold (thesis 002
// §3.1.1-3.1.2): vertices within `epsilon` of the plane count as on it and belong to
// both sides. Each face is clipped Sutherland-Hodgman style and both halves kept; the
// cut is closed on each side by a polygon on the plane whose boundary is kCutFace and
// which is closed (it lies on a cell plane).
#pragma once

#include "fusion/convex_polyhedron.hpp"

namespace volfuse::fusion {

enum class Side { front, back, spanning };

// Where `shape` lies against `plane`: back when no vertex is more than epsilon in front
// (this includes a shape flat on the plane), front when none is more than epsilon
// behind, spanning otherwise. epsilon in world units, >= 0.
Side classify(const ConvexPolyhedron& shape, const Plane& plane, double epsilon);

struct SplitResult {
    ConvexPolyhedron front; // part with signed distance >= -epsilon; may be empty()
    ConvexPolyhedron back;  // part with signed distance <= +epsilon; may be empty()
};

// Splits `shape` by `plane`. A shape that does not span the plane is returned whole on
// its classify() side (the other side empty), faces and flags untouched. A spanning
// shape is cut: faces keep their boundary index and open flag; a face lying on the
// plane within epsilon is dropped (the cap replaces it, so it is never on both sides).
// Takes `shape` by value so that a caller done with it can move it in (no copy when
// it lands whole on one side).
SplitResult split(ConvexPolyhedron shape, const Plane& plane, double epsilon);

// True when every vertex of `face` is within epsilon of `plane`.
bool face_on_plane(const Face& face, const Plane& plane, double epsilon);

} // namespace volfuse::fusion
