// The scene every renderer reads: world-space volumes with their transfer
// functions and clip planes, meshes, the camera, the image and the render settings. Built from a
// JSON scene file by load_scene() (scene_loader.hpp) or procedurally (demo_scene()). Renderers
// never see the JSON.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/mesh.hpp>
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

    bool operator==(const Shading&) const = default;
};

// A half-space that clips a volume: the points p with dot(p - point, normal) >= 0 are
// kept (the normal points into the kept side). World space.
struct ClipPlane {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0}; // unit length

    bool operator==(const ClipPlane&) const = default;

    // Signed distance of p, world units: >= 0 on the kept side.
    double distance(const glm::dvec3& p) const { return glm::dot(p - point, normal); }
};

struct SceneVolume {
    std::string name;                     // for messages and statistics
    std::shared_ptr<const Volume> volume; // never null in a loaded scene
    glm::dmat4 transform{1.0};            // scene placement: world_from_file
    double window_lo = 0.0;               // value window: s = clamp((v - lo) / (hi - lo), 0, 1)
    double window_hi = 1.0;               // hi > lo
    TransferFunction tf;
    // Integrate the TF over each segment between samples (transfer/preintegration.hpp)
    // where the renderer can (raycast, a lone volume), instead of point samples.
    bool preintegrated = false;
    Shading shading;
    // The volume contributes only where every one of these keeps the point (the scene
    // file's top-level clip planes are folded in here, followed by the volume's own).
    std::vector<ClipPlane> clip_planes;
    // Where the voxels came from, for save_scene() (scene_writer.hpp): the scene-file entry
    // this volume was made from as a JSON object, with only the keys the Scene does not hold
    // (name, file with an absolute path or "procedural", procedural, downsample). Empty for
    // a volume made in code; such a scene cannot be saved.
    std::string origin{}; // (a default, so aggregate initialisers may leave it out)

    glm::dmat4 world_from_index() const { return transform * volume->world_from_index; }
    // s for a raw voxel value under the window.
    double normalize(double value) const {
        double s = (value - window_lo) / (window_hi - window_lo);
        return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    }
};

// A surface in the scene (DESIGN.md §1 "Geometry"): each crossing of a ray adds the
// shaded colour with the material opacity at its depth. Shading uses the triangle's
// flat (geometric) normal, two-sided, with the same headlight as volumes.
struct SceneMesh {
    std::string name;
    std::shared_ptr<const TriangleMesh> mesh; // never null in a loaded scene
    glm::dmat4 transform{1.0};                // world_from_model
    glm::dvec3 color{1.0};                    // linear rgb in [0, 1]
    double opacity = 1.0;                     // in [0, 1]; 1 is opaque and ends rays
    Shading shading{true};
    // Where the triangles came from, for save_scene(): {"list": "meshes", "lines",
    // "molecules" or "isosurfaces", "index": the entry, "part": this mesh among those the
    // entry made (molecules make one per element), "entry": the keys the Scene does not hold,
    // file paths absolute}, as JSON text. Empty for a mesh made in code.
    std::string origin{}; // (a default, so aggregate initialisers may leave it out)

    // World-space position of vertex v.
    glm::dvec3 world_position(std::uint32_t v) const {
        return glm::dvec3(transform * glm::dvec4(mesh->positions[v], 1.0));
    }
};

// Plane selection of the BSP fusion tree (thesis 002 §3.1.3).
enum class BspScheme {
    Fast,              // the first open face that separates two fragments
    MinimumComplexity, // the face plane splitting fewest and separating most fragments
};

// Shader instantiation of the cell renderers (thesis 002 §3.2.4).
enum class ShaderScheme {
    PerCount,       // one variant per number of volumes in a cell
    PerCombination, // one variant per exact set of volumes
};

