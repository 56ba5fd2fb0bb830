// Gradient shading, the one formula every renderer implements (the GLSL copy is
// shaders/common/shading.glsl; tests hold the two to each other).
//
// g = world-space gradient of s by central differences one voxel apart in index
// space, mapped by the inverse transpose of world_from_index's linear part.
// n = g / sqrt(|g|^2 + eps^2) with eps = kGradientEpsilon (1/world units): a
// continuous normal that fades to zero in flat regions. Headlight: light and
// view direction are both v (from the sample toward the eye; for orthographic,
// -forward). Two-sided Blinn-Phong:
//   rgb' = rgb * (ambient + diffuse * |n.v|) + specular * |n.v|^shininess
// clamped to [0, 1]; the TF's extinction is left alone.
#pragma once

#include <glm/glm.hpp>

#include <volfuse/scene.hpp>

namespace volfuse {

inline constexpr double kGradientEpsilon = 1e-3;

inline glm::dvec3 shade(const Shading& shading, const glm::dvec3& rgb, const glm::dvec3& gradient,
                        const glm::dvec3& view_dir) {
    glm::dvec3 n =
        gradient / std::sqrt(glm::dot(gradient, gradient) + kGradientEpsilon * kGradientEpsilon);
    double nv = std::abs(glm::dot(n, view_dir));
    glm::dvec3 lit = rgb * (shading.ambient + shading.diffuse * nv) +
                     glm::dvec3(shading.specular * std::pow(nv, shading.shininess));
    return glm::clamp(lit, glm::dvec3(0.0), glm::dvec3(1.0));
}

} // namespace volfuse
