// The oracle as a texture (see oracle_texture.hpp).
#include "render/common/oracle_texture.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "render/common/bindings.hpp"

namespace volfuse::render {

namespace {

// The depth oracle needs only where the volume's coordinates lie in the world.
OracleTexture depth_oracle(const SceneVolume& sv, const VolumeBricks& bricks, int lmax) {
    OracleTexture t;
    t.depth = true;
    t.longest = 1 << lmax;
    const glm::dmat4 index_from_coords = glm::translate(glm::dmat4(1.0), bricks.index_offset) *
                                         glm::scale(glm::dmat4(1.0), bricks.index_scale);
    t.world_from_coords = sv.world_from_index() * index_from_coords;
    const glm::dvec3 hi = glm::dvec3(sv.volume->dims) - 0.5;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 q(c & 1 ? hi.x : -0.5, c & 2 ? hi.y : -0.5, c & 4 ? hi.z : -0.5);
        t.corners[c] = glm::dvec3(sv.world_from_index() * glm::dvec4(q, 1.0));
    }
    return t;
}

// The field of the minimum or data oracle of `sv` (render.oracle) with steps up to 2^lmax,
// with the reach field when asked.
sampling::OracleField compute_field(const SceneVolume& sv, const RenderSettings& settings, int lmax,
                                    bool reach) {
    sampling::OracleOptions options;
    options.kind = settings.oracle == OracleMode::Minimum ? sampling::OracleKind::Minimum
                                                          : sampling::OracleKind::Data;
    options.lmax = lmax;
    options.base_step = settings.step;
    options.threshold = settings.oracle_threshold;
    options.reach = reach;
    const double step = settings.step;
    auto opacity = [&](double value) {
        return 1.0 - std::exp(-sv.tf.sample(sv.normalize(value)).w * step);
    };
    return sampling::compute_oracle(*sv.volume, sv.world_from_index(), opacity, options);
}

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

} // namespace

