// The oracle as a texture (see oracle_texture.hpp).
#include "render/common/oracle_texture.hpp"

#include <chrono>
#include <cmath>

#include "render/common/bindings.hpp"

namespace volfuse::render {

OracleTexture make_oracle_texture(const SceneVolume& sv, const VolumeBricks& bricks,
                                  const RenderSettings& settings, int lmax) {
    const auto start = std::chrono::steady_clock::now();
    sampling::OracleOptions options;
    options.kind = settings.oracle == OracleMode::Minimum ? sampling::OracleKind::Minimum
                                                          : sampling::OracleKind::Data;
    options.lmax = lmax;
    options.base_step = settings.step;
    options.threshold = settings.oracle_threshold;
    const double step = settings.step;
    auto opacity = [&](double value) {
        return 1.0 - std::exp(-sv.tf.sample(sv.normalize(value)).w * step);
    };
    OracleTexture t;
    t.field = sampling::compute_oracle(*sv.volume, sv.world_from_index(), opacity, options);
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
    t.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return t;
}

std::string oracle_define(const OracleTexture& oracle, bool uses) {
    return std::string("ORACLE ") + (uses && oracle.texture ? "1" : "0");
}

void bind_oracle(GLuint program, const OracleTexture& oracle) {
    if (!oracle.texture)
        return;
    glBindTextureUnit(VF_UNIT_ORACLE, oracle.texture.id());
    glProgramUniform3fv(program, glGetUniformLocation(program, "u_oracle_scale"), 1,
                        &oracle.scale.x);
    glProgramUniform3fv(program, glGetUniformLocation(program, "u_oracle_offset"), 1,
                        &oracle.offset.x);
}

} // namespace volfuse::render
