// The sampling-distance oracle of a scene volume (sampling/oracle.hpp) as a 3D texture of
// base steps per cell, for shaders/common/volumes.glsl's ORACLE march, and the map from the
// volume's coordinates in the shaders to its cells; or the depth oracle (render.oracle
// "depth"), which has no texture: the march computes its steps from the distance to the eye.
//
// Paired (the raycaster's whole lone volume): the oracle's reach field beside the volume's
// own texels in one two-channel texture (VolumeAtlas::paired), so that one trilinear fetch
// gives a step's value and its length. On llvmpipe the cell texture's texelFetch cost 3.1 ns
// a sample against 5.0 for all the rest of it (Colin27, docs/llvmpipe.md).
#pragma once

#include <glm/glm.hpp>
#include <string>

#include <volfuse/camera.hpp>
#include <volfuse/scene.hpp>

#include "gl/objects.hpp"
#include "render/common/volume_atlas.hpp"
#include "sampling/oracle.hpp"

namespace volfuse::render {

struct OracleTexture {
    gl::Texture texture;                 // R8UI, one texel a cell; or paired, RG
    glm::vec3 scale{1.0f}, offset{0.0f}; // cell (or paired) coordinates = volume coordinates *
                                         // scale + offset
    bool paired = false;
    // Paired: steps = floor(green * reach.x - reach.y), clamped to [1, longest].
    glm::vec2 reach{0.0f};
    sampling::OracleField field;
    double ms = 0.0; // the time computing the oracle took
    // The depth oracle: world position = world_from_coords * (volume coordinates, 1), and
    // the world corners of the volume's box, whose nearest and farthest depth the ramp spans.
    bool depth = false;
    int longest = 1; // 2^lmax base steps (the depth oracle's at the back)
    glm::dmat4 world_from_coords{1.0};
    glm::dvec3 corners[8];

    bool active() const { return depth || texture; }
};

// The oracle of `volume` under `settings` (render.oracle: minimum, data or depth;
// render.step the base step; render.oracle_threshold) for classified opacity
// 1 - exp(-sigma step), with distances up to 2^lmax base steps, uploaded.
OracleTexture make_oracle_texture(const SceneVolume& volume, const VolumeBricks& bricks,
                                  const RenderSettings& settings, int lmax);

// The oracle of a raycaster's march of a scene's lone volume (volume 0 of `atlas`), as
// render.oracle asks: paired with its texels (VolumeAtlas::paired) when the volume is whole,
// at most 256 voxels an axis (the oracle's cells its voxels) and the oracle minimum or data,
// else the cell texture or the depth oracle; none when
// render.oracle is none or the scene has several volumes. Throws GpuMemoryError naming the
// scene when the paired texture does not fit.
OracleTexture make_march_oracle(const Scene& scene, const VolumeAtlas& atlas, int lmax);

// "ORACLE 1" when `oracle` has a cell texture and the march `uses` it, "ORACLE 3" for a
// paired one, "ORACLE 2" for the depth oracle, else "ORACLE 0" (volumes.glsl's switch).
std::string oracle_define(const OracleTexture& oracle, bool uses = true);
// Binds the texture to VF_UNIT_ORACLE and sets `program`'s u_oracle_scale and
// u_oracle_offset (paired: and u_oracle_reach, u_oracle_longest), or for the depth oracle
// u_oracle_depth for `camera`; nothing when `oracle` is not active.
void bind_oracle(GLuint program, const OracleTexture& oracle, const Camera& camera);

} // namespace volfuse::render