OracleTexture make_oracle_texture(const SceneVolume& sv, const VolumeBricks& bricks,
                                  const RenderSettings& settings, int lmax) {
    if (settings.oracle == OracleMode::Depth)
        return depth_oracle(sv, bricks, lmax);
    const auto start = std::chrono::steady_clock::now();
    OracleTexture t;
    t.field = compute_field(sv, settings, lmax, false);
    t.longest = 1 << lmax;
    const glm::ivec3 n = t.field.cells;
    t.texture = gl::create_texture(GL_TEXTURE_3D);
    glTextureStorage3D(t.texture.id(), 1, GL_R8UI, n.x, n.y, n.z);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(t.texture.id(), 0, 0, 0, 0, n.x, n.y, n.z, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                        t.field.steps.data());
    glTextureParameteri(t.texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    // Voxel q lies in cell floor((q + 0.5) / cell); q = coordinates * scale + offset.
    const double cell = double(t.field.cell);
    t.scale = glm::vec3(bricks.index_scale / cell);
    t.offset = glm::vec3((bricks.index_offset + 0.5) / cell);
    t.ms = ms_since(start);
    return t;
}

namespace {

// make_march_oracle's paired oracle of whole volume `index` of `atlas`.
OracleTexture make_paired_oracle_texture(const SceneVolume& sv, const VolumeAtlas& atlas,
                                         std::size_t index, const RenderSettings& settings,
                                         int lmax, const std::string& source) {
    assert(settings.oracle == OracleMode::Minimum || settings.oracle == OracleMode::Data);
    const auto start = std::chrono::steady_clock::now();
    OracleTexture t;
    t.field = compute_field(sv, settings, lmax, true);
    assert(t.field.cell == 1 && "make_paired_oracle_texture(): the paired texels are the voxels");
    t.longest = 1 << lmax;
    const float range = sampling::reach_limit(lmax);
    VolumeAtlas::Paired paired = atlas.paired(index, t.field.reach, range, source);
    t.texture = std::move(paired.texture);
    t.scale = paired.scale;
    t.offset = paired.offset;
    t.paired = true;
    // Beyond the interpolation's margin, 1/16 base step for the filter's rounding: 8-bit
    // weights (GPUs) move the point it interpolates at by at most 1/512 voxel an axis.
    t.reach = glm::vec2(
        range, float(sampling::reach_margin(1, sv.world_from_index(), settings.step) + 1.0 / 16.0));
    t.ms = ms_since(start);
    return t;
}

} // namespace

OracleTexture make_march_oracle(const Scene& scene, const VolumeAtlas& atlas, int lmax) {
    if (scene.render.oracle == OracleMode::None || scene.volumes.size() != 1)
        return {};
    // Paired only where the oracle's cells are the voxels anyway: for a larger volume the
    // paired texture would make the oracle 8x the work (Colin27's brain at 0.5 mm took 5.7 s
    // instead of 0.5) and, on llvmpipe, double the bytes of the fetches that already miss
    // the caches (68 against 53 ms there; bench/README.md, "Oracle").
    if (scene.render.oracle != OracleMode::Depth && !atlas.volumes()[0].paged &&
        sampling::default_oracle_cell(scene.volumes[0].volume->dims) == 1)
        return make_paired_oracle_texture(scene.volumes[0], atlas, 0, scene.render, lmax,
                                          scene.source);
    return make_oracle_texture(scene.volumes[0], atlas.volumes()[0], scene.render, lmax);
}

std::string oracle_define(const OracleTexture& oracle, bool uses) {
    return std::string("ORACLE ") + (!uses            ? "0"
                                     : oracle.depth   ? "2"
                                     : oracle.paired  ? "3"
                                     : oracle.texture ? "1"
                                                      : "0");
}

void bind_oracle(GLuint program, const OracleTexture& oracle, const Camera& camera) {
    if (oracle.depth) {
        // Depth along the view direction (the cut planes' normal, seed 001 §4.2.1), ramped
        // over the box from 0 at its nearest corner in front of the eye to 2^lmax at its
        // farthest: the march takes 1 + floor(ramp) base steps, clamped to [1, 2^lmax].
        const glm::dvec3 forward = camera_basis(camera).forward;
        double nearest = 1e300, farthest = -1e300;
        for (const glm::dvec3& c : oracle.corners) {
            const double d = glm::dot(c - camera.eye, forward);
            nearest = std::min(nearest, d);
            farthest = std::max(farthest, d);
        }
        nearest = std::max(nearest, 0.0);
        const double rate = double(oracle.longest) / std::max(farthest - nearest, 1e-12);
        // ramp(c) = rate * (dot(forward, W c + w) - dot(forward, eye) - nearest)
        const glm::dmat3 linear(oracle.world_from_coords);
        const glm::dvec3 axis = glm::transpose(linear) * forward * rate;
        const double offset =
            rate *
            (glm::dot(forward, glm::dvec3(oracle.world_from_coords[3]) - camera.eye) - nearest);
        const glm::vec4 ramp{glm::vec3(axis), float(offset)};
        glProgramUniform4fv(program, glGetUniformLocation(program, "u_oracle_depth"), 1, &ramp.x);
        glProgramUniform1i(program, glGetUniformLocation(program, "u_oracle_longest"),
                           oracle.longest);
        return;
    }
    if (!oracle.texture)
        return;
    glBindTextureUnit(VF_UNIT_ORACLE, oracle.texture.id());
    glProgramUniform3fv(program, glGetUniformLocation(program, "u_oracle_scale"), 1,
                        &oracle.scale.x);
    glProgramUniform3fv(program, glGetUniformLocation(program, "u_oracle_offset"), 1,
                        &oracle.offset.x);
    if (oracle.paired) {
        glProgramUniform2fv(program, glGetUniformLocation(program, "u_oracle_reach"), 1,
                            &oracle.reach.x);
        glProgramUniform1i(program, glGetUniformLocation(program, "u_oracle_longest"),
                           oracle.longest);
    }
}

} // namespace volfuse::render
