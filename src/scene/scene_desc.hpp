// SceneDesc: a scene file as plain, validated structs, before any volume is loaded.
//
// parse_scene_desc() checks every key, type and range of docs/scene-format.md and fills these;
// build_scene() then loads the files, applies the defaults that depend on the data (window,
// camera) and makes the Scene. Each part remembers its JSON path so that errors found while
// building (a missing file, a preset that does not exist) still name where they came from.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include <volfuse/camera.hpp>
#include <volfuse/progress.hpp>
#include <volfuse/scene.hpp>
#include <volfuse/transfer_function.hpp>

#include "procedural.hpp"

namespace volfuse::scene {

struct CameraDesc {
    std::string path = "camera";
    Projection projection = Projection::Perspective;
    std::optional<glm::dvec3> eye;    // default: framing the scene's world box (build_scene)
    std::optional<glm::dvec3> target; // default: the centre of that box
    glm::dvec3 up{0.0, 0.0, 1.0};     // non-zero
    double fov_y_deg = 30.0;          // in (0, 180)
    std::optional<double> height;     // > 0; default: framing that box (build_scene)
};

struct TransferDesc {
    std::string path;                 // "volumes[i].transfer_function"
    std::string preset = "grayscale"; // used when `points` is empty
    std::vector<ControlPoint> points; // validated: s and rgba in [0, 1], in file order
    double opacity_unit = 1.0;        // > 0, world units
    bool preintegrated = false;       // renderers that can integrate segments between samples
};

struct VolumeDesc {
    std::string path;                         // "volumes[i]"
    std::string name;                         // never empty (default applied by the parser)
    std::string file;                         // as written; "procedural" for procedural ones
    std::optional<ProceduralSpec> procedural; // set exactly when file == "procedural"
    glm::dmat4 transform{1.0};                // world_from_file, affine and invertible
    std::optional<glm::dvec2> window;         // (lo, hi), hi > lo; default: the data range
    TransferDesc transfer;
    Shading shading;
    int downsample = 1;                 // box-average blocks of this many voxels per axis
    std::vector<ClipPlane> clip_planes; // the volume's own (unit normals)
};

enum class ShapeKind { Box, Cylinder, Sphere };

struct ShapeDesc {
    ShapeKind kind = ShapeKind::Box;
    glm::dvec3 size{1.0}; // box
    double radius = 1.0;  // cylinder, sphere
    double length = 1.0;  // cylinder
    int segments = 32;    // cylinder: 3..1024
    int subdivisions = 2; // sphere: 0..6
};

// The appearance of a mesh (and of the geometry made from lines, molecules, volumes).
struct Appearance {
    glm::dmat4 transform{1.0};
    glm::dvec3 color{1.0};
    bool color_given = false;
    double opacity = 1.0;
    Shading shading{true};
};

struct MeshDesc {
    std::string path;                // "meshes[i]"
    std::string name;                // never empty
    std::optional<std::string> file; // a mesh file, or
    std::optional<ShapeDesc> shape;  // a generated shape (exactly one of the two)
    Appearance look;
};

// Geometry made on the CPU at load time (DESIGN.md §1: triangles only inside renderers):
// streamlines as tubes, molecules as spheres and sticks, isosurfaces by marching cubes.
// Each becomes one or more SceneMesh entries with the common appearance keys.
struct LinesDesc {
    std::string path, name, file;
    double radius = 0.5; // tube radius, world units
    int sides = 6;
    std::size_t max_lines = 0; // 0: all; else every k-th line so that at most this many
    Appearance look;
};

enum class MoleculeStyle { Sticks, Spheres, BallAndStick, Ribbon };

struct MoleculeDesc {
    std::string path, name, file;
    MoleculeStyle style = MoleculeStyle::BallAndStick;
    double bond_radius = 0.15; // Å
    double atom_scale = 0.3;   // sphere radius = covalent radius * scale (spheres: 1)
    int subdivisions = 1;
    Appearance look; // no colour given: one mesh per element in CPK colours
};

struct IsosurfaceDesc {
    std::string path, name;
    std::string volume; // the volume's name in this scene
    double value = 0.0; // in the volume's value units
    Appearance look;
};

struct SceneDesc {
    std::string source; // the scene file name (or the name given to parse_scene)
    CameraDesc camera;
    int width = 512; // 1..kMaxImageSize
    int height = 512;
    glm::dvec4 background{0.0, 0.0, 0.0, 1.0};
    std::vector<VolumeDesc> volumes;    // at least one
    std::vector<ClipPlane> clip_planes; // top level: clip every volume
    std::vector<MeshDesc> meshes;
    std::vector<LinesDesc> lines;
    std::vector<MoleculeDesc> molecules;
    std::vector<IsosurfaceDesc> isosurfaces;
    RenderSettings render;
};

inline constexpr int kMaxImageSize = 16384;
inline constexpr int kMaxProceduralSize = 2048; // per axis (llvmpipe's 3D texture limit)
inline constexpr int kMaxDownsample = 64;

// Validates the parsed JSON document; throws InputError naming `source`, the JSON path and what
// was expected.
SceneDesc parse_scene_desc(const nlohmann::json& document, const std::string& source);

// Loads every volume (files relative to `base_dir`, each distinct file once, shared between
// the entries that name it), applies the data-dependent defaults and returns the Scene.
// `progress` goes from 0 to 1 over the loading. Throws InputError naming source and path.
Scene build_scene(const SceneDesc& desc, const std::filesystem::path& base_dir,
                  const Progress& progress);

} // namespace volfuse::scene
