// The scene every renderer reads: world-space volumes with their transfer
// functions, the camera, the image and the render settings. Built from a JSON
// scene file by load_scene() (scene_loader.hpp) or procedurally (demo_scene()).
// Renderers never see the JSON.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/transfer_function.hpp>
#include <volfuse/volume.hpp>

namespace volfuse {

// Blinn-Phong gradient shading of one volume (DESIGN.md §1, shading.hpp has the formula).
struct Shading {
    bool enabled = false;
    double ambient = 0.3;
    double diffuse = 0.7;
    double specular = 0.3;
    double shininess = 32.0;
};

struct SceneVolume {
    std::string name;                     // for messages and statistics
    std::shared_ptr<const Volume> volume; // never null in a loaded scene
    glm::dmat4 transform{1.0};            // scene placement: world_from_file
    double window_lo = 0.0;               // value window: s = clamp((v - lo) / (hi - lo), 0, 1)
    double window_hi = 1.0;               // hi > lo
    TransferFunction tf;
    Shading shading;

    glm::dmat4 world_from_index() const { return transform * volume->world_from_index; }
    // s for a raw voxel value under the window.
    double normalize(double value) const {
        double s = (value - window_lo) / (window_hi - window_lo);
        return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    }
};

struct RenderSettings {
    std::string renderer = "raycast"; // "raycast" or "reference"
    double step = 0.5;                // sampling distance along rays, world units
    bool early_termination = true;    // stop a ray at accumulated opacity >= 0.99
};

inline constexpr double kEarlyTerminationAlpha = 0.99;

struct Scene {
    Camera camera;
    int width = 512;
    int height = 512;
    glm::dvec4 background{0.0, 0.0, 0.0, 1.0}; // composited under the image at the end
    std::vector<SceneVolume> volumes;
    RenderSettings render;
    std::string source; // scene file path or "demo"
};

} // namespace volfuse
