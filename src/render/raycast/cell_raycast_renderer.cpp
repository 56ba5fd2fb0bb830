// Cell-based raycaster (see cell_raycast_renderer.hpp).
#include "render/raycast/cell_raycast_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <optional>
#include <string>

#include <volfuse/error.hpp>

#include "fusion/render_queue.hpp"
#include "gl/context.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "gl/timer.hpp"
#include "render/common/bindings.hpp"
#include "render/common/cell_programs.hpp"
#include "render/common/frame_stats.hpp"
#include "render/common/frame_target.hpp"
#include "render/common/interrupt.hpp"
#include "render/common/oracle_texture.hpp"
#include "render/common/pixel_ray_uniforms.hpp"
#include "render/common/preintegration_texture.hpp"
#include "render/common/ray_bounds.hpp"
#include "render/common/stat_counters.hpp"
#include "render/common/view_projection.hpp"
#include "transfer/preintegration.hpp"

namespace volfuse::render {
namespace {

constexpr int kMaxCapPlanes = 64; // cell_raycast.frag's u_cap_plane

// One vertex of a hull face: position, the face's outward plane (n, w) and the mesh whose
// surface it is (-1: none).
struct FaceVertex {
    glm::vec3 world;
    glm::vec4 plane;
    float mesh;
};

struct CellDraw {
    GLint first = 0;
    GLsizei count = 0;
    std::vector<glm::vec4> planes; // for the near-plane cap
    std::vector<glm::dvec3> corners;
    // The cell's march is the scene's lone volume alone (no mesh surface, no mesh solid), by
    // volume_march_steps under the oracle and the pre-integration tables.
    bool lone_volume = false;
};

class CellRaycastRenderer final : public Renderer {
public:
    std::string_view name() const override { return "cell-raycast"; }
    void set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) override;
    std::shared_ptr<SceneResources> resources() const override {
        return cells_ ? cells_->resources() : nullptr;
    }
    Frame render(const Camera& camera) override { return *render_interruptible(camera, {}); }
    std::optional<Frame> render_interruptible(const Camera& camera,
                                              const Interrupt& interrupted) override;

private:
    // First member: the context must exist before any GL object below is made.
    gl::GlContext& context_ = gl::GlContext::instance();
    std::optional<CellScene> cells_;
    std::vector<CellDraw> draws_; // per cell
    gl::Buffer vbo_;
    StatCounters stats_;
    gl::VertexArray vao_, empty_vao_;
    FrameTarget color_, exit_;
    RayBounds bounds_;
    OracleTexture oracle_;                 // none unless render.oracle and a lone volume
    PreintegrationTexture preintegration_; // none unless the lone volume asks for it
    gl::ProgramCache programs_;
    gl::GpuTimer timer_;
    Box3 cell_bounds_{glm::dvec3(-0.5), glm::dvec3(0.5)}; // world bounds of the cells
};

void CellRaycastRenderer::set_scene(const Scene& scene, std::shared_ptr<SceneResources> shared) {
    cells_.emplace(scene, std::move(shared), "cell-raycast");
    const fusion::SceneCells& sc = cells_->cells();
    std::vector<FaceVertex> vertices;
    draws_.clear();
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const fusion::Cell& cell : sc.cells) {
        const fusion::ConvexPolyhedron& hull = sc.tree.nodes()[std::size_t(cell.node)].hull;
        CellDraw draw;
        draw.first = GLint(vertices.size());
        for (std::size_t f = 0; f < hull.faces().size(); ++f) {
            const fusion::Face& face = hull.faces()[f];
            const glm::vec4 plane(glm::vec3(face.plane.normal), float(-face.plane.offset));
            for (std::size_t i = 1; i + 1 < face.vertices.size(); ++i)
                for (std::size_t v : {std::size_t(0), i, i + 1})
                    vertices.push_back(
                        {glm::vec3(face.vertices[v]), plane, float(cell.face_mesh[f])});
            draw.planes.push_back(plane);
            for (const glm::dvec3& v : face.vertices) {
                draw.corners.push_back(v);
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            }
        }
        draw.count = GLsizei(vertices.size()) - draw.first;
        draw.lone_volume = scene.volumes.size() == 1 && cell.volumes.size() == 1 &&
                           cell.meshes.empty() &&
                           std::all_of(cell.face_mesh.begin(), cell.face_mesh.end(),
                                       [](int mesh) { return mesh < 0; });
        draws_.push_back(std::move(draw));
    }
    if (!sc.cells.empty())
        cell_bounds_ = Box3{lo, hi};
    if (vertices.empty()) // GL buffers may not be empty; nothing is drawn from this one
        vertices.push_back({});
    vbo_ = gl::create_buffer();
    glNamedBufferStorage(vbo_.id(), GLsizeiptr(vertices.size() * sizeof(FaceVertex)),
                         vertices.data(), 0);
    vao_ = gl::create_vertex_array();
    glVertexArrayVertexBuffer(vao_.id(), 0, vbo_.id(), 0, sizeof(FaceVertex));
    const GLuint sizes[3] = {3, 4, 1};
    const GLuint offsets[3] = {offsetof(FaceVertex, world), offsetof(FaceVertex, plane),
                               offsetof(FaceVertex, mesh)};
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(vao_.id(), a);
        glVertexArrayAttribFormat(vao_.id(), a, GLint(sizes[a]), GL_FLOAT, GL_FALSE, offsets[a]);
        glVertexArrayAttribBinding(vao_.id(), a, 0);
    }
    stats_ = StatCounters(VF_STAT_COUNT);
    empty_vao_ = gl::create_vertex_array();
    color_ = FrameTarget(scene.width, scene.height, GL_RGBA32F, "cell-raycast");
    exit_ = FrameTarget(scene.width, scene.height, GL_RGBA32F, "cell-raycast");
    bounds_ = RayBounds(scene, cells_->resources()->occupancy_boundary(scene, "cell-raycast"),
                        "cell-raycast");
    // As the raycaster: the oracle drives a lone volume's whole steps, and pre-integrated
    // segments take them when its transfer function asks, a table per length the oracle
    // may give.
    oracle_ = make_march_oracle(scene, cells_->volumes(), kOracleLmax);
    preintegration_ = {};
    if (scene.volumes.size() == 1 && scene.volumes[0].preintegrated)
        preintegration_ = make_preintegration_texture(
            scene.volumes[0],
            doubling_lengths(scene.render.step, oracle_.active() ? kOracleLmax : 0));
}

