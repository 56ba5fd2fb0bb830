// Writing a Scene back to a scene file (docs/scene-format.md) that load_scene() reads as the
// same Scene: the camera, image, every volume's placement, window, transfer function (as
// points), shading and clip planes, every mesh's placement, colour, opacity and shading, and
// the render settings, as the Scene holds them (edits made to it included); where each volume
// and mesh came from (its file, procedural spec, shape, lines, molecule or isosurface) from
// its `origin` (scene.hpp). Top-level clip planes are written into each volume's own.
#pragma once

#include <filesystem>
#include <string>

#include <volfuse/scene.hpp>

namespace volfuse {

// The scene file's JSON text for a file in `dir` (file paths are written relative to it).
// Throws InputError when a part has no origin (made in code or given in memory, not loaded
// from a file) or an isosurface
// names a volume the scene no longer has.
std::string scene_json(const Scene& scene, const std::filesystem::path& dir);

// Writes scene_json() to `path` through a temporary file renamed into place; throws
// InputError naming the file when it cannot be written.
void save_scene(const Scene& scene, const std::filesystem::path& path);

} // namespace volfuse
