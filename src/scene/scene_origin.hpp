// Where each part of a Scene came from (SceneVolume::origin, SceneMesh::origin): the keys of
// its scene-file entry that the Scene itself does not hold, so that save_scene() can write an
// entry that loads back to the same part. File paths are made absolute (against the scene
// file's folder), so the origin stays valid wherever the scene is saved.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "scene_desc.hpp"

namespace volfuse::scene {

// A JSON object: name, file (absolute, or "procedural"), procedural, downsample.
std::string volume_origin(const VolumeDesc& d, const std::filesystem::path& base_dir);

// {"list": LIST, "index": INDEX, "part": PART, "entry": {...}}: the entry's source keys
// (meshes: name, file or shape; lines: name, file, radius, sides, max_lines; molecules:
// name, file, style, bond_radius, atom_scale, subdivisions and color when given; isosurfaces:
// name, volume, value).
std::string mesh_origin(const MeshDesc& d, std::size_t index, const std::filesystem::path& base);
std::string lines_origin(const LinesDesc& d, std::size_t index, const std::filesystem::path& base);
std::string molecule_origin(const MoleculeDesc& d, std::size_t index, std::size_t part,
                            const std::filesystem::path& base);
std::string isosurface_origin(const IsosurfaceDesc& d, std::size_t index);

} // namespace volfuse::scene
