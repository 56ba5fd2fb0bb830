// Volumes and transfer functions on the GPU, shared by the GL renderers.
//
// A volume becomes a 3D texture (linear filtering, clamp to edge) holding a texel value
// from which the raw voxel value is `offset + texel * scale`: R8 for uint8 data, R16 for
// integer data spanning at most 65535 steps, R32F otherwise; so the texture is exact for
// integer data. On llvmpipe uint8 data goes to R16 too: its R8 trilinear path filters
// with 8-bit fixed-point weights and is slower than its 16-bit one (Colin27: raycast and
// A-buffer resolve 1.18x faster, and closer to the reference; docs/llvmpipe.md).
// The transfer functions of a scene form one RGBA32F 1D array texture, one
// layer per volume, of TransferFunction::kTableSize (r, g, b, sigma) entries (a 1D array
// filters 2 texels per lookup where a 2D texture would filter 4).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include <volfuse/scene.hpp>

#include "gl/objects.hpp"

namespace volfuse::render {

struct GpuVolume {
    gl::Texture texture;
    double offset = 0.0; // raw value = offset + texel * scale
    double scale = 1.0;
    glm::ivec3 dims{0};
};

GpuVolume upload_volume(const Volume& volume);

// (x, y) with s = clamp(texel * x + y, 0, 1) under the volume's window.
glm::vec2 value_map(const GpuVolume& gpu, const SceneVolume& volume);

// tex_from_world for a volume box: texture coordinate (i + 0.5) / n of world point.
glm::dmat4 tex_from_world(const SceneVolume& volume);

// Sets the per-volume uniform arrays the ray marchers share, element `slot`:
// u_tex_from_world, u_value_map, u_normal_from_index, u_texel, u_shading, and u_volume
// (the sampler's unit) when unit >= 0. Names a program does not use are skipped.
void set_volume_uniforms(GLuint program, int slot, const SceneVolume& volume, const GpuVolume& gpu,
                         GLint unit);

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
// (alpha_d r, alpha_d g, alpha_d b, alpha_d) with alpha_d = 1 - exp(-sigma step).
gl::Texture upload_step_transfer_functions(const std::vector<SceneVolume>& volumes, double step);

} // namespace volfuse::render
