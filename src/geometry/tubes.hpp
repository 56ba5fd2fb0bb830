// Tubes around polylines (fibre tracts, streamlines, sticks): a closed tube per line,
// its rings oriented by parallel transport so that the tube neither twists about the
// line nor flips where the line runs straight or turns back on itself.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include <volfuse/mesh.hpp>

namespace volfuse::geometry {

// One frame of a line: its point, the unit tangent there and a unit normal at right
// angles to it (the binormal is cross(tangent, normal)). A tube's ring at the point
// lies in the plane of normal and binormal.
struct LineFrame {
    glm::dvec3 point{0.0};
    glm::dvec3 tangent{0.0, 0.0, 1.0};
    glm::dvec3 normal{1.0, 0.0, 0.0};
};

// The line's points without consecutive duplicates (a point closer than 1e-9 times the
// line's bounding-box diagonal to the last kept one is dropped), in order.
std::vector<glm::dvec3> distinct_points(const std::vector<glm::dvec3>& line);

// Frames at the distinct points of `line` (empty when fewer than 2). Tangents: the
// first and last segment's direction at the ends, the bisector of the two segments at
// inner points (where a line turns back by 180 degrees, the direction a quarter turn
// about the current normal). Normals: the first is a fixed choice at right angles to
// the first tangent; each next one is the previous rotated by the smallest rotation
// taking the previous tangent to the next (about the normal itself when they are
// opposite), so no frame twists about its tangent.
std::vector<LineFrame> transport_frames(const std::vector<glm::dvec3>& line);

// Appends a closed tube around `line` to `mesh`: a ring of `sides` vertices (a regular
// polygon inscribed in the circle of `radius`) at every distinct point, joined by
// quads, and a flat fan cap at both ends sharing the end rings, so that every edge is
// used by exactly two triangles, once each way. Triangles are counter-clockwise seen
// from outside; unit normals are appended too (radial on the rings, also at the cap
// rims; along the tangent at the cap centres), so `mesh.normals` must be as long as
// `mesh.positions` on entry (both empty will do). Rings keep the radius at bends (no
// mitring), so sharp bends pinch the tube, and a line turning back on itself gives a
// tube that overlaps itself. Returns false and leaves `mesh` as it was when the line
// has fewer than 2 distinct points. radius > 0, sides >= 3.
bool append_tube(TriangleMesh& mesh, const std::vector<glm::dvec3>& line, double radius, int sides);

// One closed tube per line (see append_tube()); lines with fewer than 2 distinct points
// are left out. Positions are in the lines' own space and units.
TriangleMesh make_tubes(const std::vector<std::vector<glm::dvec3>>& lines, double radius,
                        int sides);

} // namespace volfuse::geometry
