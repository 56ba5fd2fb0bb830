// Single-pass raycaster (see raycast_renderer.hpp).
#include "raycast_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <string>

#include <volfuse/error.hpp>

#include "gl/context.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/timer.hpp"
#include "render/common/frame_target.hpp"
#include "render/common/gpu_volume.hpp"
#include "render/common/ray_bounds.hpp"

namespace volfuse::render {
namespace {

constexpr int kFirstVolumeUnit = 3; // units 0-2: the two TF tables and the ray bounds

// "name[i]" in a fixed buffer (string concatenation here trips GCC 12's -Wrestrict).
struct indexed {
    indexed(const char* name, int i) { std::snprintf(text, sizeof(text), "%s[%d]", name, i); }
    operator const char*() const { return text; }
    char text[64];
};

class RaycastRenderer final : public Renderer {
public:
    RaycastRenderer() = default;

    std::string_view name() const override { return "raycast"; }

    void set_scene(const Scene& scene) override {
        if (scene.volumes.empty())
            throw InputError(scene.source, "the scene has no volumes");
        if (int(scene.volumes.size()) > kMaxRaycastVolumes)
            throw InputError(scene.source, "the raycast renderer takes at most " +
                                               std::to_string(kMaxRaycastVolumes) +
                                               " volumes, the scene has " +
                                               std::to_string(scene.volumes.size()));
        if (!scene.meshes.empty())
            throw InputError(scene.source,
                             "meshes: the raycast renderer draws volumes only; use cell-raycast "
                             "(convex meshes) or the reference");
        scene_ = &scene;
        volumes_.clear();
        for (const SceneVolume& sv : scene.volumes)
            volumes_.push_back(upload_volume(*sv.volume));
        tf_ = upload_transfer_functions(scene.volumes);
        tf_step_ = upload_step_transfer_functions(scene.volumes, scene.render.step);
        bounds_ = RayBounds(scene, "raycast");
        color_ = FrameTarget(scene.width, scene.height, GL_RGBA32F, "raycast");
        stats_ = gl::create_buffer();
        glNamedBufferStorage(stats_.id(), 2 * sizeof(GLuint), nullptr,
                             GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
        empty_vao_ = gl::create_vertex_array();
    }

    Frame render(const Camera& camera) override;

private:
    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    const Scene* scene_ = nullptr;
    std::vector<GpuVolume> volumes_;
    gl::Texture tf_, tf_step_;
    RayBounds bounds_;
    FrameTarget color_;
    gl::Buffer stats_;
    gl::VertexArray empty_vao_;
    gl::ProgramCache programs_;
    gl::GpuTimer timer_;
};

Frame RaycastRenderer::render(const Camera& camera) {
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = *scene_;
    const int n = int(scene.volumes.size());
    const bool perspective = camera.projection == Projection::Perspective;
    programs_.reset_counters();
    const int width = scene.width, height = scene.height;
    glViewport(0, 0, width, height);
    const GLuint zero[2] = {0, 0};
    glNamedBufferSubData(stats_.id(), 0, sizeof(zero), zero);

    timer_.begin();
    bounds_.draw(camera, programs_);

    unsigned shaded_mask = 0;
    std::vector<glm::vec4> clips;
    std::vector<GLint> clip_volumes;
    for (int i = 0; i < n; ++i) {
        const SceneVolume& sv = scene.volumes[std::size_t(i)];
        if (sv.shading.enabled)
            shaded_mask |= 1u << i;
        for (const ClipPlane& c : sv.clip_planes) {
            clips.emplace_back(glm::vec3(c.normal), float(-glm::dot(c.normal, c.point)));
            clip_volumes.push_back(i);
        }
    }
    const GLuint program = programs_.get(
        {"common/fullscreen.vert",
         "raycast/raycast.frag",
         {"NUM_VOLUMES " + std::to_string(n), "SHADED_MASK " + std::to_string(shaded_mask) + "u",
          std::string("PERSPECTIVE ") + (perspective ? "1" : "0"),
          std::string("EARLY_TERMINATION ") + (scene.render.early_termination ? "1" : "0"),
          "TF_SIZE " + std::to_string(TransferFunction::kTableSize),
          "NUM_CLIPS " + std::to_string(clips.size())}});
    programs_.use(program);
    glBindFramebuffer(GL_FRAMEBUFFER, color_.fbo());
    auto loc = [&](const char* uniform) { return glGetUniformLocation(program, uniform); };
    if (!clips.empty()) {
        glUniform4fv(loc("u_clip"), GLsizei(clips.size()), glm::value_ptr(clips[0]));
        glUniform1iv(loc("u_clip_volume"), GLsizei(clips.size()), clip_volumes.data());
    }
    const CameraBasis basis = camera_basis(camera);
    const double aspect = double(width) / double(height);
    const double half =
        perspective ? std::tan(glm::radians(camera.fov_y_deg) * 0.5) : camera.height * 0.5;
    glUniform2f(loc("u_image_size"), float(width), float(height));
    glUniform3fv(loc("u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye)));
    glUniform3fv(loc("u_right"), 1, glm::value_ptr(glm::vec3(basis.right * half * aspect)));
    glUniform3fv(loc("u_up"), 1, glm::value_ptr(glm::vec3(basis.up * half)));
    glUniform3fv(loc("u_forward"), 1, glm::value_ptr(glm::vec3(basis.forward)));
    glUniform1f(loc("u_step"), float(scene.render.step));
    glUniform1i(loc("u_trim_start"), bounds_.trim_start(camera) ? 1 : 0);
    glBindTextureUnit(0, tf_.id());
    glBindTextureUnit(1, tf_step_.id());
    glBindTextureUnit(2, bounds_.texture());
    for (int i = 0; i < n; ++i) {
        const SceneVolume& sv = scene.volumes[std::size_t(i)];
        const GpuVolume& gv = volumes_[std::size_t(i)];
        glBindTextureUnit(GLuint(kFirstVolumeUnit + i), gv.texture.id());
        glUniform1i(loc(indexed("u_volume", i)), kFirstVolumeUnit + i);
        glUniformMatrix4fv(loc(indexed("u_tex_from_world", i)), 1, GL_FALSE,
                           glm::value_ptr(glm::mat4(tex_from_world(sv))));
        glUniform2fv(loc(indexed("u_value_map", i)), 1, glm::value_ptr(value_map(gv, sv)));
        // g_index = (s(+1 voxel) - s(-1 voxel)) / 2 per index axis; world gradient is the
        // inverse transpose of world_from_index's linear part applied to it.
        const glm::dmat3 linear(sv.world_from_index());
        glUniformMatrix3fv(loc(indexed("u_normal_from_index", i)), 1, GL_FALSE,
                           glm::value_ptr(glm::mat3(glm::transpose(glm::inverse(linear)))));
        glUniform3fv(loc(indexed("u_texel", i)), 1,
                     glm::value_ptr(glm::vec3(1.0f) / glm::vec3(sv.volume->dims)));
        glUniform4f(loc(indexed("u_shading", i)), float(sv.shading.ambient),
                    float(sv.shading.diffuse), float(sv.shading.specular),
                    float(sv.shading.shininess));
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, stats_.id());
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    timer_.end();

    Frame frame;
    frame.image = color_.read_image(scene.background);
    GLuint counters[2] = {0, 0};
    glGetNamedBufferSubData(stats_.id(), 0, sizeof(counters), counters);
    frame.stats.samples = counters[0];
    frame.stats.rays = counters[1];
    frame.stats.gpu_ms = timer_.elapsed_ms();
    frame.stats.programs_compiled = programs_.compiled();
    frame.stats.program_switches = programs_.switches();
    frame.stats.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (GLenum err = glGetError(); err != GL_NO_ERROR)
        throw GlError("raycast: OpenGL error " + std::to_string(err) + " during the frame");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_raycast_renderer() {
    return std::make_unique<RaycastRenderer>();
}

} // namespace volfuse::render
