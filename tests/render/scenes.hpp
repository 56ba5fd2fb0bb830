// Small procedural scenes for renderer tests (128x128 images, volumes of a few dozen
// voxels a side, so the CPU reference renders each in a second or two).
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>
#include <volfuse/scene.hpp>

namespace volfuse::testing {

// Smooth blobs: a sum of Gaussians, values in [0, 1], deterministic for a seed.
std::shared_ptr<Volume> blob_volume(glm::ivec3 dims, glm::dvec3 spacing, unsigned seed);

// A scene volume centred on the world origin (its box centre at 0), rotated by `angle_deg`
// about `axis`, with a coloured transfer function that is transparent below s = 0.2.
SceneVolume centred_volume(std::shared_ptr<const Volume> volume, glm::dvec3 axis, double angle_deg,
                           glm::dvec3 colour, double opacity);

// A 128x128 scene looking at the origin from +z-ish, exact (no early termination), step 0.5.
Scene test_scene(std::vector<SceneVolume> volumes, Projection projection = Projection::Perspective);

// For the oracle, at 96x96 with bricks of `brick_size` (0: whole): a 48^3 ball of value 0.8
// (a constant opacity under centred_volume's transfer function) with a 3-voxel ramp to 0 at
// its surface, radius 18 voxels, seen from near.
Scene plateau_scene(int brick_size);

// For pre-integration, at 96x96 with bricks of `brick_size` (0: whole): 40^3 blobs under a
// transfer function with a thin opaque band (s in [0.45, 0.55], peak at 0.5), which a
// coarse step passes over between point samples.
Scene thin_band_scene(int brick_size);

// One frame of `scene` through its camera with a renderer made by name.
Frame render(const std::string& renderer, const Scene& scene);

// A mesh placed in world space with a colour and opacity (shading on).
SceneMesh placed_mesh(TriangleMesh mesh, const glm::dmat4& transform, glm::dvec3 colour,
                      double opacity);

// The thesis' three-skulls scene on real data: three rotated copies of the Colin27 head
// (`head`, the 1 mm file) at 2, 3 and 4 mm, an 80x80 image, step 1.
Scene three_skulls_scene(const Volume& head);

} // namespace volfuse::testing
