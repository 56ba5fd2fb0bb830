// The exact Euclidean distance transform of a set of grid points (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas, one axis after another), with anisotropic
// spacing. Plain C++, for the adaptive sampling oracle (sampling/oracle.hpp).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace volfuse::sampling {

// Per point of a dims grid (x fastest), into `distance` (resized; a caller may reuse its
// storage between transforms), the distance from it to the nearest point with `feature`
// set, with points spacing[a] apart along axis a; +infinity everywhere when no point is a
// feature. Runs on every hardware thread.
void distance_transform(const std::vector<std::uint8_t>& feature, const glm::ivec3& dims,
                        const glm::dvec3& spacing, std::vector<float>& distance);

} // namespace volfuse::sampling
