// Building a Scene from a JSON scene file, or the built-in demo scene.
//
// The JSON format is documented in docs/scene-format.md. Every key is validated;
// an unknown key, a wrong type or a value out of range throws InputError naming the
// file, the JSON path (e.g. "volumes[1].transfer_function.points[3]") and what was
// expected. Volume files are resolved relative to the scene file.
#pragma once

#include <filesystem>
#include <string>

#include <volfuse/progress.hpp>
#include <volfuse/scene.hpp>

namespace volfuse {

Scene load_scene(const std::filesystem::path& path, const Progress& progress = {});
Scene parse_scene(const std::string& json_text, const std::filesystem::path& base_dir,
                  const std::string& source_name, const Progress& progress = {});

// The embedded default scene, built procedurally (no files): at least two overlapping,
// differently oriented volumes of different resolution.
Scene demo_scene();

} // namespace volfuse
