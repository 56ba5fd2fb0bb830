// Helpers the volfuse subcommands share: image-size parsing, the renderer-name check, loading the
// scene (or the demo) with the command-line overrides and setting up its renderer, the statistics
// JSON, and atomically written text files.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>

#include <volfuse/error.hpp>
#include <volfuse/progress.hpp>
#include <volfuse/renderer.hpp>
#include <volfuse/scene_loader.hpp>

#include "commands.hpp"

namespace volfuse::cli {

namespace {

constexpr int kMaxSize = 16384;

std::string joined_renderer_names() {
    std::string known;
    for (const std::string& n : renderer_names())
        known += (known.empty() ? "" : ", ") + n;
    return known;
}

} // namespace

std::optional<ImageSize> parse_size(const std::string& text) {
    const std::size_t x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size() ||
        text.find_first_not_of("0123456789x") != std::string::npos ||
        text.find('x', x + 1) != std::string::npos || x > 5 || text.size() - x - 1 > 5)
        return std::nullopt;
    const ImageSize size{std::stoi(text.substr(0, x)), std::stoi(text.substr(x + 1))};
    if (size.width < 1 || size.width > kMaxSize || size.height < 1 || size.height > kMaxSize)
        return std::nullopt;
    return size;
}

CLI::Validator size_validator() {
    return CLI::Validator(
        [](std::string& text) {
            return parse_size(text) ? std::string()
                                    : "expected WxH with W and H in 1..16384, got '" + text + "'";
        },
        "WxH");
}

CLI::Validator renderer_validator() {
    return CLI::Validator(
        [](std::string& name) {
            const std::vector<std::string> names = renderer_names();
            if (std::find(names.begin(), names.end(), name) != names.end())
                return std::string();
            return "unknown renderer '" + name + "' (known: " + joined_renderer_names() + ")";
        },
        "{" + joined_renderer_names() + "}");
}

std::string example(const std::string& command_lines) {
    std::string text = "Example:\n";
    std::size_t start = 0;
    while (start < command_lines.size()) {
        const std::size_t end = std::min(command_lines.find('\n', start), command_lines.size());
        text += "  " + command_lines.substr(start, end - start) + "\n";
        start = end + 1;
    }
    return text;
}

Scene load_cli_scene(const std::string& scene_path, bool demo, const std::string& renderer,
                     const std::string& size, double& load_ms) {
    if (demo == !scene_path.empty())
        throw UsageError(demo ? "give either SCENE or --demo, not both"
                              : "give a SCENE file or --demo");
    SceneOverrides overrides; // --size before the defaults: the default camera fits its aspect
    if (!size.empty()) {
        const std::optional<ImageSize> s = parse_size(size); // checked by size_validator()
        overrides.width = s->width;
        overrides.height = s->height;
    }
    const auto start = std::chrono::steady_clock::now();
    Scene scene =
        demo ? demo_scene() : load_scene(scene_path, terminal_progress("loading"), overrides);
    load_ms = elapsed_ms(start);
    if (demo && !size.empty()) { // the demo's camera is given: only the image changes
        scene.width = overrides.width;
        scene.height = overrides.height;
    }
    if (!renderer.empty()) {
        scene.render.renderer = renderer;
    } else if (scene.render.renderer.empty()) {
        scene.render.renderer = default_renderer(scene);
        std::cerr << "volfuse: renderer " << scene.render.renderer
                  << " (the scene names none: the fastest that draws "
                  << (scene.meshes.empty()    ? "its volumes"
                      : scene.volumes.empty() ? "its meshes"
                                              : "its volumes and meshes")
                  << "; --renderer or render.renderer picks another)\n";
    } else {
        const std::vector<std::string> names = renderer_names();
        if (std::find(names.begin(), names.end(), scene.render.renderer) == names.end())
            throw InputError(scene.source, "render.renderer: unknown renderer '" +
                                               scene.render.renderer +
                                               "' (known: " + joined_renderer_names() + ")");
    }
    return scene;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
        .count();
}

PreparedScene prepare_scene(const std::string& scene_path, bool demo, const std::string& renderer,
                            const std::string& size) {
    PreparedScene p;
    p.scene = load_cli_scene(scene_path, demo, renderer, size, p.load_ms);
    p.renderer = make_renderer(p.scene.render.renderer);
    const auto setup_start = std::chrono::steady_clock::now();
    p.renderer->set_scene(p.scene);
    p.setup_ms = elapsed_ms(setup_start);
    return p;
}

std::string gl_device_of(const Renderer& renderer) {
    return renderer.name() == "reference" ? std::string() : gl_device();
}

nlohmann::ordered_json run_stats_json(const Scene& scene, const Renderer& renderer,
                                      const nlohmann::ordered_json& rest) {
    nlohmann::ordered_json j = {
        {"scene", scene.source},
        {"renderer", std::string(renderer.name())},
        {"width", scene.width},
        {"height", scene.height},
    };
    if (const std::string device = gl_device_of(renderer); !device.empty())
        j["gl_device"] = device;
    for (const auto& [key, value] : rest.items())
        j[key] = value;
    return j;
}

PendingTextFile::PendingTextFile(std::filesystem::path path, const std::string& text)
    : path_(std::move(path)) {
    const std::filesystem::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
    std::string temp_name = ".";
    temp_name += path_.filename().string();
    temp_name += ".XXXXXX";
    std::string temp = (dir / temp_name).string();
    const int fd = ::mkstemp(temp.data());
    if (fd < 0)
        throw InputError(path_.string(),
                         "cannot create a file in " + dir.string() + ": " + std::strerror(errno));
    temp_ = temp;
    ::fchmod(fd, 0644);
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n <= 0) {
            const std::string reason = std::strerror(errno);
            ::close(fd);
            std::remove(temp_.c_str());
            throw InputError(path_.string(), "cannot write: " + reason);
        }
        done += std::size_t(n);
    }
    if (::close(fd) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temp_.c_str());
        throw InputError(path_.string(), "cannot write: " + reason);
    }
}

PendingTextFile::~PendingTextFile() {
    if (!committed_)
        std::remove(temp_.c_str());
}

void PendingTextFile::commit() {
    std::error_code ec;
    std::filesystem::rename(temp_, path_, ec);
    if (ec)
        throw InputError(path_.string(),
                         "cannot rename " + temp_.string() + " into place: " + ec.message());
    committed_ = true;
}

} // namespace volfuse::cli
