// Cell-based texture slicer (see cell_slice_renderer.hpp).
#include "render/slice/cell_slice_renderer.hpp"

#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <optional>
#include <string>

#include <volfuse/error.hpp>

#include "fusion/render_queue.hpp"
#include "gl/context.hpp"
#include "gl/errors.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/timer.hpp"
#include "render/common/bindings.hpp"
#include "render/common/cell_programs.hpp"
#include "render/common/frame_stats.hpp"
#include "render/common/frame_target.hpp"
#include "render/common/interrupt.hpp"
#include "render/common/pixel_ray_uniforms.hpp"
#include "render/common/preintegration_texture.hpp"
#include "render/common/stat_counters.hpp"
#include "render/slice/slab_polygon.hpp"

namespace volfuse::render {
namespace {

constexpr int kMaxCellPlanes = 64; // cell_slice.frag's u_cell_plane
constexpr int kSlabsPerMask = 16;  // early termination is decided every this many slabs
// Perspective slabs nearer the eye than this share of a slab are drawn as the whole
// view (their projection from the eye is unbounded).
constexpr double kNearShare = 0.25;
constexpr double kGrowPixels = 0.01; // slab polygons grow by this much (slab_polygon.hpp)

// One vertex of the proxy geometry: world position and the payload of slice.vert.
struct Vertex {
    glm::vec3 world;
    glm::vec4 data;
};

struct Range {
    GLint first = 0;
    GLsizei count = 0;
};

struct MeshFace {
    std::vector<glm::dvec3> vertices; // CCW seen from outside the cell
    glm::dvec3 normal;                // outward unit normal
    int mesh = -1;
};

// What a cell keeps from set_scene().
struct CellGeometry {
    std::vector<glm::vec4> planes; // outward (n, w)
    std::vector<MeshFace> mesh_faces;
};

// A queue entry's draws in one frame.
struct CellFrame {
    int cell = -1;
    Range front, back;        // mesh faces towards and away from the eye
    std::vector<Range> slabs; // runs of kSlabsPerMask slabs (one run without termination)
    std::vector<Range> masks; // early termination: the footprint before each run
};

void add_polygon(std::vector<Vertex>& out, const std::vector<glm::dvec3>& polygon,
                 const glm::vec4& data) {
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
        for (std::size_t v : {std::size_t(0), i, i + 1})
            out.push_back({glm::vec3(polygon[v]), data});
}

class CellSliceRenderer final : public Renderer {
public:
    std::string_view name() const override { return "cell-slice"; }
    void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) override;
    std::shared_ptr<SceneResources> resources() const override {
        return cells_ ? cells_->resources() : nullptr;
    }
    Frame render(const Camera& camera) override { return *render_interruptible(camera, {}); }
    std::optional<Frame> render_interruptible(const Camera& camera,
                                              const Interrupt& interrupted) override;

private:
    // The polygon of the rays crossing `hull` at depths [z0, z1], on the plane z_plane.
    std::vector<glm::dvec3> footprint(const fusion::ConvexPolyhedron& hull, double hull_lo,
                                      double z0, double z1, double z_plane) const;
    // Appends the draws of one queue entry to `vertices`.
    CellFrame build_cell(int c, std::vector<Vertex>& vertices) const;

    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    std::optional<CellScene> cells_;
    std::vector<CellGeometry> geometry_; // per cell
    gl::Buffer vbo_;
    StatCounters stats_;
    gl::VertexArray vao_;
    FrameTarget color_;
    gl::Texture stencil_;
    gl::Framebuffer slice_fbo_, mask_fbo_; // colour + stencil; stencil only
    PreintegrationTexture preintegration_; // none unless the lone volume asks for it
    gl::ProgramCache programs_;
    gl::GpuTimer timer_;

