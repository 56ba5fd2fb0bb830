// The A-buffer renderer (see abuffer_renderer.hpp).
#include "render/abuffer/abuffer_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include <volfuse/error.hpp>

#include "fusion/scene_cells.hpp"
#include "gl/context.hpp"
#include "gl/errors.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/timer.hpp"
#include "render/common/bindings.hpp"
#include "render/common/frame_stats.hpp"
#include "render/common/frame_target.hpp"
#include "render/common/gpu_volume.hpp"
#include "render/common/interrupt.hpp"
#include "render/common/pixel_ray_uniforms.hpp"
#include "render/common/ray_bounds.hpp"
#include "render/common/scene_resources.hpp"
#include "render/common/stat_counters.hpp"
#include "render/common/view_projection.hpp"
#include "render/common/volume_atlas.hpp"

namespace volfuse::render {
namespace {

constexpr GLuint kFragmentBytes = 16;
// abuffer_common.glsl: the pool's segments, one per checkerboard colour of 64x64 tiles.
constexpr int kFillSegments = 2;
constexpr GLsizeiptr kCounterBytes = 64 + 64 * kFillSegments; // capacity, then one line each
// resolve.comp's WORKGROUP: the slots of a group's pixel list one workgroup resolves.
constexpr GLuint kResolveWorkgroup = 64;

// What a fill produced: fragments in all, and in its fullest pool segment.
struct FillCount {
    std::uint64_t total = 0;
    std::uint64_t fullest = 0;
};
// One page of the paged resolve walks the pixel's list and sifts each fragment through a heap
// of the page size, then sorts the heap, so the page size is chosen with page_loop_iterations
// below gl::kLlvmpipeLoopBudget.

// Loop iterations of one page of `size` over a list of `fragments` in resolve.comp, at most:
// (1 + heap depth) per fragment, (1 + heap depth) per heap-sort step, one per resolve step.
std::uint64_t page_loop_iterations(std::uint64_t fragments, std::uint64_t size) {
    std::uint64_t depth = 0;
    while ((std::uint64_t(1) << depth) < size + 1)
        ++depth;
    return fragments * (depth + 1) + size * (depth + 2);
}

struct DrawRange { // of the index buffer
    GLint first = 0;
    GLsizei count = 0;
};

void draw(const DrawRange& range) {
    glDrawElements(GL_TRIANGLES, range.count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(std::uintptr_t(range.first) * sizeof(GLuint)));
}

std::string define(const char* name, long long value) {
    return std::string(name) + " " + std::to_string(value);
}

class ABufferRenderer final : public Renderer {
public:
    std::string_view name() const override { return "abuffer"; }
    void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) override;
    std::shared_ptr<SceneResources> resources() const override { return resources_; }
    Frame render(const Camera& camera) override { return *render_interruptible(camera, {}); }
    // The parts: the ray bounds (with volumes), the fill, the classification, then each
    // group's pixel list in bands (all pages of a paged group's band in one part).
    std::optional<Frame> render_interruptible(const Camera& camera,
                                              const Interrupt& interrupted) override;

private:
    // Fills the lists; the counts may exceed the segments' capacity.
    FillCount fill(const Camera& camera, const glm::mat4& view_proj);
    // `key`: the scene key that set the need, named when it passes the driver's limits.
    void resize_pool(std::uint64_t segment_fragments, const std::string& key);
    // ppAO grouping on the GPU: each group's pixel list and count, and the largest depth.
    void classify();
    // Resolves the groups with pixels band by band, asking `interrupted` before each band;
    // false when it abandoned the frame.
    bool resolve(const Camera& camera, const Interrupt& interrupted);

    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    const Scene* scene_ = nullptr;
    std::shared_ptr<SceneResources> resources_;
    gl::Texture tf_, tf_step_;
    gl::PositionBuffer geometry_; // mesh triangles, then the volume boxes' faces
    std::vector<DrawRange> mesh_draws_, volume_draws_;
    gl::Buffer pixels_; // abuffer_common.glsl's PixelEntry per pixel: list head, depth
    FrameTarget output_;
    RayBounds ray_bounds_;     // per-volume occupied stretches of each pixel's ray
    gl::Framebuffer fill_fbo_; // no attachments: the fill writes buffers and images only
    gl::Buffer pool_, counter_, pixel_lists_, groups_, page_states_;
    StatCounters stats_;
    std::uint64_t segment_capacity_ = 0; // fragments per pool segment
    GLint max_block_bytes_ = 0;
    int width_ = 0, height_ = 0;
    ClipUniforms clips_;
    std::set<GLuint> configured_; // resolve programs holding this scene's clip uniforms
    gl::ProgramCache programs_;
    gl::StageTimer stage_timer_; // its stages add up to the frame's GPU time
    Box3 bounds_;
    std::vector<std::string> group_defines_; // classify.comp's NUM_GROUPS and GROUP_SIZES
};

void ABufferRenderer::set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) {
    if (scene.volumes.empty() && scene.meshes.empty())
        throw InputError(scene.source, "the scene has no volumes and no meshes");
    const ABufferSettings& ab = scene.render.abuffer;
    if (ab.arrays.empty() || !std::is_sorted(ab.arrays.begin(), ab.arrays.end()) ||
        ab.arrays.front() < 1 || ab.arrays.back() > kMaxABufferArray)
        throw InputError(scene.source, "render.abuffer.arrays: expected increasing sizes in 1.." +
                                           std::to_string(kMaxABufferArray));
    resources_ = take_resources(scene, std::move(shared), "abuffer");
    scene_ = &scene;
    width_ = scene.width;
    height_ = scene.height;
    if (!scene.volumes.empty()) {
        tf_ = upload_transfer_functions(scene.volumes);
        tf_step_ = upload_step_transfer_functions(scene);
        ray_bounds_ = RayBounds(scene, resources_->occupancy_boundary(scene, "abuffer"), "abuffer");
    }

    // Every triangle in world space, indexed: the meshes, then each volume's box cut by its
    // clip planes (faces counter-clockwise from outside, so front faces are entries).
    std::vector<glm::vec3> vertices;
    std::vector<GLuint> indices;
    bounds_ = Box3{glm::dvec3(std::numeric_limits<double>::infinity()),
                   glm::dvec3(-std::numeric_limits<double>::infinity())};
    auto add = [&](const glm::dvec3& p) {
        vertices.emplace_back(p);
        bounds_.lo = glm::min(bounds_.lo, p);
        bounds_.hi = glm::max(bounds_.hi, p);
    };
    mesh_draws_.clear();
    volume_draws_.clear();
    for (const SceneMesh& m : scene.meshes) {
        const auto base = GLuint(vertices.size());
        for (std::size_t v = 0; v < m.mesh->positions.size(); ++v)
            add(m.world_position(std::uint32_t(v)));
        DrawRange d{GLint(indices.size()), 0};
        for (const glm::uvec3& t : m.mesh->triangles)
            for (int c = 0; c < 3; ++c)
                indices.push_back(base + t[c]);
        d.count = GLsizei(indices.size()) - d.first;
        mesh_draws_.push_back(d);
    }
    for (const SceneVolume& sv : scene.volumes) {
        DrawRange d{GLint(indices.size()), 0};
        const fusion::ConvexPolyhedron shape = fusion::volume_shape(sv);
        for (const fusion::Face& f : shape.faces()) {
            const auto base = GLuint(vertices.size());
            for (const glm::dvec3& p : f.vertices)
                add(p);
            for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i)
                for (std::size_t v : {std::size_t(0), i, i + 1})
                    indices.push_back(base + GLuint(v));
        }
        d.count = GLsizei(indices.size()) - d.first;
        volume_draws_.push_back(d);
    }
    geometry_ = gl::create_position_buffer(std::move(vertices), indices);

    pixels_ = gl::create_buffer();
    glNamedBufferStorage(pixels_.id(), GLsizeiptr(8 * std::size_t(width_) * std::size_t(height_)),
                         nullptr, GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
    const std::uint64_t pixels = std::uint64_t(width_) * std::uint64_t(height_);
    gl::check_allocation({scene.source, "image.size", "the abuffer renderer's list heads",
                          8 * pixels, "render a smaller image (image.size or --size)"});
    output_ = FrameTarget(width_, height_, GL_RGBA32F, "abuffer");
    fill_fbo_ = gl::create_framebuffer();
    glNamedFramebufferParameteri(fill_fbo_.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, width_);
    glNamedFramebufferParameteri(fill_fbo_.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, height_);
    counter_ = gl::create_buffer();
    glNamedBufferStorage(counter_.id(), kCounterBytes, nullptr,
                         GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
    stats_ = StatCounters(VF_STAT_COUNT);
    const std::size_t groups = ab.arrays.size();
    pixel_lists_ = gl::create_buffer();
    glNamedBufferStorage(pixel_lists_.id(),
                         GLsizeiptr(groups * std::size_t(width_) * std::size_t(height_) * 4),
                         nullptr, 0);
    groups_ = gl::create_buffer(); // classify.comp's Groups: max_depth, the groups' counts
    glNamedBufferStorage(groups_.id(), GLsizeiptr(4 + 4 * groups), nullptr,
                         GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
    page_states_ = gl::create_buffer(); // resolve.comp's PageState: 48 bytes per pixel
    glNamedBufferStorage(page_states_.id(), GLsizeiptr(48 * std::size_t(width_) * height_), nullptr,
                         0);
    gl::check_allocation(
        {scene.source, "image.size", "the abuffer renderer's pixel groups and page states",
         (4 * groups + 48) * pixels, "render a smaller image (image.size or --size)"});
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_block_bytes_);
    clips_ = clip_uniforms(scene.volumes);
    std::string sizes;
    for (std::size_t g = 0; g < ab.arrays.size(); ++g)
        sizes += (g ? ", " : "") + std::to_string(ab.arrays[g]) + "u";
    group_defines_ = {define("NUM_GROUPS", long(ab.arrays.size())), "GROUP_SIZES " + sizes};
    configured_.clear();
    segment_capacity_ = 0;
    const std::uint64_t initial =
        ab.initial_pool ? ab.initial_pool : 4 * std::uint64_t(width_) * height_;
    resize_pool((initial + kFillSegments - 1) / kFillSegments,
                ab.initial_pool ? "render.abuffer.initial_pool" : "image.size");
}

void ABufferRenderer::resize_pool(std::uint64_t segment_fragments, const std::string& key) {
    const std::uint64_t limit = std::uint64_t(max_block_bytes_) / kFragmentBytes;
    const std::uint64_t fragments = std::max<std::uint64_t>(segment_fragments, 1) * kFillSegments;
    const std::string way_around =
        key == "image.size" ? "render a smaller image (image.size or --size) or fewer overlapping "
                              "surfaces and volume boxes"
                            : "lower it (0: 4 a pixel, grown to the frame's need)";
    if (fragments > limit)
        throw InputError(
            scene_->source,
            key + ": the abuffer renderer's fragment pool would hold " + std::to_string(fragments) +
                " fragments, more than the driver's storage blocks hold (" + std::to_string(limit) +
                ", " + std::to_string(max_block_bytes_ >> 20) + " MiB); " + way_around);
    segment_capacity_ = fragments / kFillSegments;
    pool_ = gl::create_buffer();
    glNamedBufferStorage(pool_.id(), GLsizeiptr(fragments * kFragmentBytes), nullptr, 0);
    gl::check_allocation(
        {scene_->source, key,
         "the abuffer renderer's fragment pool (" + std::to_string(fragments) + " fragments)",
         fragments * kFragmentBytes, way_around});
}

FillCount ABufferRenderer::fill(const Camera& camera, const glm::mat4& view_proj) {
    const Scene& scene = *scene_;
    const bool perspective = camera.projection == Projection::Perspective;
    const GLuint empty[2] = {0xffffffffu, 0}; // no list, no fragments
    glClearNamedBufferData(pixels_.id(), GL_RG32UI, GL_RG_INTEGER, GL_UNSIGNED_INT, empty);
    std::vector<GLuint> counter(std::size_t(kCounterBytes) / sizeof(GLuint), 0);
    counter[0] = GLuint(segment_capacity_);
    glNamedBufferSubData(counter_.id(), 0, kCounterBytes, counter.data());
    glBindFramebuffer(GL_FRAMEBUFFER, fill_fbo_.id());
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_PIXELS, pixels_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_POOL, pool_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_POOL_COUNTER, counter_.id());
    glBindVertexArray(geometry_.vao.id());
    const std::string persp = define("PERSPECTIVE", perspective ? 1 : 0);
    for (int faces = 0; faces < 2; ++faces) {
        const GLuint program = programs_.get(
            {"abuffer/fill.vert",
             "abuffer/fill.frag",
             {persp, define("VOLUME_FACES", faces), define("FILL_SEGMENTS", kFillSegments)}});
        programs_.use(program);
        auto loc = [&](const char* n) { return glGetUniformLocation(program, n); };
        glUniformMatrix4fv(loc("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
        glUniform3fv(loc("u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye)));
        glUniform3fv(loc("u_forward"), 1, glm::value_ptr(glm::vec3(camera_basis(camera).forward)));
        glUniform2ui(loc("u_size"), GLuint(width_), GLuint(height_));
        if (faces == 0) {
            for (std::size_t m = 0; m < mesh_draws_.size(); ++m) {
                const SceneMesh& mesh = scene.meshes[m];
                glUniform4f(loc("u_material"), float(mesh.color.r), float(mesh.color.g),
                            float(mesh.color.b), float(mesh.opacity));
                glUniform4f(loc("u_shading"), float(mesh.shading.ambient),
                            float(mesh.shading.diffuse), float(mesh.shading.specular),
                            float(mesh.shading.shininess));
                glUniform1i(loc("u_shaded"), mesh.shading.enabled ? 1 : 0);
                draw(mesh_draws_[m]);
            }
        } else {
            for (std::size_t v = 0; v < volume_draws_.size(); ++v) {
                glUniform1i(loc("u_volume"), GLint(v));
                draw(volume_draws_[v]);
            }
        }
    }
    // The rest of the frame is compute, and an interrupt may end the frame after this part.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<GLuint> counts(std::size_t(kCounterBytes) / sizeof(GLuint));
    glGetNamedBufferSubData(counter_.id(), 0, kCounterBytes, counts.data());
    FillCount produced;
    for (int s = 0; s < kFillSegments; ++s) {
        const std::uint64_t n = counts[16 + 16 * std::size_t(s)];
        produced.total += n;
        produced.fullest = std::max(produced.fullest, n);
    }
    return produced;
}

void ABufferRenderer::classify() {
    const std::vector<GLuint> zeros(1 + scene_->render.abuffer.arrays.size(), 0);
    glNamedBufferSubData(groups_.id(), 0, GLsizeiptr(zeros.size() * sizeof(GLuint)), zeros.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_PIXEL_LISTS, pixel_lists_.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_GROUPS, groups_.id());
    const GLuint program = programs_.get({"", "abuffer/classify.comp", group_defines_});
    programs_.use(program);
    glUniform1ui(glGetUniformLocation(program, "u_stride"), GLuint(width_) * GLuint(height_));
    glUniform2ui(glGetUniformLocation(program, "u_size"), GLuint(width_), GLuint(height_));
    glDispatchCompute(GLuint(width_ + 7) / 8, GLuint(height_ + 7) / 8, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

bool ABufferRenderer::resolve(const Camera& camera, const Interrupt& interrupted) {
    const Scene& scene = *scene_;
    const ABufferSettings& ab = scene.render.abuffer;
    const int groups = int(ab.arrays.size());
    const bool perspective = camera.projection == Projection::Perspective;
    const GLuint stride = GLuint(width_) * GLuint(height_);

    // Each group with its own array size; the last pages when paging is on.
    const float clear[4] = {0, 0, 0, 0};
    glClearTexImage(output_.texture(), 0, GL_RGBA, GL_FLOAT, clear);
    glBindImageTexture(VF_IMAGE_OUTPUT, output_.texture(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_RGBA32F);
    stats_.bind();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_PAGE_STATES, page_states_.id());
    // classify.comp's Groups: the largest depth (how many pages the paged group needs), then
    // each group's pixels, which set its dispatches.
    std::vector<GLuint> counted(1 + std::size_t(groups));
    glGetNamedBufferSubData(groups_.id(), 0, GLsizeiptr(counted.size() * sizeof(GLuint)),
                            counted.data());
    const GLuint max_depth = counted[0];
    const bool any_volumes = !scene.volumes.empty();
    const bool trim_start = any_volumes && ray_bounds_.trim_start(camera);
    if (any_volumes) {
        glBindTextureUnit(VF_UNIT_TF, tf_.id());
        glBindTextureUnit(VF_UNIT_TF_STEP, tf_step_.id());
        glBindTextureUnit(VF_UNIT_BOUNDS, ray_bounds_.texture());
        resources_->atlas().bind();
    }
    const bool loop_limit = context_.llvmpipe();
    for (int g = 0; g < groups; ++g) {
        const GLuint pixels = counted[1 + std::size_t(g)];
        if (pixels == 0) // no dispatch, no part of the frame
            continue;
        const bool paged = ab.paging && g == groups - 1;
        int size = ab.arrays[std::size_t(g)];
        if (paged && loop_limit) {
            while (size > 1 && page_loop_iterations(max_depth, size) > gl::kLlvmpipeLoopBudget)
                size /= 2;
            if (page_loop_iterations(max_depth, size) > gl::kLlvmpipeLoopBudget)
                throw InputError(scene.source,
                                 "a pixel of the abuffer renderer's frame has " +
                                     std::to_string(max_depth) +
                                     " fragments, more than llvmpipe's loop limit lets one "
                                     "resolve page walk (docs/llvmpipe.md); render fewer "
                                     "overlapping surfaces and volume boxes, or on a GPU");
        }
        std::vector<std::string> defines = resources_->atlas().defines();
        defines.insert(defines.end(), {"COMPUTE_STAGE 1", define("WORKGROUP", kResolveWorkgroup),
                                       define("ARRAY_SIZE", size), define("PAGED", paged ? 1 : 0),
                                       define("NUM_CLIPS", long(clips_.planes.size())),
                                       define("PERSPECTIVE", perspective ? 1 : 0)});
        const GLuint program = programs_.get({"", "abuffer/resolve.comp", std::move(defines)});
        programs_.use(program);
        auto loc = [&](const char* n) { return glGetUniformLocation(program, n); };
        glUniform1ui(loc("u_group"), GLuint(g));
        glUniform1ui(loc("u_stride"), stride);
        glUniform2ui(loc("u_size"), GLuint(width_), GLuint(height_));
        glUniform1f(loc("u_step"), float(scene.render.step));
        glUniform1i(loc("u_trim_start"), trim_start ? 1 : 0);
        set_pixel_ray_uniforms(program, camera, width_, height_);
        if (configured_.insert(program).second) // scene constants, once per program
            set_clip_uniforms(program, clips_);
        // A page of exactly `size` fragments cannot tell it was the last: a pixel of
        // k * size fragments finishes on page k + 1, which finds nothing more.
        const GLuint pages = paged ? max_depth / GLuint(size) + 1 : 1;
        // Band by band, each with all its pages: a part ends with its pixels drawn. Bands of
        // whole workgroups, none empty.
        const GLuint workgroups = (pixels + kResolveWorkgroup - 1) / kResolveWorkgroup;
        const auto bands = GLuint(interrupt_bands(interrupted, int(workgroups)));
        for (GLuint b = 0; b < bands; ++b) {
            if (abandoned(interrupted))
                return false;
            const GLuint first = workgroups * b / bands, end = workgroups * (b + 1) / bands;
            glUniform1ui(loc("u_first"), first * kResolveWorkgroup);
            for (GLuint page = 0; page < pages; ++page) {
                glUniform1ui(loc("u_page"), page);
                glDispatchCompute(end - first, 1, 1);
                glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
            }
        }
    }
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_SHADER_STORAGE_BARRIER_BIT);
    return true;
}

std::optional<Frame> ABufferRenderer::render_interruptible(const Camera& camera,
                                                           const Interrupt& interrupted) {
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = *scene_;
    const std::uint64_t uploaded = resources_->follow_camera(camera);
    programs_.reset_counters();
    const glm::mat4 view_proj =
        view_projection(camera, width_, height_, depth_range(camera, bounds_));
    stats_.clear();

    stage_timer_.begin();
    if (!scene.volumes.empty()) {
        glViewport(0, 0, width_, height_);
        ray_bounds_.draw(camera, programs_);
        stage_timer_.mark("bounds");
        if (abandoned(interrupted))
            return std::nullopt;
    }
    Frame frame;
    FillCount produced = fill(camera, view_proj);
    frame.stats.fills = 1;
    if (produced.fullest > segment_capacity_) { // overflow: nothing is dropped, fill again
        resize_pool(produced.fullest + produced.fullest / 8, "image.size");
        produced = fill(camera, view_proj);
        ++frame.stats.fills;
        if (produced.fullest > segment_capacity_)
            throw std::logic_error(
                "ABufferRenderer::render_interruptible(): the second fill produced more "
                "fragments than the first counted");
    }
    stage_timer_.mark("fill");
    if (abandoned(interrupted))
        return std::nullopt;
    classify();
    stage_timer_.mark("classify");
    if (!resolve(camera, interrupted))
        return std::nullopt;
    stage_timer_.mark("resolve");

    frame.image = output_.read_image(scene.background);
    const std::size_t n = std::size_t(width_) * std::size_t(height_);
    std::vector<glm::uvec2> entries(n); // (head, depth)
    glGetNamedBufferSubData(pixels_.id(), 0, GLsizeiptr(n * sizeof(glm::uvec2)), entries.data());
    frame.depth_complexity.resize(n);
    for (std::size_t i = 0; i < n; ++i) { // GL's row 0 is the bottom; the frame's is the top
        const std::uint32_t depth = entries[i].y;
        const std::size_t x = i % std::size_t(width_), y = i / std::size_t(width_);
        frame.depth_complexity[(std::size_t(height_) - 1 - y) * std::size_t(width_) + x] = depth;
        frame.stats.max_depth = std::max(frame.stats.max_depth, depth);
        frame.stats.rays += depth > 0 ? 1 : 0;
    }
    const std::vector<std::uint64_t> counters = stats_.read();
    frame.stats.samples = counters[VF_STAT_SAMPLES];
    frame.stats.dropped = counters[VF_STAT_DROPPED];
    frame.stats.fragments = produced.total;
    add_volume_stats(frame, *resources_);
    frame.stats.bricks_uploaded = uploaded;
    frame.stats.stages = stage_timer_.read();
    double gpu_ms = 0.0;
    for (const auto& stage : frame.stats.stages)
        gpu_ms += stage.second;
    finish_frame(frame, gpu_ms, programs_, start, "abuffer");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_abuffer_renderer() {
    return std::make_unique<ABufferRenderer>();
}

} // namespace volfuse::render
