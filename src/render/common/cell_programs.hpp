// What the two cell renderers (cell raycasting, cell slicing) share: the BSP of the
// scene, the volumes and TFs on the GPU, and the shader variants of
// shaders/cells/cell_volumes.glsl instantiated per cell (thesis 002 §3.2.4) with the
// uniforms they read.
//
// Bindings: render/common/bindings.hpp (the TFs, the volume atlases and their parameters
// are bound once per frame; a cell changes only which volumes its slots name).
#pragma once

#include <glm/glm.hpp>
#include <set>
#include <string>
#include <vector>

#include <volfuse/scene.hpp>

#include "fusion/scene_cells.hpp"
#include "gl/objects.hpp"
#include "gl/program.hpp"
#include "render/common/gpu_volume.hpp"
#include "render/common/scene_resources.hpp"

namespace volfuse::render {

class CellScene {
public:
    // Takes the BSP (scene.render.bsp) and the volumes from `shared` (or makes them when it
    // is null) and uploads the TFs. Throws InputError naming the scene (and `who`, the
    // renderer) for too many volumes or a mesh that is not closed and convex.
    CellScene(const Scene& scene, std::shared_ptr<SceneResources> shared, const char* who);

    const Scene& scene() const { return *scene_; }
    const std::shared_ptr<SceneResources>& resources() const { return resources_; }
    const fusion::SceneCells& cells() const { return *cells_; }
    const VolumeAtlas& volumes() const { return resources_->atlas(); }

    // The defines of the variant for `cell` under the scene's shader scheme (the per-count
    // scheme gives every cell of n volumes the same ones), followed by
    // `extra` (the renderer's own switches).
    std::vector<std::string> cell_defines(const fusion::Cell& cell,
                                          const std::vector<std::string>& extra) const;

    // Binds the TF textures and the volume atlases.
    void bind_textures() const;
    // Sets the scene-wide uniforms of `program` (mesh materials) once per frame (after
    // begin_frame); true when it did (the program's first use this frame).
    bool prepare_program(GLuint program);
    // For the per-count scheme, sets the slots' volumes (u_cell_volume) of the cell. Call
    // after prepare_program.
    void set_cell_uniforms(GLuint program, const fusion::Cell& cell) const;
    // Before each frame: the bricks for `camera` (VolumeAtlas::follow_camera); returns the
    // bricks uploaded.
    std::uint64_t begin_frame(const Camera& camera) {
        prepared_.clear();
        return resources_->follow_camera(camera);
    }

private:
    const Scene* scene_;
    std::shared_ptr<SceneResources> resources_;
    const fusion::SceneCells* cells_; // resources_'
    gl::Texture tf_, tf_step_;
    std::set<GLuint> prepared_;
};

} // namespace volfuse::render
