// Uploading volumes and transfer functions (see gpu_volume.hpp).
#include "gpu_volume.hpp"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>

namespace volfuse::render {
namespace {

// A 1D array texture, one layer of TransferFunction::kTableSize texels per volume.
gl::Texture upload_table_layers(const std::vector<glm::vec4>& texels, std::size_t layers) {
    const int width = TransferFunction::kTableSize;
    gl::Texture tex = gl::create_texture(GL_TEXTURE_1D_ARRAY);
    glTextureStorage2D(tex.id(), 1, GL_RGBA32F, width, GLsizei(layers));
    glTextureSubImage2D(tex.id(), 0, 0, 0, width, GLsizei(layers), GL_RGBA, GL_FLOAT,
                        texels.data());
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    return tex;
}

} // namespace

gl::Texture upload_transfer_functions(const std::vector<SceneVolume>& volumes) {
    std::vector<glm::vec4> texels;
    for (const SceneVolume& sv : volumes)
        for (const glm::dvec4& e : sv.tf.table())
            texels.emplace_back(e);
    return upload_table_layers(texels, volumes.size());
}

gl::Texture upload_step_transfer_functions(const Scene& scene) {
    std::vector<glm::vec4> texels;
    auto add = [&](const SceneVolume& sv, double length) {
        for (const glm::dvec4& e : sv.tf.table()) {
            const double alpha = 1.0 - std::exp(-e.a * length);
            texels.emplace_back(glm::dvec4(glm::dvec3(e) * alpha, alpha));
        }
    };
    for (const SceneVolume& sv : scene.volumes)
        add(sv, scene.render.step);
    std::size_t layers = scene.volumes.size();
    if (scene.volumes.size() == 1 && scene.render.oracle != OracleMode::None)
        for (int m = 2; m <= 1 << kOracleLmax; ++m, ++layers)
            add(scene.volumes[0], scene.render.step * m);
    return upload_table_layers(texels, layers);
}

ClipUniforms clip_uniforms(const std::vector<SceneVolume>& volumes) {
    ClipUniforms clips;
    for (std::size_t i = 0; i < volumes.size(); ++i)
        for (const ClipPlane& c : volumes[i].clip_planes) {
            clips.planes.emplace_back(glm::vec3(c.normal), float(-glm::dot(c.normal, c.point)));
            clips.volumes.push_back(GLint(i));
        }
    return clips;
}

void set_clip_uniforms(GLuint program, const ClipUniforms& clips) {
    if (clips.planes.empty())
        return;
    glProgramUniform4fv(program, glGetUniformLocation(program, "u_clip"),
                        GLsizei(clips.planes.size()), glm::value_ptr(clips.planes[0]));
    glProgramUniform1iv(program, glGetUniformLocation(program, "u_clip_volume"),
                        GLsizei(clips.volumes.size()), clips.volumes.data());
}

} // namespace volfuse::render
