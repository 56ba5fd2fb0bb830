// Building and checking `world_from_index` (DESIGN.md §1): index -> world, columns are the world
// step of one voxel along i, j, k and the last column is the world position of voxel (0, 0, 0).
// Medical files in LPS (MetaImage, DICOM, NRRD "left-posterior-superior") are turned into the
// RAS world by negating x and y.
#pragma once

#include <glm/glm.hpp>
#include <string>

namespace volfuse::io {

// The matrix with columns axis_i, axis_j, axis_k (world units per index step) and `origin`.
glm::dmat4 affine_from_axes(const glm::dvec3& axis_i, const glm::dvec3& axis_j,
                            const glm::dvec3& axis_k, const glm::dvec3& origin);

// diag(-1, -1, 1, 1) * m: a world_from_index into LPS becomes one into RAS.
glm::dmat4 lps_to_ras(const glm::dmat4& m);

// A unit vector completing two axes of a 2-D image (their normalised cross product), for the
// third axis of single-slice files that give only two.
glm::dvec3 completing_axis(const glm::dvec3& a, const glm::dvec3& b);

// Throws InputError(where, what + ...) unless every entry is finite, the last row is (0,0,0,1)
// and the 3x3 part is invertible (a volume must have a box with volume).
void check_world_from_index(const glm::dmat4& m, const std::string& where, const std::string& what);

} // namespace volfuse::io
