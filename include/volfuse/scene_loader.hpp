// Building a Scene from a JSON scene file, or the built-in demo scene.
//
// The JSON format is documented in docs/scene-format.md. Every key is validated;
// an unknown key, a wrong type or a value out of range throws InputError naming the
// file, the JSON path (e.g. "volumes[1].transfer_function.points[3]") and what was
// expected. Volume files are resolved relative to the scene file.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <volfuse/lines.hpp>
#include <volfuse/progress.hpp>
#include <volfuse/scene.hpp>

namespace volfuse {

// Values put in place of the scene file's before the defaults that depend on them are made
// (the default camera fits the image's aspect, docs/scene-format.md "Defaults").
struct SceneOverrides {
    int width = 0; // image.size when both are > 0 (each at most 16384), else the file's
    int height = 0;
    // Data given in memory (the Python bindings): a volume's, mesh's or lines entry's "file"
    // equal to a key takes that value instead of reading a file.
    std::map<std::string, std::shared_ptr<const Volume>> volumes;
    std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes;
    std::map<std::string, std::shared_ptr<const LineSet>> lines;
};

Scene load_scene(const std::filesystem::path& path, const Progress& progress = {},
                 const SceneOverrides& overrides = {});
Scene parse_scene(const std::string& json_text, const std::filesystem::path& base_dir,
                  const std::string& source_name, const Progress& progress = {},
                  const SceneOverrides& overrides = {});

// The embedded default scene, built procedurally (no files): at least two overlapping,
// differently oriented volumes of different resolution.
Scene demo_scene();

} // namespace volfuse
