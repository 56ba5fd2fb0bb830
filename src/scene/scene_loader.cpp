// The public entry points of scene_loader.hpp: read the file, parse the JSON strictly, validate
// it into a SceneDesc, build the Scene.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <volfuse/error.hpp>
#include <volfuse/scene_loader.hpp>

#include "json_reader.hpp"
#include "scene_desc.hpp"

namespace volfuse {

Scene load_scene(const std::filesystem::path& path, const Progress& progress,
                 const SceneOverrides& overrides) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path.string(), "is a directory, expected a scene file (JSON)");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw InputError(path.string(), "cannot read");
    return parse_scene(text.str(), path.parent_path(), path.string(), progress, overrides);
}

Scene parse_scene(const std::string& json_text, const std::filesystem::path& base_dir,
                  const std::string& source_name, const Progress& progress,
                  const SceneOverrides& overrides) {
    const nlohmann::json document = scene::parse_json_text(json_text, source_name);
    scene::SceneDesc desc = scene::parse_scene_desc(document, source_name);
    if (overrides.width > 0 && overrides.height > 0) {
        if (overrides.width > scene::kMaxImageSize || overrides.height > scene::kMaxImageSize)
            throw std::invalid_argument("parse_scene(): image size override over " +
                                        std::to_string(scene::kMaxImageSize));
        desc.width = overrides.width;
        desc.height = overrides.height;
    }
    return scene::build_scene(desc, base_dir, progress);
}

} // namespace volfuse
