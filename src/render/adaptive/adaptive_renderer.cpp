// The adaptive renderer (see adaptive_renderer.hpp).
#include "adaptive_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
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
#include "render/common/scene_resources.hpp"
#include "render/common/stat_counters.hpp"
#include "render/common/volume_atlas.hpp"
#include "sampling/adaptive_slices.hpp"

namespace volfuse::render {
namespace {

// Pixels per tile edge (adaptive.comp's TILE, one invocation a pixel): at least 2^lmax, so
// that level lmax has a pixel, and at least 8, a SIMD group's width on llvmpipe. Small
// tiles skip more slices: a tile visits a slice when any of its pixels takes part in it.
int tile_size(int lmax) {
    return std::max(8, 1 << lmax);
}

std::string joined(const std::vector<int>& values) {
    std::string s;
    for (int v : values)
        s += (s.empty() ? "" : ", ") + std::to_string(v);
    return s;
}

// The cosine of the angle between the view direction and the ray through a corner of the
// scene camera's image (1 for orthographic views).
double corner_cosine(const Scene& scene) {
    if (scene.camera.projection != Projection::Perspective)
        return 1.0;
    const double half = std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5);
    const double aspect = double(scene.width) / double(scene.height);
    return 1.0 / std::sqrt(1.0 + half * half * (1.0 + aspect * aspect));
}

// `value` > 0 rounded up to 3 significant digits: a step to suggest that is not below the one
// that fits.
double round_up(double value) {
    const double unit = std::pow(10.0, std::floor(std::log10(value)) - 2.0);
    return std::ceil(value / unit) * unit;
}

class AdaptiveRenderer final : public Renderer {
public:
    std::string_view name() const override { return "adaptive"; }

    void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) override {
        if (scene.volumes.size() != 1)
            throw InputError(scene.source,
                             "volumes: the adaptive renderer draws one volume (seed 000's "
                             "method), the scene has " +
                                 std::to_string(scene.volumes.size()) +
                                 "; use raycast, cell-raycast or abuffer for several");
        if (!scene.meshes.empty())
            throw InputError(scene.source, "meshes: the adaptive renderer draws a volume only; use "
                                           "cell-raycast (convex meshes) or abuffer");
        resources_ = take_resources(scene, std::move(shared), "adaptive");
        scene_ = &scene;
        lmax_ = scene.render.adaptive_lmax;
        clips_ = clip_uniforms(scene.volumes);
        color_ = FrameTarget(scene.width, scene.height, GL_RGBA32F, "adaptive");
        stats_ = StatCounters(VF_STAT_COUNT);
        configured_.clear();
        // The oracle the slices follow (none asks for the default, data); lmax 0 needs none.
        oracle_ = {};
        if (lmax_ > 0)
            oracle_ = make_oracle_texture(scene.volumes[0], resources_->atlas().volumes()[0],
                                          scene.render, lmax_);
        // Layer m holds segments of m base steps, from 0 to the longest ray between two slices
        // 2^lmax steps apart: 1 / cos longer at the corner of the scene camera's view.
        const double longest = double(1 << lmax_) / corner_cosine(scene);
        std::vector<double> lengths;
        for (int m = 0; m <= int(std::ceil(longest - 1e-9)); ++m)
            lengths.push_back(scene.render.step * m);
        preintegration_ = make_preintegration_texture(scene.volumes[0], lengths);
    }

    std::shared_ptr<SceneResources> resources() const override { return resources_; }
    Frame render(const Camera& camera) override { return *render_interruptible(camera, {}); }
    std::optional<Frame> render_interruptible(const Camera& camera,
                                              const Interrupt& interrupted) override;

private:
    // The pyramid's layout in shared memory (per level 1..lmax its side with the apron), and
    // the tile's `lanes` invocations, in `lockstep` when they are one SIMD group of llvmpipe.
    std::vector<std::string> pyramid_defines(int lanes, bool lockstep) const;

    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    const Scene* scene_ = nullptr;
    std::shared_ptr<SceneResources> resources_;
    int lmax_ = 0;
    OracleTexture oracle_;
    PreintegrationTexture preintegration_;
    FrameTarget color_;
    StatCounters stats_;
    ClipUniforms clips_;
    std::set<GLuint> configured_; // programs holding this scene's clip uniforms
    gl::ProgramCache programs_;
    gl::GpuTimer timer_;
};

std::vector<std::string> AdaptiveRenderer::pyramid_defines(int lanes, bool lockstep) const {
    std::vector<int> sides{0}, offsets{0};
    int pixels = 0;
    for (int l = 1; l <= lmax_; ++l) {
        const int side = (tile_size(lmax_) >> l) + 2;
        sides.push_back(side);
        offsets.push_back(pixels);
        pixels += side * side;
    }
    return {"TILE " + std::to_string(tile_size(lmax_)),
            "LANES " + std::to_string(lanes),
            std::string("LOCKSTEP ") + (lockstep ? "1" : "0"),
            "LMAX " + std::to_string(lmax_),
            "LEVEL_SIDES " + joined(sides),
            "LEVEL_OFFSETS " + joined(offsets),
            "PYRAMID_PIXELS " + std::to_string(std::max(pixels, 1))};
}

