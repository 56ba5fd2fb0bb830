// The scene the viewer shows and the user's edits to it: per volume visibility, an opacity
// factor, its value window and transfer-function points; per mesh visibility, opacity and
// colour. edited() is the Scene the renderers get: the loaded one with the edits applied and
// hidden objects left out (voxels and triangles are shared, not copied).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <volfuse/scene.hpp>
#include <volfuse/transfer_function.hpp>

namespace volfuse::viewer {

struct VolumeEdit {
    bool visible = true;
    double opacity = 1.0; // multiplies every control point's alpha (clamped to 1)
    double window_lo = 0.0, window_hi = 1.0;
    std::vector<ControlPoint> points; // the transfer function, sorted by s
    double opacity_unit = 1.0;
};

struct MeshEdit {
    bool visible = true;
    double opacity = 1.0;
    glm::dvec3 color{1.0};
};

class SceneState {
public:
    // Loads a scene file (`path` "demo": the built-in demo scene) at `width` x `height` when
    // both > 0. Throws InputError (the loader's message) for a bad file.
    static SceneState load(const std::string& path, int width, int height);

    const Scene& loaded() const { return *loaded_; }
    const std::string& path() const { return path_; }

    std::vector<VolumeEdit> volumes; // one per loaded().volumes
    std::vector<MeshEdit> meshes;    // one per loaded().meshes

    // Call after changing `volumes` or `meshes`.
    void changed() { edited_.reset(); }
    // The scene with the edits applied, made again after changed(); `camera` as loaded.
    std::shared_ptr<const Scene> edited();

private:
    std::shared_ptr<const Scene> loaded_;
    std::shared_ptr<const Scene> edited_;
    std::string path_;
};

// Voxel counts of `volume` in `bins` equal bins over [lo, hi] (values outside left out), from
// at most about 2 million voxels taken at an even stride.
std::vector<double> value_histogram(const Volume& volume, double lo, double hi, int bins);

} // namespace volfuse::viewer
