// The reference's integral along one ray (DESIGN.md §1, optical model and compositing),
// evaluated directly in double precision. This is the definition the GL renderers are
// tested against; the rules, in the order applied:
//
// 1. Intervals. The ray is split at every box entry and exit, each cut to the part the
//    volume's clip planes keep (ray_intervals.hpp), and at every mesh crossing
//    (surface_hits.hpp); in each interval [t0, t1] the set of active volumes is fixed. An
//    interval of length L is cut into n = ceil(L / max_step) equal sub-steps of length
//    h = L / n.
// 2. Samples. At each sub-step's midpoint t, every active volume i gives
//    s_i = normalize(sample_trilinear(index position)), (rgb_i, sigma_i) = tf_i.sample(s_i).
// 3. Shading (when the volume's shading is enabled): rgb_i = shade(shading, rgb_i, g_i, -dir)
//    with g_i the world gradient of s (world_gradient below) and -dir the unit vector toward
//    the eye (the headlight; for orthographic rays, -forward).
// 4. Mixing: S = sum sigma_i, E = sum sigma_i rgb_i; the sub-step's alpha is
//    a = 1 - exp(-S h) and its premultiplied colour (a / S) E (h E when S = 0).
// 5. Compositing front to back: C += (1 - A) c, A += (1 - A) a, for sub-steps and mesh
//    crossings alike in the order of t. With early termination the ray stops after the
//    first sub-step or crossing that leaves A >= kEarlyTerminationAlpha.
// The background is composited under by the caller.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/scene.hpp>

#include "reference/surface_hits.hpp"

namespace volfuse::reference {

// A scene volume with the matrices the integrator needs; refers to the scene's volume.
struct PreparedVolume {
    const SceneVolume* volume = nullptr; // not owned; never null once prepared
    glm::dmat4 index_from_world{1.0};
    // Maps d s / d index (per index unit) to the world gradient: the inverse transpose of
    // the linear 3x3 part of world_from_index.
    glm::dmat3 world_gradient_from_index{1.0};
};

// Requires an invertible world_from_index (the caller checks and reports the scene error).
PreparedVolume prepare_volume(const SceneVolume& volume);

// s at a point in index space: the value window applied to the trilinear value.
double sample_s(const SceneVolume& volume, const glm::dvec3& index_pos);

// World-space gradient of s at a point in index space, in 1 / world units: central
// differences exactly one voxel apart along each index axis, halved,
//   g_index[a] = (s(p + e_a) - s(p - e_a)) / 2      (e_a: unit step along index axis a)
// where s(q) = clamp((trilinear(q) - lo) / (hi - lo), 0, 1), trilinear clamped to the edge
// voxel (so off-box neighbours repeat the edge), then g = world_gradient_from_index * g_index.
glm::dvec3 world_gradient(const PreparedVolume& volume, const glm::dvec3& index_pos);

struct RaySettings {
    double max_step = 0.0; // world units, > 0
    bool early_termination = true;
};

struct RayResult {
    glm::dvec4 rgba{0.0};      // (C, A): premultiplied colour and opacity, before the background
    std::uint64_t samples = 0; // sub-steps times the volumes active in them
};

RayResult integrate_ray(const Ray& ray, const std::vector<PreparedVolume>& volumes,
                        const std::vector<PreparedMesh>& meshes, const RaySettings& settings);

} // namespace volfuse::reference
