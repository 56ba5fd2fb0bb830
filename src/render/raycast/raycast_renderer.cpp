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
#include "render/common/gpu_volume.hpp"
#include "render/common/occupancy.hpp"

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
        std::vector<glm::vec3> triangles;
        union_ = Box3{glm::dvec3(std::numeric_limits<double>::infinity()),
                      glm::dvec3(-std::numeric_limits<double>::infinity())};
        for (const SceneVolume& sv : scene.volumes) {
            volumes_.push_back(upload_volume(*sv.volume));
            append_occupancy_boundary(sv, compute_occupancy(sv), triangles);
            const Box3 b = world_bounds(sv.world_from_index(), sv.volume->dims);
            union_.lo = glm::min(union_.lo, b.lo);
            union_.hi = glm::max(union_.hi, b.hi);
        }
        tf_ = upload_transfer_functions(scene.volumes);
        tf_step_ = upload_step_transfer_functions(scene.volumes, scene.render.step);
        bound_vertices_ = GLsizei(triangles.size());
        bound_vbo_ = gl::create_buffer();
        if (triangles.empty()) // GL buffers may not be empty; nothing is drawn from this one
            triangles.emplace_back(0.0f);
        glNamedBufferStorage(bound_vbo_.id(), GLsizeiptr(triangles.size() * sizeof(glm::vec3)),
                             triangles.data(), 0);
        bound_vao_ = gl::create_vertex_array();
        glVertexArrayVertexBuffer(bound_vao_.id(), 0, bound_vbo_.id(), 0, sizeof(glm::vec3));
        glEnableVertexArrayAttrib(bound_vao_.id(), 0);
        glVertexArrayAttribFormat(bound_vao_.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(bound_vao_.id(), 0, 0);
        stats_ = gl::create_buffer();
        glNamedBufferStorage(stats_.id(), 2 * sizeof(GLuint), nullptr,
                             GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
        empty_vao_ = gl::create_vertex_array();
        make_targets(scene.width, scene.height);
    }

    Frame render(const Camera& camera) override;

private:
    void make_targets(int width, int height);
    void draw_ray_bounds(const Camera& camera, bool perspective);
    bool eye_near_volumes(const Camera& camera, double near_plane) const;

    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    const Scene* scene_ = nullptr;
    std::vector<GpuVolume> volumes_;
    gl::Texture tf_, tf_step_;
    Box3 union_;
    gl::Buffer bound_vbo_;
    gl::VertexArray bound_vao_;
    GLsizei bound_vertices_ = 0;
    gl::Buffer stats_;
    gl::VertexArray empty_vao_;
    int width_ = 0, height_ = 0;
    gl::Texture color_, bounds_;
    gl::Framebuffer color_fbo_, bound_fbo_;
    gl::ProgramCache programs_;
    gl::GpuTimer timer_;
};

