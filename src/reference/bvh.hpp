// A bounding volume hierarchy over triangles for the reference (DESIGN.md §1 "The
// reference": exact ray/triangle intersections with a BVH). It finds every crossing of a
// ray with its triangles, not only the nearest, because the reference composites every
// surface crossing in depth order; and it finds exactly the crossings that testing every
// triangle with crossing_t() finds, with the same t to the bit, so it changes no picture.
//
// Why the traversal is exact: when crossing_t() accepts a triangle at t, the point
// origin + t dir lies within 1.3e-7 * (|origin - a|_inf) of the triangle (rounding in
// Moller-Trumbore, bounded by the determinant test below; a is the first corner). The
// traversal grows every box by kBoxPad * (|origin|_inf + largest |coordinate| of the
// triangles), 75 times that bound, and its slab tests round only by relative amounts far
// below the padding, so it never leaves out a box that holds an accepted point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include <volfuse/camera.hpp>

namespace volfuse::reference {

// Relative determinant threshold of crossing_t(): |det| must exceed
// kMinRelativeDeterminant * |e1|_inf * |e2|_inf * |dir|_inf. For a triangle of corner angle
// alpha at a and a ray meeting its plane at angle theta, |det| is |e1||e2||dir| sin(alpha)
// sin(theta): the test rejects rays within about 1e-7 radians of the triangle's plane, and
// slivers, where Moller-Trumbore's rounding can accept rays that pass far from the triangle.
inline constexpr double kMinRelativeDeterminant = 1e-7;
// Box growth of the traversal, relative to |origin|_inf + the largest |coordinate|.
inline constexpr double kBoxPad = 1e-5;

// The reference's ray/triangle test: Moller-Trumbore in double precision, edges inclusive
// (0 <= u, 0 <= v, u + v <= 1), with e1 = b - a, e2 = c - a. Returns t when the ray crosses
// the triangle at a finite t > 0 (world units along ray.dir), otherwise nothing:
// degenerate triangles, triangles with non-finite corners, rays parallel (to within
// kMinRelativeDeterminant) to the plane. Never inlined, so every caller gets the same bits.
std::optional<double> crossing_t(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                 const glm::dvec3& c);

struct TriangleCrossing {
    double t = 0.0;
    std::uint32_t triangle = 0; // index into the corners the BVH was built from
};

// Binned-SAH BVH over triangles in world space, built once, then read-only (queries from
// several threads at once are fine). Leaves hold at most kMaxLeafTriangles triangles; the
// nodes lie in one array, depth first (a node's first child follows it).
class TriangleBvh {
public:
    static constexpr std::size_t kMaxLeafTriangles = 4;

    TriangleBvh() = default; // no triangles: every query finds nothing
    // corners: 3 per triangle (a, b, c as crossing_t() takes them), world space; copied.
    // Triangles crossing_t() can never accept (a non-finite corner or edge, or a zero edge
    // e1 or e2) are left out.
    explicit TriangleBvh(const std::vector<glm::dvec3>& corners);

    // Every triangle i with crossing_t(ray, corners[3i], corners[3i+1], corners[3i+2]),
    // with that t, sorted by t and then by i. `out` is cleared first.
    void intersect_all(const Ray& ray, std::vector<TriangleCrossing>& out) const;
    std::vector<TriangleCrossing> intersect_all(const Ray& ray) const;

    std::size_t triangle_count() const { return ids_.size(); } // those in the tree
    std::size_t node_count() const { return nodes_.size(); }
    std::size_t depth() const { return depth_; } // levels; 0 when empty
    std::size_t largest_leaf() const { return largest_leaf_; }

private:
    struct Node {
        glm::dvec3 lo{0.0}, hi{0.0}; // bounds of the node's triangles, unpadded
        std::uint32_t index = 0;     // leaf: first triangle in ids_; inner: second child
        std::uint32_t count = 0;     // leaf: triangles (>= 1); inner: 0
    };
    struct Build;

    std::vector<Node> nodes_;
    std::vector<glm::dvec3> corners_; // 3 per triangle, in leaf order
    std::vector<std::uint32_t> ids_;  // the caller's index of each leaf-order triangle
    double largest_coordinate_ = 0.0; // max |coordinate| over corners_
    std::size_t depth_ = 0;
    std::size_t largest_leaf_ = 0;
};

} // namespace volfuse::reference
