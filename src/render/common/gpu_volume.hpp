// Transfer functions and clip planes on the GPU, shared by the GL renderers (the volumes
// themselves: volume_atlas.hpp).
//
// The transfer functions of a scene form one RGBA32F 1D array texture, one
// layer per volume, of TransferFunction::kTableSize (r, g, b, sigma) entries (a 1D array
// filters 2 texels per lookup where a 2D texture would filter 4).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include <volfuse/scene.hpp>

#include "gl/objects.hpp"

namespace volfuse::render {

// Every volume's clip planes as the shaders take them: world planes (n, w), kept where
// dot(n, p) + w >= 0, and the index of the volume each clips.
struct ClipUniforms {
    std::vector<glm::vec4> planes;
    std::vector<GLint> volumes;
};
ClipUniforms clip_uniforms(const std::vector<SceneVolume>& volumes);
// Sets u_clip and u_clip_volume (nothing when there are none).
void set_clip_uniforms(GLuint program, const ClipUniforms& clips);

// One layer per scene volume, in scene order, of (r, g, b, sigma).
gl::Texture upload_transfer_functions(const std::vector<SceneVolume>& volumes);

// The same tables opacity-corrected for one step of `step` world units: premultiplied
// (alpha_d r, alpha_d g, alpha_d b, alpha_d) with alpha_d = 1 - exp(-sigma step). For a lone
// volume under render.oracle, after its layer those of m steps
// for m = 2 … 2^kOracleLmax (volumes.glsl's oracle_step_layer).
gl::Texture upload_step_transfer_functions(const Scene& scene);

} // namespace volfuse::render
