// Procedural volumes and scenes for the reference tests: every volume is built here in
// code (dims, values, world_from_index, range), so each test's known answer can be derived
// from what it sees.
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <memory>

#include <volfuse/scene.hpp>
#include <volfuse/transfer_function.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::testing {

// A volume of `dims` voxels whose value at index (i, j, k) is value(i, j, k), placed by
// world_from_index; min/max set.
std::shared_ptr<const Volume> make_volume(const glm::ivec3& dims,
                                          const std::function<double(int, int, int)>& value,
                                          const glm::dmat4& world_from_index);

// One colour and one opacity (per opacity_unit) for every s.
TransferFunction constant_tf(const glm::dvec3& rgb, double alpha, double opacity_unit = 1.0);

// A scene volume with window [lo, hi] and the given TF (shading off).
SceneVolume scene_volume(std::shared_ptr<const Volume> volume, TransferFunction tf, double lo,
                         double hi);

// An orthographic camera at `eye` looking at `target` with up +y, `height` world units tall.
Camera ortho_camera(const glm::dvec3& eye, const glm::dvec3& target, double height);

// The scene frame every test uses: given size, opaque background `bg`, exact (no early
// termination), step 0.5.
Scene base_scene(int width, int height, const glm::dvec4& bg);

} // namespace volfuse::testing