std::optional<Frame> CellRaycastRenderer::render_interruptible(const Camera& camera,
                                                               const Interrupt& interrupted) {
    const auto start = std::chrono::steady_clock::now();
    CellScene& cs = *cells_;
    const Scene& scene = cs.scene();
    const fusion::SceneCells& sc = cs.cells();
    const bool perspective = camera.projection == Projection::Perspective;
    const int width = scene.width, height = scene.height;
    programs_.reset_counters();
    const std::uint64_t uploaded = cs.begin_frame(camera);
    glViewport(0, 0, width, height);
    stats_.clear();

    const CameraBasis basis = camera_basis(camera);
    const DepthRange depth = depth_range(camera, cell_bounds_);
    const double near_margin = 2.0 * depth.near_plane;
    const glm::mat4 view_proj = view_projection(camera, width, height, depth);
    const std::string persp = std::string("PERSPECTIVE ") + (perspective ? "1" : "0");
    const std::string meshes = "NUM_MESHES " + std::to_string(scene.meshes.size());
    auto set_camera = [&](GLuint program) {
        auto loc = [&](const char* n) { return glGetUniformLocation(program, n); };
        set_pixel_ray_uniforms(program, camera, width, height);
        glProgramUniformMatrix4fv(program, loc("u_view_proj"), 1, GL_FALSE,
                                  glm::value_ptr(view_proj));
        glProgramUniform1f(program, loc("u_step"), float(scene.render.step));
    };

    timer_.begin();
    bounds_.draw(camera, programs_);
    const bool trim_start = bounds_.trim_start(camera);
    const float clear_color[4] = {0, 0, 0, 0};
    glClearNamedFramebufferfv(color_.fbo(), GL_COLOR, 0, clear_color);
    const float clear_exit[4] = {0, 0, -1, -1}; // cell id -1: no cell yet
    glClearNamedFramebufferfv(exit_.fbo(), GL_COLOR, 0, clear_exit);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    stats_.bind();
    cs.bind_textures();
    glBindTextureUnit(VF_UNIT_ACCUMULATED, color_.texture());
    glBindTextureUnit(VF_UNIT_CELL_EXIT, exit_.texture());
    glBindTextureUnit(VF_UNIT_BOUNDS, bounds_.texture());
    bind_preintegration(preintegration_);

    const GLuint exit_program =
        programs_.get({"raycast/cell_face.vert", "raycast/cell_exit.frag", {persp, meshes}});
    cs.prepare_program(exit_program);
    set_camera(exit_program);

    const std::vector<fusion::QueueEntry> queue =
        perspective ? fusion::render_queue_perspective(sc.tree, camera.eye)
                    : fusion::render_queue_orthographic(sc.tree, basis.forward);
    for (const fusion::QueueEntry& entry : queue) {
        if (&entry != &queue.front() && abandoned(interrupted)) {
            glDisable(GL_BLEND);
            glDisable(GL_CULL_FACE);
            return std::nullopt;
        }
        const int c = sc.cell_of[std::size_t(entry.node)];
        const fusion::Cell& cell = sc.cells[std::size_t(c)];
        const CellDraw& draw = draws_[std::size_t(c)];
        bool cap = false; // the cell reaches the near plane (or the orthographic eye plane)
        for (const glm::dvec3& v : draw.corners)
            cap = cap || glm::dot(v - camera.eye, basis.forward) < near_margin;
        const float cell_id = float(c);

        // Exit pass: back faces, replacing.
        glBindFramebuffer(GL_FRAMEBUFFER, exit_.fbo());
        glDisable(GL_BLEND);
        glCullFace(GL_FRONT);
        programs_.use(exit_program);
        glProgramUniform1f(exit_program, glGetUniformLocation(exit_program, "u_cell_id"), cell_id);
        glBindVertexArray(vao_.id());
        glDrawArrays(GL_TRIANGLES, draw.first, draw.count);

        // March pass: front faces (or the cap), blended under what lies in front.
        std::vector<std::string> extra = {persp, std::string("CAP ") + (cap ? "1" : "0"),
                                          oracle_define(oracle_, draw.lone_volume)};
        const std::vector<std::string> preint =
            preintegration_defines(preintegration_, draw.lone_volume);
        extra.insert(extra.end(), preint.begin(), preint.end());
        const GLuint program =
            programs_.get({cap ? "common/fullscreen.vert" : "raycast/cell_face.vert",
                           "raycast/cell_raycast.frag", cs.cell_defines(cell, extra)});
        programs_.use(program);
        const bool first_use = cs.prepare_program(program);
        if (first_use) {
            set_camera(program);
            glProgramUniform1i(program, glGetUniformLocation(program, "u_trim_start"),
                               trim_start ? 1 : 0);
            if (draw.lone_volume)
                bind_oracle(program, oracle_, camera);
        }
        cs.set_cell_uniforms(program, cell);
        glProgramUniform1f(program, glGetUniformLocation(program, "u_cell_id"), cell_id);
        glBindFramebuffer(GL_FRAMEBUFFER, color_.fbo());
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        if (cap) {
            if (draw.planes.size() > std::size_t(kMaxCapPlanes))
                throw InputError(scene.source,
                                 "camera.eye: the near plane cuts a BSP cell of " +
                                     std::to_string(draw.planes.size()) + " faces (" +
                                     cell_faces_owner(scene, cell) + "), at most " +
                                     std::to_string(kMaxCapPlanes) +
                                     " fit the cell-raycast renderer's cap shader; move the "
                                     "eye out of that cell, give the meshes fewer faces, or "
                                     "use abuffer");
            glProgramUniform1i(program, glGetUniformLocation(program, "u_cap_planes"),
                               GLint(draw.planes.size()));
            glProgramUniform4fv(program, glGetUniformLocation(program, "u_cap_plane"),
                                GLsizei(draw.planes.size()), glm::value_ptr(draw.planes[0]));
            glDisable(GL_CULL_FACE);
            glBindVertexArray(empty_vao_.id());
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glEnable(GL_CULL_FACE);
        } else {
            glCullFace(GL_BACK);
            glDrawArrays(GL_TRIANGLES, draw.first, draw.count);
        }
    }
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    timer_.end();

    Frame frame;
    frame.image = color_.read_image(scene.background);
    const std::vector<std::uint64_t> counters = stats_.read();
    frame.stats.samples = counters[VF_STAT_SAMPLES];
    frame.stats.rays = counters[VF_STAT_RAYS]; // cell segments: a ray crossing n cells counts n
    frame.stats.cells = queue.size();
    add_volume_stats(frame, *cs.resources());
    frame.stats.bricks_uploaded = uploaded;
    frame.stats.oracle_ms = oracle_.ms;
    frame.stats.preintegration_ms = preintegration_.ms;
    finish_frame(frame, timer_.elapsed_ms(), programs_, start, "cell-raycast");
    return frame;
}

} // namespace

std::unique_ptr<Renderer> make_cell_raycast_renderer() {
    return std::make_unique<CellRaycastRenderer>();
}

} // namespace volfuse::render
