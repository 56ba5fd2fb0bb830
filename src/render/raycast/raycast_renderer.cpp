// Single-pass raycaster (see raycast_renderer.hpp).
#include "raycast_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <set>
#include <string>

#include <volfuse/error.hpp>

#include "gl/context.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/timer.hpp"
#include "render/common/frame_stats.hpp"
#include "render/common/frame_target.hpp"
#include "render/common/gpu_volume.hpp"
#include "render/common/pixel_ray_uniforms.hpp"
#include "render/common/ray_bounds.hpp"
#include "render/common/stat_counters.hpp"

namespace volfuse::render {
namespace {

constexpr int kFirstVolumeUnit = 3; // units 0-2: the two TF tables and the ray bounds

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
        stats_ = StatCounters(2); // raycast.frag: samples, rays
        empty_vao_ = gl::create_vertex_array();
        clips_ = clip_uniforms(scene.volumes);
        configured_.clear();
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
    StatCounters stats_;
    gl::VertexArray empty_vao_;
    ClipUniforms clips_;
    std::set<GLuint> configured_; // programs holding this scene's volume and clip uniforms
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
    stats_.clear();

    timer_.begin();
    bounds_.draw(camera, programs_);

    unsigned shaded_mask = 0;
    for (int i = 0; i < n; ++i)
        if (scene.volumes[std::size_t(i)].shading.enabled)
            shaded_mask |= 1u << i;
    const GLuint program = programs_.get(
        {"common/fullscreen.vert",
         "raycast/raycast.frag",
         {"NUM_VOLUMES " + std::to_string(n), "SHADED_MASK " + std::to_string(shaded_mask) + "u",
          std::string("PERSPECTIVE ") + (perspective ? "1" : "0"),
          std::string("EARLY_TERMINATION ") + (scene.render.early_termination ? "1" : "0"),
          "TF_SIZE " + std::to_string(TransferFunction::kTableSize),
          "NUM_CLIPS " + std::to_string(clips_.planes.size())}});
    programs_.use(program);
    glBindFramebuffer(GL_FRAMEBUFFER, color_.fbo());
    auto loc = [&](const char* uniform) { return glGetUniformLocation(program, uniform); };
    if (configured_.insert(program).second) { // scene constants, once per program
        set_clip_uniforms(program, clips_);
        for (int i = 0; i < n; ++i)
            set_volume_uniforms(program, i, scene.volumes[std::size_t(i)], volumes_[std::size_t(i)],
                                kFirstVolumeUnit + i);
    }
    set_pixel_ray_uniforms(program, camera, width, height);
    glUniform1f(loc("u_step"), float(scene.render.step));
    glUniform1i(loc("u_trim_start"), bounds_.trim_start(camera) ? 1 : 0);
    glBindTextureUnit(0, tf_.id());
    glBindTextureUnit(1, tf_step_.id());
    glBindTextureUnit(2, bounds_.texture());
    for (int i = 0; i < n; ++i)
        glBindTextureUnit(GLuint(kFirstVolumeUnit + i), volumes_[std::size_t(i)].texture.id());
    stats_.bind();
    glBindVertexArray(empty_vao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    timer_.end();

    Frame frame;
    frame.image = color_.read_image(scene.background);
    const std::vector<std::uint64_t> counters = stats_.read();
    frame.stats.samples = counters[0];
    frame.stats.rays = counters[1];
    finish_frame(frame, timer_.elapsed_ms(), programs_, start, "raycast");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_raycast_renderer() {
    return std::make_unique<RaycastRenderer>();
}

} // namespace volfuse::render
