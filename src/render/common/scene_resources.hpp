// What the GL renderers of one scene share (include/volfuse/renderer.hpp): its volumes on
// the GPU, that is the residency plan (ResidentScene) and the atlases with their page
// tables (VolumeAtlas), and, made when a renderer first asks, its BSP cells and the
// boundary of its occupied bricks (RayBounds).
//
// A renderer takes them for its own scene when that scene differs from the one they were
// made for only in what they do not depend on (serves()): the renderer, render.step, the
// image size, the camera, the background and the settings of one renderer (oracle,
// adaptive, abuffer, shader scheme, pre-integration). Everything a renderer derives from
// those (transfer-function tables, targets, programs) stays its own.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <volfuse/renderer.hpp>
#include <volfuse/scene.hpp>

#include "fusion/scene_cells.hpp"
#include "render/common/ray_bounds.hpp"
#include "render/common/resident_scene.hpp"
#include "render/common/volume_atlas.hpp"

namespace volfuse {

class SceneResources {
public:
    // Plans and uploads `scene`'s volumes; errors name `who`, the renderer that asked.
    SceneResources(const Scene& scene, const char* who);
    SceneResources(const SceneResources&) = delete;
    SceneResources& operator=(const SceneResources&) = delete;

    // Empty when these can draw `scene`, else the first thing that differs ("volumes[1]:
    // transform", "render.brick_size", ...).
    std::string mismatch(const Scene& scene) const;

    const Scene& scene() const { return scene_; }
    const render::ResidentScene& resident() const { return resident_; }
    const render::VolumeAtlas& atlas() const { return atlas_; }
    // The BSP cells of the scene (render.bsp), built on the first call.
    const fusion::SceneCells& cells();
    // The occupied-brick boundary of its volumes (RayBounds), made on the first call;
    // `who` names the renderer in its progress bar.
    const render::OccupancyBoundary& occupancy_boundary(const char* who);
    // Before a frame: VolumeAtlas::follow_camera; returns the bricks uploaded.
    std::uint64_t follow_camera(const Camera& camera) {
        return atlas_.follow_camera(resident_, camera);
    }
    double setup_ms() const { return setup_ms_; } // the plan and the uploads, in set_scene

private:
    Scene scene_; // a copy (volumes and meshes are shared): the plan reads it while it lives
    render::ResidentScene resident_;
    render::VolumeAtlas atlas_;
    std::optional<fusion::SceneCells> cells_;
    std::optional<render::OccupancyBoundary> boundary_;
    double setup_ms_ = 0.0;
};

namespace render {

// `shared` when given (throws std::logic_error, a caller's bug, when it cannot draw
// `scene`), else new resources for it.
std::shared_ptr<SceneResources>
take_resources(const Scene& scene, std::shared_ptr<SceneResources> shared, const char* who);

} // namespace render
} // namespace volfuse
