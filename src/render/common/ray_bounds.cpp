// Per-pixel ray bounds from the occupied bricks (see ray_bounds.hpp).
#include "render/common/ray_bounds.hpp"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <vector>

#include <volfuse/error.hpp>

#include "gl/errors.hpp"
#include "render/common/occupancy.hpp"
#include "render/common/view_projection.hpp"

namespace volfuse::render {

namespace {

constexpr double kNearMargin = 1e-3; // world units the trim needs between eye and faces

} // namespace

OccupancyBoundary::OccupancyBoundary(const Scene& scene, const std::string& owner) {
    std::vector<glm::vec3> triangles;
    union_box = Box3{glm::dvec3(std::numeric_limits<double>::infinity()),
                     glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (const SceneVolume& sv : scene.volumes) {
        first.push_back(GLint(triangles.size()));
        // A bar on stderr (a terminal) past 2^26 voxels, about a second of work.
        const Progress progress = sv.volume->voxel_count() > (std::size_t(1) << 26)
                                      ? terminal_progress(owner + ": occupancy")
                                      : Progress();
        append_occupancy_boundary(sv, compute_occupancy(sv, progress), triangles);
        count.push_back(GLsizei(triangles.size()) - first.back());
        const Box3 b = world_bounds(sv.world_from_index(), sv.volume->dims);
        union_box.lo = glm::min(union_box.lo, b.lo);
        union_box.hi = glm::max(union_box.hi, b.hi);
    }
    mesh = gl::create_position_buffer(std::move(triangles));
}

RayBounds::RayBounds(const Scene& scene, std::shared_ptr<const OccupancyBoundary> boundary,
                     const std::string& owner)
    : boundary_(std::move(boundary)), width_(scene.width), height_(scene.height) {
    const GLsizei layers = GLsizei(std::max<std::size_t>(scene.volumes.size(), 1));
    texture_ = gl::create_texture(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(texture_.id(), 1, GL_RG32F, width_, height_, layers);
    gl::check_allocation(
        {scene.source, "image.size",
         "the " + owner + " renderer's ray bounds (" + std::to_string(width_) + "x" +
             std::to_string(height_) + " RG32F, " + std::to_string(layers) +
             (layers == 1 ? " layer)" : " layers)"),
         8 * std::uint64_t(width_) * std::uint64_t(height_) * std::uint64_t(layers),
         "render a smaller image (image.size or --size)"});
    glTextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    fbo_ = gl::create_framebuffer();
    glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, texture_.id(), 0, 0);
    if (glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError(owner + ": the ray-bounds target is incomplete (RG32F needed)");
}

bool RayBounds::trim_start(const Camera& camera) const {
    const Box3& union_ = boundary_->union_box;
    // The trim by occupied faces needs every face in front of the near plane.
    if (camera.projection == Projection::Orthographic) {
        const glm::dvec3 f = camera_basis(camera).forward;
        for (int c = 0; c < 8; ++c) {
            glm::dvec3 p((c & 1) ? union_.hi.x : union_.lo.x, (c & 2) ? union_.hi.y : union_.lo.y,
                         (c & 4) ? union_.hi.z : union_.lo.z);
            if (glm::dot(p - camera.eye, f) < kNearMargin)
                return false;
        }
        return true;
    }
    return !(glm::all(glm::greaterThan(camera.eye, union_.lo - kNearMargin)) &&
             glm::all(glm::lessThan(camera.eye, union_.hi + kNearMargin)));
}

void RayBounds::draw(const Camera& camera, gl::ProgramCache& programs) {
    const bool perspective = camera.projection == Projection::Perspective;
    const OccupancyBoundary& b = *boundary_;
    const glm::mat4 view_proj =
        view_projection(camera, width_, height_, depth_range(camera, b.union_box));
    const GLuint program =
        programs.get({"raycast/ray_bounds.vert",
                      "raycast/ray_bounds.frag",
                      {std::string("PERSPECTIVE ") + (perspective ? "1" : "0")}});
    programs.use(program);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glEnable(GL_BLEND);
    glBlendEquation(GL_MIN);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    if (coverage_) {
        glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    }
    glUniformMatrix4fv(glGetUniformLocation(program, "u_view_proj"), 1, GL_FALSE,
                       glm::value_ptr(view_proj));
    glUniform3fv(glGetUniformLocation(program, "u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye)));
    glUniform3fv(glGetUniformLocation(program, "u_forward"), 1,
                 glm::value_ptr(glm::vec3(camera_basis(camera).forward)));
    glBindVertexArray(b.mesh.vao.id());
    const float far_t = std::numeric_limits<float>::max();
    const float clear[] = {far_t, far_t, 0, 0}; // no face: first t = +inf, last t = -inf
    for (std::size_t v = 0; v < b.first.size(); ++v) {
        glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, texture_.id(), 0, GLint(v));
        glClearBufferfv(GL_COLOR, 0, clear);
        glDrawArrays(GL_TRIANGLES, b.first[v], b.count[v]);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void RayBounds::attach_coverage(GLuint fbo, const std::string& owner) {
    if (!coverage_) {
        coverage_ = gl::create_texture(GL_TEXTURE_2D);
        glTextureStorage2D(coverage_.id(), 1, GL_DEPTH24_STENCIL8, width_, height_);
        glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_STENCIL_ATTACHMENT, coverage_.id(), 0);
    }
    glNamedFramebufferTexture(fbo, GL_DEPTH_STENCIL_ATTACHMENT, coverage_.id(), 0);
    if (glCheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE ||
        glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError(owner + ": the ray-bounds coverage stencil is incomplete "
                              "(DEPTH24_STENCIL8 needed)");
}

} // namespace volfuse::render