    // The view of the frame being built.
    SlabView view_;
    double step_ = 1.0;
    double half_height_ = 1.0; // of the view at depth 1 (perspective) or of the image plane
    double aspect_ = 1.0;
    double pixel_ = 1.0; // pixel size at depth 1 (perspective) or on the image plane
    bool early_termination_ = false;
};

void CellSliceRenderer::set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) {
    cells_.emplace(scene, std::move(shared), "cell-slice");
    const fusion::SceneCells& sc = cells_->cells();
    geometry_.clear();
    for (const fusion::Cell& cell : sc.cells) {
        const fusion::ConvexPolyhedron& hull = sc.tree.nodes()[std::size_t(cell.node)].hull;
        CellGeometry g;
        for (std::size_t f = 0; f < hull.faces().size(); ++f) {
            const fusion::Face& face = hull.faces()[f];
            g.planes.emplace_back(glm::vec3(face.plane.normal), float(-face.plane.offset));
            if (cell.face_mesh[f] >= 0)
                g.mesh_faces.push_back({face.vertices, face.plane.normal, cell.face_mesh[f]});
        }
        if (!cell.volumes.empty() && g.planes.size() > std::size_t(kMaxCellPlanes))
            throw InputError(scene.source,
                             "a BSP cell of the cell-slice renderer has " +
                                 std::to_string(g.planes.size()) + " faces (" +
                                 cell_faces_owner(scene, cell) + "), at most " +
                                 std::to_string(kMaxCellPlanes) +
                                 " fit its shader; give the meshes fewer faces (a shape's "
                                 "segments or subdivisions), or use cell-raycast or abuffer");
        geometry_.push_back(std::move(g));
    }
    vbo_ = gl::create_buffer();
    vao_ = gl::create_vertex_array();
    glVertexArrayVertexBuffer(vao_.id(), 0, vbo_.id(), 0, sizeof(Vertex));
    const GLint sizes[2] = {3, 4};
    const GLuint offsets[2] = {offsetof(Vertex, world), offsetof(Vertex, data)};
    for (GLuint a = 0; a < 2; ++a) {
        glEnableVertexArrayAttrib(vao_.id(), a);
        glVertexArrayAttribFormat(vao_.id(), a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(vao_.id(), a, 0);
    }
    stats_ = StatCounters(VF_STAT_COUNT);
    color_ = FrameTarget(scene.width, scene.height, GL_RGBA32F, "cell-slice");
    stencil_ = gl::create_texture(GL_TEXTURE_2D);
    glTextureStorage2D(stencil_.id(), 1, GL_DEPTH24_STENCIL8, scene.width, scene.height);
    gl::check_allocation({scene.source, "image.size", "the cell-slice renderer's stencil",
                          4 * std::uint64_t(scene.width) * std::uint64_t(scene.height),
                          "render a smaller image (image.size or --size)"});
    slice_fbo_ = gl::create_framebuffer();
    glNamedFramebufferTexture(slice_fbo_.id(), GL_COLOR_ATTACHMENT0, color_.texture(), 0);
    glNamedFramebufferTexture(slice_fbo_.id(), GL_DEPTH_STENCIL_ATTACHMENT, stencil_.id(), 0);
    mask_fbo_ = gl::create_framebuffer();
    glNamedFramebufferTexture(mask_fbo_.id(), GL_DEPTH_STENCIL_ATTACHMENT, stencil_.id(), 0);
    glNamedFramebufferDrawBuffer(mask_fbo_.id(), GL_NONE);
    for (GLuint fbo : {slice_fbo_.id(), mask_fbo_.id()})
        if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw GlError("cell-slice: render target with stencil is incomplete");
    // Pre-integrated slabs for a lone volume that asks for them: one table, of one slab.
    preintegration_ = {};
    if (scene.volumes.size() == 1 && scene.volumes[0].preintegrated)
        preintegration_ = make_preintegration_texture(scene.volumes[0], {scene.render.step});
}

std::vector<glm::dvec3> CellSliceRenderer::footprint(const fusion::ConvexPolyhedron& hull,
                                                     double hull_lo, double z0, double z1,
                                                     double z_plane) const {
    const double near = kNearShare * step_;
    const double scale = view_.perspective ? z_plane : 1.0;
    if (view_.perspective && z0 < near && hull_lo < near) {
        const double h = 1.01 * half_height_ * scale, w = h * aspect_;
        const glm::dvec3 c = view_.eye + z_plane * view_.forward;
        return {c - w * view_.right - h * view_.up, c + w * view_.right - h * view_.up,
                c + w * view_.right + h * view_.up, c - w * view_.right + h * view_.up};
    }
    return slab_polygon(hull, view_, z0, z1, z_plane, kGrowPixels * pixel_ * scale);
}

CellFrame CellSliceRenderer::build_cell(int c, std::vector<Vertex>& vertices) const {
    const fusion::SceneCells& sc = cells_->cells();
    const fusion::Cell& cell = sc.cells[std::size_t(c)];
    const fusion::ConvexPolyhedron& hull = sc.tree.nodes()[std::size_t(cell.node)].hull;
    const CellGeometry& g = geometry_[std::size_t(c)];
    CellFrame f;
    f.cell = c;
    double lo = 0.0, hi = 0.0;
    depth_range(hull, view_, lo, hi);
    if (hi <= 0.0 || (cell.volumes.empty() && g.mesh_faces.empty()))
        return f; // behind the eye (plane), or nothing to draw
    const auto first_slab = long(std::max(0.0, std::floor(lo / step_)));
    const auto end_slab = std::max(long(std::ceil(hi / step_)), first_slab + 1);
    auto centre = [&](long k) { return (double(k) + 0.5) * step_; };
    auto begin_range = [&] { return Range{GLint(vertices.size()), 0}; };
    auto end_range = [&](Range& r) { r.count = GLsizei(GLint(vertices.size()) - r.first); };

    if (early_termination_) { // the whole footprint, before the front faces
        Range r = begin_range();
        add_polygon(vertices,
                    footprint(hull, lo, double(first_slab) * step_, double(end_slab) * step_,
                              centre(first_slab)),
                    glm::vec4(0.0f));
        end_range(r);
        f.masks.push_back(r);
    }
    for (bool towards_eye : {true, false}) {
        Range r = begin_range();
        for (const MeshFace& m : g.mesh_faces) {
            const double facing = view_.perspective ? glm::dot(m.normal, m.vertices[0] - view_.eye)
                                                    : glm::dot(m.normal, view_.forward);
            if (facing != 0.0 && (facing < 0.0) == towards_eye)
                add_polygon(vertices, m.vertices, glm::vec4(glm::vec3(m.normal), float(m.mesh)));
        }
        end_range(r);
        (towards_eye ? f.front : f.back) = r;
    }
    if (cell.volumes.empty())
        return f;
    const long run = early_termination_ ? kSlabsPerMask : end_slab - first_slab;
    for (long k0 = first_slab, k1 = 0; k0 < end_slab; k0 = k1) {
        k1 = std::min(k0 + run, end_slab);
        if (early_termination_ && k0 > first_slab) {
            Range r = begin_range();
            add_polygon(vertices,
                        footprint(hull, lo, double(k0) * step_, double(k1) * step_, centre(k0)),
                        glm::vec4(0.0f));
            end_range(r);
            f.masks.push_back(r);
        }
        Range r = begin_range();
        for (long k = k0; k < k1; ++k)
            add_polygon(vertices,
                        footprint(hull, lo, double(k) * step_, double(k + 1) * step_, centre(k)),
                        glm::vec4(float(k), 0.0f, 0.0f, 0.0f));
        end_range(r);
        f.slabs.push_back(r);
    }
    return f;
}

std::optional<Frame> CellSliceRenderer::render_interruptible(const Camera& camera,
                                                             const Interrupt& interrupted) {
    const auto start = std::chrono::steady_clock::now();
    CellScene& cs = *cells_;
    const Scene& scene = cs.scene();
    const fusion::SceneCells& sc = cs.cells();
    const bool perspective = camera.projection == Projection::Perspective;
    const int width = scene.width, height = scene.height;
    programs_.reset_counters();
    const std::uint64_t uploaded = cs.begin_frame(camera);

    const CameraBasis basis = camera_basis(camera);
    view_ = {camera.eye, basis.right, basis.up, basis.forward, perspective};
    step_ = scene.render.step;
    aspect_ = double(width) / double(height);
    half_height_ =
        perspective ? std::tan(glm::radians(camera.fov_y_deg) * 0.5) : camera.height * 0.5;
    pixel_ = 2.0 * half_height_ / double(height);
    early_termination_ = scene.render.early_termination;

    // The proxy geometry of the frame, in queue order.
    const std::vector<fusion::QueueEntry> queue =
        perspective ? fusion::render_queue_perspective(sc.tree, camera.eye)
                    : fusion::render_queue_orthographic(sc.tree, basis.forward);
    std::vector<Vertex> vertices;
    std::vector<CellFrame> draws;
    double far_depth = step_;
    for (const fusion::QueueEntry& entry : queue) {
        CellFrame f = build_cell(sc.cell_of[std::size_t(entry.node)], vertices);
        if (f.front.count + f.back.count == 0 && f.slabs.empty())
            continue;
        double lo = 0.0, hi = 0.0;
        depth_range(*entry.hull, view_, lo, hi);
        far_depth = std::max(far_depth, hi);
        draws.push_back(std::move(f));
    }
    if (vertices.empty()) // GL buffers may not be empty; nothing is drawn from this one
        vertices.push_back({});
    glNamedBufferData(vbo_.id(), GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                      GL_STREAM_DRAW);

    const double near_plane = perspective ? 0.5 * kNearShare * step_ : 0.0;
    const glm::mat4 view_proj(
        projection_matrix(camera, width, height, near_plane, 2.0 * far_depth + step_) *
        view_matrix(camera));
    auto set_camera = [&](GLuint program) {
        auto loc = [&](const char* n) { return glGetUniformLocation(program, n); };
        set_pixel_ray_uniforms(program, camera, width, height);
        glProgramUniformMatrix4fv(program, loc("u_view_proj"), 1, GL_FALSE,
                                  glm::value_ptr(view_proj));
        glProgramUniform1f(program, loc("u_step"), float(step_));
    };
    const std::string persp = std::string("PERSPECTIVE ") + (perspective ? "1" : "0");
    // The slabs' switches: cell_defines adds each cell's volumes.
    std::vector<std::string> slab_defines = {persp,
                                             "MAX_CELL_PLANES " + std::to_string(kMaxCellPlanes)};
    const std::vector<std::string> preint = preintegration_defines(preintegration_);
    slab_defines.insert(slab_defines.end(), preint.begin(), preint.end());
    // The program of `fragment` with `defines`, its camera set on its first use this frame.
    auto program = [&](const char* fragment, std::vector<std::string> defines) {
        const GLuint p = programs_.get({"slice/slice.vert", fragment, std::move(defines)});
        const bool first = cs.prepare_program(p);
        if (first)
            set_camera(p);
        return p;
    };
    const GLuint mesh_program =
        scene.meshes.empty()
            ? 0
            : program("slice/mesh_face.frag",
                      {persp, "NUM_MESHES " + std::to_string(scene.meshes.size())});
    const GLuint mask_program =
        early_termination_
            ? program("slice/saturated_mask.frag",
                      {"TERMINATION_ALPHA " + std::to_string(kEarlyTerminationAlpha)})
            : 0;

    timer_.begin();
    glViewport(0, 0, width, height);
    stats_.clear();
    const float clear_color[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(slice_fbo_.id(), GL_COLOR, 0, clear_color);
    glClearNamedFramebufferfi(slice_fbo_.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    stats_.bind();
    cs.bind_textures();
    glBindTextureUnit(VF_UNIT_ACCUMULATED, color_.texture());
    bind_preintegration(preintegration_);
    glBindVertexArray(vao_.id());
    if (early_termination_)
        glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);

    // Marks the pixels saturated so far within `r` (early termination).
    auto mask = [&](const Range& r) {
        glBindFramebuffer(GL_FRAMEBUFFER, mask_fbo_.id());
        glDisable(GL_BLEND);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        programs_.use(mask_program);
        glDrawArrays(GL_TRIANGLES, r.first, r.count);
    };
    // Blends `r` drawn by `p` under the image, where no pixel is marked saturated.
    auto blend = [&](GLuint p, const Range& r) {
        if (r.count == 0)
            return;
        glBindFramebuffer(GL_FRAMEBUFFER, slice_fbo_.id());
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        glStencilFunc(GL_EQUAL, 0, 0xff);
        programs_.use(p);
        glDrawArrays(GL_TRIANGLES, r.first, r.count);
    };
    for (const CellFrame& f : draws) {
        if (&f != &draws.front() && abandoned(interrupted)) {
            glDisable(GL_BLEND);
            glDisable(GL_STENCIL_TEST);
            return std::nullopt;
        }
        const fusion::Cell& cell = sc.cells[std::size_t(f.cell)];
        const CellGeometry& g = geometry_[std::size_t(f.cell)];
        if (!f.masks.empty())
            mask(f.masks[0]);
        blend(mesh_program, f.front);
        if (!f.slabs.empty()) {
            const GLuint p = program("slice/cell_slice.frag", cs.cell_defines(cell, slab_defines));
            cs.set_cell_uniforms(p, cell);
            glProgramUniform1i(p, glGetUniformLocation(p, "u_cell_planes"), GLint(g.planes.size()));
            glProgramUniform4fv(p, glGetUniformLocation(p, "u_cell_plane"),
                                GLsizei(g.planes.size()), glm::value_ptr(g.planes[0]));
            for (std::size_t run = 0; run < f.slabs.size(); ++run) {
                if (run > 0 && run < f.masks.size())
                    mask(f.masks[run]);
                blend(p, f.slabs[run]);
            }
        }
        blend(mesh_program, f.back);
    }
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    timer_.end();

    Frame frame;
    frame.image = color_.read_image(scene.background);
    frame.stats.samples = stats_.read()[VF_STAT_SAMPLES];
    frame.stats.cells = draws.size();
    add_volume_stats(frame, *cs.resources());
    frame.stats.bricks_uploaded = uploaded;
    frame.stats.preintegration_ms = preintegration_.ms;
    finish_frame(frame, timer_.elapsed_ms(), programs_, start, "cell-slice");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_cell_slice_renderer() {
    return std::make_unique<CellSliceRenderer>();
}

} // namespace volfuse::render