// The view depths [near, far] of the box of `volume` (clamped to the eye plane in front).
glm::dvec2 box_depths(const SceneVolume& volume, const Camera& camera) {
    const glm::dvec3 forward = camera_basis(camera).forward;
    const glm::dmat4 m = volume.world_from_index();
    const glm::dvec3 dims(volume.volume->dims);
    glm::dvec2 range(std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity());
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 index((c & 1) ? dims.x - 0.5 : -0.5, (c & 2) ? dims.y - 0.5 : -0.5,
                               (c & 4) ? dims.z - 0.5 : -0.5);
        const double depth = glm::dot(glm::dvec3(m * glm::dvec4(index, 1.0)) - camera.eye, forward);
        range = {std::min(range.x, depth), std::max(range.y, depth)};
    }
    return {std::max(range.x, 0.0), std::max(range.y, 0.0)};
}

std::optional<Frame> AdaptiveRenderer::render_interruptible(const Camera& camera,
                                                            const Interrupt& interrupted) {
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = *scene_;
    const std::uint64_t uploaded = resources_->follow_camera(camera);
    const bool perspective = camera.projection == Projection::Perspective;
    programs_.reset_counters();
    stats_.clear();
    timer_.begin();

    const double step = scene.render.step;
    const glm::dvec2 depths = box_depths(scene.volumes[0], camera);
    const auto slices = std::int64_t(std::ceil((depths.y - depths.x) / step)) + 1;
    const std::int64_t last = sampling::last_slice_index(slices, lmax_);
    // A tile is TILE^2 invocations, one a pixel, except on llvmpipe where one SIMD group takes
    // the tile's lists (a slice then costs about its items, not its pixels) when its walk fits
    // the loop budget, and runs without barriers: a group is one vector, in lockstep.
    const int tile = tile_size(lmax_);
    int lanes = tile * tile;
    bool lockstep = false;
    if (context_.llvmpipe()) {
        const int simd = context_.llvmpipe_lanes();
        if (lmax_ > 0 && simd > 0 &&
            sampling::slice_walk_iterations(last, lmax_, tile, simd) <=
                std::int64_t(gl::kLlvmpipeLoopBudget)) {
            lanes = simd;
            lockstep = true;
        }
        const std::int64_t walk = sampling::slice_walk_iterations(last, lmax_, tile, lanes);
        if (walk > std::int64_t(gl::kLlvmpipeLoopBudget)) {
            // The smallest step whose walk fits: iterations grow about linearly with slices.
            const double ratio = double(walk) / double(gl::kLlvmpipeLoopBudget);
            std::ostringstream what; // steps in 6 significant digits, no trailing zeros
            what << "render.step: the adaptive renderer would walk " << last + 1 << " slices of "
                 << step << " through this volume, more than llvmpipe's loop "
                 << "limit allows (docs/llvmpipe.md); take a step of at least "
                 << round_up(step * ratio * 1.01) << " or another renderer";
            throw InputError(scene.source, what.str());
        }
    }

    std::vector<std::string> defines = resources_->atlas().defines();
    const std::vector<std::string> pyramid = pyramid_defines(lanes, lockstep);
    defines.insert(defines.end(), pyramid.begin(), pyramid.end());
    const std::vector<std::string> tables = preintegration_defines(preintegration_);
    defines.insert(defines.end(), tables.begin(), tables.end());
    defines.insert(defines.end(),
                   {"COMPUTE_STAGE 1", std::string("PERSPECTIVE ") + (perspective ? "1" : "0"),
                    "NUM_CLIPS " + std::to_string(clips_.planes.size()), oracle_define(oracle_)});
    const GLuint program = programs_.get({"", "adaptive/adaptive.comp", std::move(defines)});
    programs_.use(program);
    auto loc = [&](const char* uniform) { return glGetUniformLocation(program, uniform); };
    if (configured_.insert(program).second)
        set_clip_uniforms(program, clips_);
    set_pixel_ray_uniforms(program, camera, scene.width, scene.height);
    const double pixel =
        (perspective ? 2.0 * std::tan(glm::radians(camera.fov_y_deg) * 0.5) : camera.height) /
        double(scene.height);
    glUniform1f(loc("u_step"), float(step));
    glUniform1f(loc("u_depth0"), float(depths.x));
    glUniform1i(loc("u_last_slice"), int(last));
    glUniform1f(loc("u_lateral"), float(pixel / step));
    bind_preintegration(preintegration_);
    bind_oracle(program, oracle_, camera);
    resources_->atlas().bind();
    stats_.bind();
    glBindImageTexture(VF_IMAGE_OUTPUT, color_.texture(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_RGBA32F);
    const int rows = (scene.height + tile - 1) / tile;
    const int bands = interrupt_bands(interrupted, rows);
    for (int b = 0; b < bands; ++b) {
        if (b > 0 && abandoned(interrupted))
            return std::nullopt;
        const int row0 = rows * b / bands, row1 = rows * (b + 1) / bands;
        glUniform1i(loc("u_tile_row0"), row0);
        glDispatchCompute(GLuint((scene.width + tile - 1) / tile), GLuint(row1 - row0), 1);
    }
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_STORAGE_BARRIER_BIT);
    timer_.end();

    Frame frame;
    frame.image = color_.read_image(scene.background);
    const std::vector<std::uint64_t> counters = stats_.read();
    frame.stats.samples = counters[VF_STAT_SAMPLES];
    frame.stats.fragments = counters[VF_STAT_FRAGMENTS];
    frame.stats.syntheses = counters[VF_STAT_SYNTHESES];
    add_volume_stats(frame, *resources_);
    frame.stats.bricks_uploaded = uploaded;
    frame.stats.oracle_ms = oracle_.ms;
    frame.stats.preintegration_ms = preintegration_.ms;
    finish_frame(frame, timer_.elapsed_ms(), programs_, start, "adaptive");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_adaptive_renderer() {
    return std::make_unique<AdaptiveRenderer>();
}

} // namespace volfuse::render