// The A-buffer's resolve (seed 003): pixels are grouped by depth complexity, each group
// resolved with a local array of one of `arrays` entries (ppAO: the smallest that holds
// the pixel's fragments); with `paging`, pixels deeper than the largest are resolved page
// by page in depth order (ppDP), else their fragments beyond the array are dropped (the
// fixed-array configurations the paper compares with).
struct ABufferSettings {
    std::vector<int> arrays{8, 16, 32, 64}; // increasing, each 1..kMaxABufferArray
    bool paging = true;
    std::size_t initial_pool = 0; // fragments to reserve at first; 0: 4 per pixel
};

inline constexpr int kMaxABufferArray = 256;

// How the GL renderers get a shaded volume's gradient (DESIGN.md §1: central differences
// of s one voxel apart). The two agree: the central difference of the trilinear field is the
// trilinear interpolation of the voxels' central differences, which Precomputed stores in a
// gradient brick beside each value brick (one fetch instead of six, four times the memory
// of a 16-bit value brick).
enum class GradientMode {
    Precomputed,        // one RGBA16 snorm fetch
    CentralDifferences, // six fetches of the value brick
};

enum class OracleMode { None, Minimum, Data, Depth };

struct RenderSettings {
    // A name make_renderer() knows; empty: the scene names none, and the CLI takes
    // default_renderer() (include/volfuse/renderer.hpp).
    std::string renderer;
    double step = 0.5;               // sampling distance along rays, world units
    bool early_termination = true;   // stop a ray at accumulated opacity >= 0.99
    BspScheme bsp = BspScheme::Fast; // cell renderers only
    ShaderScheme shaders = ShaderScheme::PerCombination; // cell renderers only
    ABufferSettings abuffer;                             // the abuffer renderer only
    // Core voxels per brick edge on the GPU (each brick stores an apron of 3 more voxels
    // along each axis): 0 (auto) keeps a volume whole where it fits the driver's 3D
    // texture limit and bricks it at sampling::kDefaultBrickSize where it does not.
    int brick_size = 0;
    GradientMode gradients = GradientMode::Precomputed; // shaded volumes only
    // Bytes the GL renderers' volumes may take on the GPU; 0: three quarters of the
    // device's dedicated memory where the driver reports it, else kDefaultGpuMemory. Bricks
    // that do not fit are drawn from coarser levels of their 2x2x2 box-average pyramids.
    std::uint64_t gpu_memory = 0;
    // The sampling-distance oracle (sampling/oracle.hpp) for renderers that can vary their
    // step: none (every step), minimum (the oracle that always answers one step), data, with
    // its opacity-gradient threshold per voxel, or depth: steps growing with the distance from
    // the eye, from 1 at the front of the volume's box to 2^kOracleLmax at its back (seed
    // 001 §4.2.1, cut planes denser near the eye; no set-up, nothing computed from the data).
    OracleMode oracle = OracleMode::None;
    double oracle_threshold = 0.01;
    // The adaptive renderer (seed 000): its longest sampling distance, 2^adaptive_lmax base
    // steps, and its image pyramid's levels less one (0: plain pre-integrated slicing).
    int adaptive_lmax = 3;
};

// The adaptive renderer's tiles are 2^lmax pixels a side (at least 8), each pixel's state in
// shared memory: lmax 5's 32x32 would need 67 KB, past llvmpipe's 32 KB and most GPUs' 48 KB.
inline constexpr int kMaxAdaptiveLmax = 4;

// The longest step the oracle gives: 2^kOracleLmax steps of RenderSettings::step.
inline constexpr int kOracleLmax = 3;

inline constexpr int kMinBrickSize = 8;
inline constexpr std::uint64_t kDefaultGpuMemory = std::uint64_t(4) << 30;

inline constexpr double kEarlyTerminationAlpha = 0.99;

struct Scene {
    Camera camera;
    int width = 512;
    int height = 512;
    glm::dvec4 background{0.0, 0.0, 0.0, 1.0}; // composited under the image at the end
    std::vector<SceneVolume> volumes;
    std::vector<SceneMesh> meshes;
    RenderSettings render;
    std::string source; // scene file path or "demo"
};

} // namespace volfuse
