// save_scene(): a Scene as a scene file (scene_writer.hpp). Each volume and mesh entry starts
// from its origin (the keys the Scene does not hold) and gets every key the Scene does hold,
// written in full (no defaults left to the loader), so that loading the file gives the same
// values. Doubles are written with every digit that reads back to the same value.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include <volfuse/error.hpp>
#include <volfuse/scene_writer.hpp>

namespace volfuse {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json vec3(const glm::dvec3& v) {
    return Json::array({v.x, v.y, v.z});
}

Json matrix(const glm::dmat4& m) {
    Json a = Json::array();
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            a.push_back(m[col][row]);
    return a;
}

Json shading(const Shading& s) {
    return Json{{"enabled", s.enabled},
                {"ambient", s.ambient},
                {"diffuse", s.diffuse},
                {"specular", s.specular},
                {"shininess", s.shininess}};
}

// An absolute path as the scene in `dir` should name it: relative where it shares a root.
std::string relative_file(const std::string& file, const fs::path& dir) {
    const fs::path path(file);
    if (!path.is_absolute() || dir.empty())
        return file;
    std::error_code ec;
    const fs::path base = fs::absolute(dir, ec);
    if (ec)
        return file;
    const fs::path rel = path.lexically_relative(base.lexically_normal());
    return rel.empty() ? file : rel.string();
}

Json parse_origin(const std::string& origin, const std::string& name, const char* kind) {
    if (origin.empty())
        throw InputError("", std::string("cannot save the scene: ") + kind + " \"" + name +
                                 "\" was made in code or given in memory, not loaded from a file");
    return Json::parse(origin);
}

Json camera(const Camera& c) {
    return Json{
        {"projection", c.projection == Projection::Orthographic ? "orthographic" : "perspective"},
        {"eye", vec3(c.eye)},
        {"target", vec3(c.target)},
        {"up", vec3(c.up)},
        {"fov", c.fov_y_deg},
        {"height", c.height}};
}

Json volume(const SceneVolume& v, const fs::path& dir) {
    Json o = parse_origin(v.origin, v.name, "volume");
    o["name"] = v.name;
    if (o["file"] != "procedural")
        o["file"] = relative_file(o["file"].get<std::string>(), dir);
    else if (o["procedural"].contains("molecule"))
        o["procedural"]["molecule"] =
            relative_file(o["procedural"]["molecule"].get<std::string>(), dir);
    o["transform"] = matrix(v.transform);
    o["window"] = Json::array({v.window_lo, v.window_hi});
    Json points = Json::array();
    for (const ControlPoint& p : v.tf.points())
        points.push_back(Json::array({p.s, p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}));
    o["transfer_function"] = Json{{"points", std::move(points)},
                                  {"opacity_unit", v.tf.opacity_unit()},
                                  {"preintegrated", v.preintegrated}};
    o["shading"] = shading(v.shading);
    Json planes = Json::array();
    for (const ClipPlane& c : v.clip_planes)
        planes.push_back(Json{{"point", vec3(c.point)}, {"normal", vec3(c.normal)}});
    o["clip_planes"] = std::move(planes);
    return o;
}

// The scene-file entry of a mesh (the first part of an entry that made several).
Json mesh(const SceneMesh& m, const Json& origin, const fs::path& dir) {
    Json o = origin["entry"];
    const std::string list = origin["list"];
    if (o.contains("file"))
        o["file"] = relative_file(o["file"].get<std::string>(), dir);
    if (list != "isosurfaces") // an isosurface sits where its volume is
        o["transform"] = matrix(m.transform);
    // A molecule coloured per element keeps its CPK colours (no "color" in its origin).
    if (list != "molecules" || o.contains("color"))
        o["color"] = vec3(m.color);
    o["opacity"] = m.opacity;
    o["shading"] = shading(m.shading);
    return o;
}

Json render(const RenderSettings& r) {
    Json o;
    if (!r.renderer.empty())
        o["renderer"] = r.renderer;
    o["step"] = r.step;
    o["early_termination"] = r.early_termination;
    o["bsp"] = r.bsp == BspScheme::Fast ? "fast" : "minimum-complexity";
    o["shaders"] = r.shaders == ShaderScheme::PerCount ? "per-count" : "per-combination";
    Json abuffer{{"arrays", r.abuffer.arrays}, {"paging", r.abuffer.paging}};
    if (r.abuffer.initial_pool > 0)
        abuffer["initial_pool"] = r.abuffer.initial_pool;
    o["abuffer"] = std::move(abuffer);
    o["brick_size"] = r.brick_size;
    o["gradients"] =
        r.gradients == GradientMode::Precomputed ? "precomputed" : "central-differences";
    if (r.gpu_memory > 0) // MiB; bytes / 2^20 is exact in a double
        o["gpu_memory"] = double(r.gpu_memory) / double(1 << 20);
    o["oracle"] = r.oracle == OracleMode::None      ? "none"
                  : r.oracle == OracleMode::Minimum ? "minimum"
                  : r.oracle == OracleMode::Data    ? "data"
                                                    : "depth";
    o["oracle_threshold"] = r.oracle_threshold;
    o["adaptive"] = Json{{"lmax", r.adaptive_lmax}};
    return o;
}

} // namespace

std::string scene_json(const Scene& scene, const fs::path& dir) {
    Json doc;
    doc["camera"] = camera(scene.camera);
    doc["image"] = Json{{"size", Json::array({scene.width, scene.height})},
                        {"background", Json::array({scene.background.r, scene.background.g,
                                                    scene.background.b, scene.background.a})}};
    Json volumes = Json::array();
    std::set<std::string> names;
    for (const SceneVolume& v : scene.volumes) {
        volumes.push_back(volume(v, dir));
        names.insert(v.name);
    }
    doc["volumes"] = std::move(volumes);
    // Each origin entry once, at its first part, in the loader's list order.
    std::map<std::string, Json> lists;
    std::set<std::pair<std::string, int>> written;
    for (const SceneMesh& m : scene.meshes) {
        const Json origin = parse_origin(m.origin, m.name, "mesh");
        const std::string list = origin["list"];
        if (!written.insert({list, origin["index"].get<int>()}).second)
            continue;
        if (list == "isosurfaces" && !names.count(origin["entry"]["volume"].get<std::string>()))
            throw InputError("", "cannot save the scene: isosurface \"" + m.name +
                                     "\" is made from volume \"" +
                                     origin["entry"]["volume"].get<std::string>() +
                                     "\", which the scene no longer has");
        lists[list].push_back(mesh(m, origin, dir));
    }
    for (const char* list : {"meshes", "lines", "molecules", "isosurfaces"})
        if (lists.count(list))
            doc[list] = std::move(lists[list]);
    doc["render"] = render(scene.render);
    return doc.dump(2) + "\n";
}

void save_scene(const Scene& scene, const fs::path& path) {
    const std::string text = scene_json(scene, path.parent_path());
    const fs::path temporary = path.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
            throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
        out << text;
        out.close();
        if (!out) {
            std::error_code ec;
            fs::remove(temporary, ec);
            throw InputError(path.string(), "cannot write");
        }
    }
    std::error_code ec;
    fs::rename(temporary, path, ec);
    if (ec) {
        fs::remove(temporary, ec);
        throw InputError(path.string(), "cannot write: " + ec.message());
    }
}

} // namespace volfuse
