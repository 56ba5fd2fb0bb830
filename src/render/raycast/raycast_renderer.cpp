// Single-pass raycaster (see raycast_renderer.hpp).
#include "raycast_renderer.hpp"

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
#include "render/common/bindings.hpp"
#include "render/common/frame_stats.hpp"
#include "render/common/frame_target.hpp"
#include "render/common/gpu_volume.hpp"
#include "render/common/interrupt.hpp"
#include "render/common/oracle_texture.hpp"
#include "render/common/pixel_ray_uniforms.hpp"
#include "render/common/preintegration_texture.hpp"
#include "render/common/ray_bounds.hpp"
#include "render/common/scene_resources.hpp"
#include "render/common/stat_counters.hpp"
#include "render/common/volume_atlas.hpp"
#include "transfer/preintegration.hpp"

namespace volfuse::render {
namespace {

class RaycastRenderer final : public Renderer {
public:
    RaycastRenderer() = default;

    std::string_view name() const override { return "raycast"; }

    void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) override {
        if (scene.volumes.empty())
            throw InputError(scene.source, "the scene has no volumes");
        if (!scene.meshes.empty())
            throw InputError(scene.source,
                             "meshes: the raycast renderer draws volumes only; use cell-raycast "
                             "(convex meshes) or the reference");
        resources_ = take_resources(scene, std::move(shared), "raycast");
        scene_ = &scene;
        const VolumeAtlas& volumes = resources_->atlas();
        tf_ = upload_transfer_functions(scene.volumes);
        tf_step_ = upload_step_transfer_functions(scene);
        bounds_ = RayBounds(scene, resources_->occupancy_boundary(scene, "raycast"), "raycast");
        color_ = FrameTarget(scene.width, scene.height, GL_RGBA32F, "raycast");
        bounds_.attach_coverage(color_.fbo(), "raycast");
        stats_ = StatCounters(VF_STAT_COUNT);
        empty_vao_ = gl::create_vertex_array();
        clips_ = clip_uniforms(scene.volumes);
        configured_.clear();
        // The oracle drives the march of a lone volume (the steps wholly inside its box); a
        // whole one is marched from its texels paired with the oracle, one fetch a step.
        oracle_ = make_march_oracle(scene, volumes, kOracleLmax);
        // Pre-integrated segments for a lone volume that asks for them, a table per length
        // the oracle may give.
        preintegration_ = {};
        if (scene.volumes.size() == 1 && scene.volumes[0].preintegrated)
            preintegration_ = make_preintegration_texture(
                scene.volumes[0],
                doubling_lengths(scene.render.step, oracle_.active() ? kOracleLmax : 0));
    }

    std::shared_ptr<SceneResources> resources() const override { return resources_; }
    Frame render(const Camera& camera) override { return *render_interruptible(camera, {}); }
    std::optional<Frame> render_interruptible(const Camera& camera,
                                              const Interrupt& interrupted) override;

private:
    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    const Scene* scene_ = nullptr;
    std::shared_ptr<SceneResources> resources_;
    gl::Texture tf_, tf_step_;
    RayBounds bounds_;
    OracleTexture oracle_;
    PreintegrationTexture preintegration_;
    FrameTarget color_;
    StatCounters stats_;
    gl::VertexArray empty_vao_;
    ClipUniforms clips_;
    std::set<GLuint> configured_; // programs holding this scene's volume and clip uniforms
    gl::ProgramCache programs_;
    gl::GpuTimer timer_;
};

std::optional<Frame> RaycastRenderer::render_interruptible(const Camera& camera,
                                                           const Interrupt& interrupted) {
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = *scene_;
    const std::uint64_t uploaded = resources_->follow_camera(camera);
    const bool perspective = camera.projection == Projection::Perspective;
    programs_.reset_counters();
    const int width = scene.width, height = scene.height;
    glViewport(0, 0, width, height);
    stats_.clear();

    timer_.begin();
    bounds_.draw(camera, programs_);

    std::vector<std::string> defines = resources_->atlas().defines();
    defines.insert(defines.end(),
                   {std::string("PERSPECTIVE ") + (perspective ? "1" : "0"),
                    "NUM_CLIPS " + std::to_string(clips_.planes.size()), oracle_define(oracle_)});
    const std::vector<std::string> preint = preintegration_defines(preintegration_);
    defines.insert(defines.end(), preint.begin(), preint.end());
    const GLuint program =
        programs_.get({"common/fullscreen.vert", "raycast/raycast.frag", std::move(defines)});
    programs_.use(program);
    glBindFramebuffer(GL_FRAMEBUFFER, color_.fbo());
    // Only the pixels whose rays meet an occupied brick are shaded (the bounds' coverage
    // stencil); the others are transparent, as their empty march would leave them.
    const float clear[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, clear);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    auto loc = [&](const char* uniform) { return glGetUniformLocation(program, uniform); };
    if (configured_.insert(program).second) // scene constants, once per program
        set_clip_uniforms(program, clips_);
    set_pixel_ray_uniforms(program, camera, width, height);
    glUniform1f(loc("u_step"), float(scene.render.step));
    glUniform1i(loc("u_trim_start"), bounds_.trim_start(camera) ? 1 : 0);
    glBindTextureUnit(VF_UNIT_TF, tf_.id());
    glBindTextureUnit(VF_UNIT_TF_STEP, tf_step_.id());
    glBindTextureUnit(VF_UNIT_BOUNDS, bounds_.texture());
    bind_preintegration(preintegration_);
    bind_oracle(program, oracle_, camera);
    resources_->atlas().bind();
    stats_.bind();
    glBindVertexArray(empty_vao_.id());
    const int bands = interrupt_bands(interrupted, height);
    for (int b = 0; b < bands; ++b) {
        if (b > 0 && abandoned(interrupted)) {
            glDisable(GL_SCISSOR_TEST);
            glDisable(GL_STENCIL_TEST);
            return std::nullopt;
        }
        if (bands > 1) { // rows [y0, y1) of the window
            const int y0 = height * b / bands, y1 = height * (b + 1) / bands;
            glEnable(GL_SCISSOR_TEST);
            glScissor(0, y0, width, y1 - y0);
        }
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    timer_.end();

    Frame frame;
    frame.image = color_.read_image(scene.background);
    const std::vector<std::uint64_t> counters = stats_.read();
    frame.stats.samples = counters[VF_STAT_SAMPLES];
    frame.stats.rays = counters[VF_STAT_RAYS];
    add_volume_stats(frame, *resources_);
    frame.stats.bricks_uploaded = uploaded;
    frame.stats.oracle_ms = oracle_.ms;
    frame.stats.preintegration_ms = preintegration_.ms;
    finish_frame(frame, timer_.elapsed_ms(), programs_, start, "raycast");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_raycast_renderer() {
    return std::make_unique<RaycastRenderer>();
}

} // namespace volfuse::render
