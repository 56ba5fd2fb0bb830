// Per-pixel ray bounds for empty-space skipping, shared by the raycasters: the outer
// boundary of each volume's occupied bricks (occupancy.hpp) rasterised into that volume's
// layer of an RG32F 2D array texture with MIN blending of (t, -t), so red ends as the
// first occupied t of the pixel's ray in that volume and green as minus the last
// (shaders/raycast/ray_bounds.*). t is the distance from the eye (perspective) or the
// eye plane (orthographic), as on the global sampling grid. A volume's layer bounds the
// samples where it can contribute; the union of layers bounds the whole scene's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/scene.hpp>

#include "gl/objects.hpp"
#include "gl/program.hpp"

namespace volfuse::render {

// The outer boundary of each volume's occupied bricks in one triangle buffer, and the
// union of the volumes' boxes: what RayBounds draws, made once per scene's uploads
// (SceneResources).
struct OccupancyBoundary {
    OccupancyBoundary(const Scene& scene, const std::string& owner);
    gl::PositionBuffer mesh;  // every volume's boundary triangles
    std::vector<GLint> first; // per volume: its triangles in mesh
    std::vector<GLsizei> count;
    Box3 union_box;
};

class RayBounds {
public:
    RayBounds() = default;
    // A target of the scene's image size for `boundary` (made for the same volumes and
    // transfer functions).
    RayBounds(const Scene& scene, std::shared_ptr<const OccupancyBoundary> boundary,
              const std::string& owner);

    // Draws the bounds for `camera`, and once a coverage stencil is attached, stencil 1
    // where any volume's boundary covers a pixel (0 elsewhere, where no ray meets an
    // occupied brick); leaves blending and the stencil test off and the framebuffer unbound.
    void draw(const Camera& camera, gl::ProgramCache& programs);
    // Makes the coverage stencil (on first use) and attaches it to `fbo` (of the scene's
    // image size), so that a pass with glStencilFunc(GL_EQUAL, 1, 0xff) shades only the
    // pixels whose rays meet an occupied brick: llvmpipe then skips whole groups of pixels
    // outside, where a test in the shader would still run the march's code, masked.
    // `owner` names the renderer in the error when the target is incomplete.
    void attach_coverage(GLuint fbo, const std::string& owner);
    GLuint texture() const { return texture_.id(); } // GL_TEXTURE_2D_ARRAY, layer = volume
    // False when the eye is so near the volumes that faces behind the near plane would be
    // lost: then only the far bound may be used.
    bool trim_start(const Camera& camera) const;

private:
    gl::Texture texture_;
    gl::Texture coverage_; // DEPTH24_STENCIL8, made by attach_coverage: the covered pixels
    gl::Framebuffer fbo_;
    std::shared_ptr<const OccupancyBoundary> boundary_;
    int width_ = 0, height_ = 0;
};

} // namespace volfuse::render
