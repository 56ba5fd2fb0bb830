// Uploading volumes and transfer functions (see gpu_volume.hpp).
#include "gpu_volume.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>

#include "gl/context.hpp"

namespace volfuse::render {
namespace {

bool all_integers(const Volume& v) {
    for (float x : v.values)
        if (x != std::floor(x))
            return false;
    return true;
}

} // namespace

GpuVolume upload_volume(const Volume& v) {
    GpuVolume gpu;
    gpu.dims = v.dims;
    gpu.texture = gl::create_texture(GL_TEXTURE_3D);
    const GLuint tex = gpu.texture.id();
    const double range = double(v.max_value) - double(v.min_value);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (v.source_type == VoxelType::U8 && v.min_value >= 0.0f && v.max_value <= 255.0f &&
        all_integers(v) && !gl::GlContext::instance().llvmpipe()) {
        std::vector<std::uint8_t> texels(v.values.size());
        for (std::size_t i = 0; i < texels.size(); ++i)
            texels[i] = std::uint8_t(v.values[i]);
        glTextureStorage3D(tex, 1, GL_R8, v.dims.x, v.dims.y, v.dims.z);
        glTextureSubImage3D(tex, 0, 0, 0, 0, v.dims.x, v.dims.y, v.dims.z, GL_RED, GL_UNSIGNED_BYTE,
                            texels.data());
        gpu.scale = 255.0;
    } else if (range <= 65535.0 && all_integers(v)) {
        std::vector<std::uint16_t> texels(v.values.size());
        for (std::size_t i = 0; i < texels.size(); ++i)
            texels[i] = std::uint16_t(double(v.values[i]) - double(v.min_value));
        glTextureStorage3D(tex, 1, GL_R16, v.dims.x, v.dims.y, v.dims.z);
        glTextureSubImage3D(tex, 0, 0, 0, 0, v.dims.x, v.dims.y, v.dims.z, GL_RED,
                            GL_UNSIGNED_SHORT, texels.data());
        gpu.offset = v.min_value;
        gpu.scale = 65535.0;
    } else {
        glTextureStorage3D(tex, 1, GL_R32F, v.dims.x, v.dims.y, v.dims.z);
        glTextureSubImage3D(tex, 0, 0, 0, 0, v.dims.x, v.dims.y, v.dims.z, GL_RED, GL_FLOAT,
                            v.values.data());
    }
    glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(tex, wrap, GL_CLAMP_TO_EDGE);
    return gpu;
}

glm::vec2 value_map(const GpuVolume& gpu, const SceneVolume& sv) {
    // s = (offset + texel * scale - lo) / (hi - lo)
    const double width = sv.window_hi - sv.window_lo;
    return {float(gpu.scale / width), float((gpu.offset - sv.window_lo) / width)};
}

glm::dmat4 tex_from_world(const SceneVolume& sv) {
    const glm::dvec3 n(sv.volume->dims);
    glm::dmat4 tex_from_index(1.0);
    for (int a = 0; a < 3; ++a) {
        tex_from_index[a][a] = 1.0 / n[a];
        tex_from_index[3][a] = 0.5 / n[a];
    }
    return tex_from_index * glm::inverse(sv.world_from_index());
}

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

gl::Texture upload_step_transfer_functions(const std::vector<SceneVolume>& volumes, double step) {
    std::vector<glm::vec4> texels;
    for (const SceneVolume& sv : volumes)
        for (const glm::dvec4& e : sv.tf.table()) {
            const double alpha = 1.0 - std::exp(-e.a * step);
            texels.emplace_back(glm::dvec4(glm::dvec3(e) * alpha, alpha));
        }
    return upload_table_layers(texels, volumes.size());
}

void set_volume_uniforms(GLuint program, int slot, const SceneVolume& volume, const GpuVolume& gpu,
                         GLint unit) {
    char name[64];
    auto loc = [&](const char* array) {
        std::snprintf(name, sizeof(name), "%s[%d]", array, slot);
        return glGetUniformLocation(program, name);
    };
    if (unit >= 0)
        glProgramUniform1i(program, loc("u_volume"), unit);
    glProgramUniformMatrix4fv(program, loc("u_tex_from_world"), 1, GL_FALSE,
                              glm::value_ptr(glm::mat4(tex_from_world(volume))));
    glProgramUniform2fv(program, loc("u_value_map"), 1, glm::value_ptr(value_map(gpu, volume)));
    // g_index = (s(+1 voxel) - s(-1 voxel)) / 2 per index axis; the world gradient is the
    // inverse transpose of world_from_index's linear part applied to it.
    const glm::dmat3 linear(volume.world_from_index());
    glProgramUniformMatrix3fv(program, loc("u_normal_from_index"), 1, GL_FALSE,
                              glm::value_ptr(glm::mat3(glm::transpose(glm::inverse(linear)))));
    glProgramUniform3fv(program, loc("u_texel"), 1,
                        glm::value_ptr(glm::vec3(1.0f) / glm::vec3(volume.volume->dims)));
    glProgramUniform4f(program, loc("u_shading"), float(volume.shading.ambient),
                       float(volume.shading.diffuse), float(volume.shading.specular),
                       float(volume.shading.shininess));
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
