// The sampling-distance oracle of a scene volume (sampling/oracle.hpp) as a 3D texture of
// base steps per cell, for shaders/common/volumes.glsl's ORACLE march, and the map from the
// volume's coordinates in the shaders to its cells; or the depth oracle (render.oracle
// "depth"), which has no texture: the march computes its steps from the distance to the eye.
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
    gl::Texture texture;                 // R8UI, one texel a cell
    glm::vec3 scale{1.0f}, offset{0.0f}; // cell coordinates = volume coordinates * scale + offset
    sampling::OracleField field;
    double ms = 0.0; // the time computing the oracle took
    // The depth oracle: world position = world_from_coords * (volume coordinates, 1), and
    // the world corners of the volume's box, whose nearest and farthest depth the ramp spans.
    bool depth = false;
    int longest = 1; // 2^lmax base steps at the back
    glm::dmat4 world_from_coords{1.0};
    glm::dvec3 corners[8];

    bool active() const { return depth || texture; }
};

// The oracle of `volume` under `settings` (render.oracle: minimum, data or depth;
// render.step the base step; render.oracle_threshold) for classified opacity
// 1 - exp(-sigma step), with distances up to 2^lmax base steps, uploaded.
OracleTexture make_oracle_texture(const SceneVolume& volume, const VolumeBricks& bricks,
                                  const RenderSettings& settings, int lmax);

// "ORACLE 1" when `oracle` has a texture and the march `uses` it, "ORACLE 2" for the depth
// oracle, else "ORACLE 0" (volumes.glsl's switch).
std::string oracle_define(const OracleTexture& oracle, bool uses = true);
// Binds the texture to VF_UNIT_ORACLE and sets `program`'s u_oracle_scale and
// u_oracle_offset, or for the depth oracle u_oracle_depth for `camera`; nothing when
// `oracle` is not active.
void bind_oracle(GLuint program, const OracleTexture& oracle, const Camera& camera);

} // namespace volfuse::render