void RaycastRenderer::make_targets(int width, int height) {
    width_ = width;
    height_ = height;
    auto target = [&](GLenum format) {
        gl::Texture t = gl::create_texture(GL_TEXTURE_2D);
        glTextureStorage2D(t.id(), 1, format, width, height);
        glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        return t;
    };
    color_ = target(GL_RGBA32F);
    bounds_ = target(GL_RG32F);
    color_fbo_ = gl::create_framebuffer();
    glNamedFramebufferTexture(color_fbo_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
    bound_fbo_ = gl::create_framebuffer();
    glNamedFramebufferTexture(bound_fbo_.id(), GL_COLOR_ATTACHMENT0, bounds_.id(), 0);
    for (GLuint fbo : {color_fbo_.id(), bound_fbo_.id()})
        if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw GlError("raycast: render targets are incomplete (float colour buffers needed)");
}

bool RaycastRenderer::eye_near_volumes(const Camera& camera, double near_plane) const {
    // The trim by occupied faces needs every face in front of the near plane.
    if (camera.projection == Projection::Orthographic) {
        const glm::dvec3 f = camera_basis(camera).forward;
        for (int c = 0; c < 8; ++c) {
            glm::dvec3 p((c & 1) ? union_.hi.x : union_.lo.x, (c & 2) ? union_.hi.y : union_.lo.y,
                         (c & 4) ? union_.hi.z : union_.lo.z);
            if (glm::dot(p - camera.eye, f) < near_plane)
                return true;
        }
        return false;
    }
    return glm::all(glm::greaterThan(camera.eye, union_.lo - near_plane)) &&
           glm::all(glm::lessThan(camera.eye, union_.hi + near_plane));
}

void RaycastRenderer::draw_ray_bounds(const Camera& camera, bool perspective) {
    const double far_plane = 2.0 * glm::length(union_.hi - union_.lo) +
                             2.0 * glm::length(0.5 * (union_.hi + union_.lo) - camera.eye);
    const double near_plane = perspective ? far_plane * 1e-5 : 0.0;
    const glm::mat4 view_proj(projection_matrix(camera, width_, height_, near_plane, far_plane) *
                              view_matrix(camera));
    const GLuint program =
        programs_.get({"raycast/ray_bounds.vert",
                       "raycast/ray_bounds.frag",
                       {std::string("PERSPECTIVE ") + (perspective ? "1" : "0")}});
    programs_.use(program);
    glBindFramebuffer(GL_FRAMEBUFFER, bound_fbo_.id());
    const float far_t = std::numeric_limits<float>::max();
    const float clear[] = {far_t, far_t, 0, 0}; // no face: first t = +inf, last t = -inf
    glClearBufferfv(GL_COLOR, 0, clear);
    glEnable(GL_BLEND);
    glBlendEquation(GL_MIN);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view_proj"), 1, GL_FALSE,
                       glm::value_ptr(view_proj));
    glUniform3fv(glGetUniformLocation(program, "u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye)));
    glUniform3fv(glGetUniformLocation(program, "u_forward"), 1,
                 glm::value_ptr(glm::vec3(camera_basis(camera).forward)));
    glBindVertexArray(bound_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, bound_vertices_);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
}

Frame RaycastRenderer::render(const Camera& camera) {
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = *scene_;
    const int n = int(scene.volumes.size());
    const bool perspective = camera.projection == Projection::Perspective;
    programs_.reset_counters();
    glViewport(0, 0, width_, height_);
    const GLuint zero[2] = {0, 0};
    glNamedBufferSubData(stats_.id(), 0, sizeof(zero), zero);

    timer_.begin();
    draw_ray_bounds(camera, perspective);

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
    glBindFramebuffer(GL_FRAMEBUFFER, color_fbo_.id());
    auto loc = [&](const char* uniform) { return glGetUniformLocation(program, uniform); };
    if (!clips.empty()) {
        glUniform4fv(loc("u_clip"), GLsizei(clips.size()), glm::value_ptr(clips[0]));
        glUniform1iv(loc("u_clip_volume"), GLsizei(clips.size()), clip_volumes.data());
    }
    const CameraBasis basis = camera_basis(camera);
    const double aspect = double(width_) / double(height_);
    const double half =
        perspective ? std::tan(glm::radians(camera.fov_y_deg) * 0.5) : camera.height * 0.5;
    glUniform2f(loc("u_image_size"), float(width_), float(height_));
    glUniform3fv(loc("u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye)));
    glUniform3fv(loc("u_right"), 1, glm::value_ptr(glm::vec3(basis.right * half * aspect)));
    glUniform3fv(loc("u_up"), 1, glm::value_ptr(glm::vec3(basis.up * half)));
    glUniform3fv(loc("u_forward"), 1, glm::value_ptr(glm::vec3(basis.forward)));
    glUniform1f(loc("u_step"), float(scene.render.step));
    glUniform1i(loc("u_trim_start"), eye_near_volumes(camera, 1e-3) ? 0 : 1);
    glUniform4fv(loc("u_background"), 1, glm::value_ptr(glm::vec4(scene.background)));
    glBindTextureUnit(0, tf_.id());
    glBindTextureUnit(1, tf_step_.id());
    glBindTextureUnit(2, bounds_.id());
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
    frame.image = Image(width_, height_);
    std::vector<glm::vec4> rows(std::size_t(width_) * std::size_t(height_));
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rows.data());
    for (int y = 0; y < height_; ++y) // GL's row 0 is the bottom; Image's is the top
        std::copy_n(rows.begin() + std::ptrdiff_t(y) * width_, width_,
                    frame.image.pixels.begin() + std::ptrdiff_t(height_ - 1 - y) * width_);
    GLuint counters[2] = {0, 0};
    glGetNamedBufferSubData(stats_.id(), 0, sizeof(counters), counters);
    frame.stats.samples = counters[0];
    frame.stats.rays = counters[1];
    frame.stats.gpu_ms = timer_.elapsed_ms();
    frame.stats.programs_compiled = programs_.compiled();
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
