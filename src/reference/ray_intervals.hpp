// Where a ray meets the volumes' boxes: exact ray/box intersection in each volume's
// index space, and the split of the ray into intervals between consecutive box
// entries and exits, each with the fixed set of volumes active in it (DESIGN.md §1).
//
// t is the ray parameter of camera_ray() (world distance from the ray's origin). The
// index-space ray keeps the same t: origin_index + t * dir_index, with dir_index the
// world direction mapped by index_from_world's linear part (not unit length).
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/scene.hpp>

namespace volfuse::reference {

struct BoxHit {
    double t_enter = 0.0; // >= 0: a ray starting inside the box enters at 0
    double t_exit = 0.0;  // > t_enter
};

// The part of the ray origin_index + t * dir_index, t >= 0, inside the box
// [-0.5, dims - 0.5] (slab method; an axis the ray runs parallel to either holds the whole
// ray or none of it). Empty when the ray misses, touches only an edge, or the box lies
// behind the origin.
std::optional<BoxHit> intersect_box(const glm::dvec3& origin_index, const glm::dvec3& dir_index,
                                    const glm::ivec3& dims);

// `hit` (world t of `ray`) cut to the part every clip plane keeps; empty when none is left.
std::optional<BoxHit> clip_hit(const BoxHit& hit, const Ray& ray,
                               const std::vector<ClipPlane>& planes);

struct RayInterval {
    double t0 = 0.0, t1 = 0.0;
    std::vector<int> volumes; // indices into the hits given, in increasing order; not empty
};

// Splits the ray at every entry and exit in `hits` (one per volume, empty where it
// misses). Returns the intervals in front-to-back order; stretches with no volume are
// left out.
std::vector<RayInterval> split_into_intervals(const std::vector<std::optional<BoxHit>>& hits);

} // namespace volfuse::reference
