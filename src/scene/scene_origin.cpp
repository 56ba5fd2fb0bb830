// The origin of each scene part as JSON text (scene_origin.hpp).
#include "scene_origin.hpp"

#include <nlohmann/json.hpp>

namespace volfuse::scene {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// `file` as build_scene() resolves it, made absolute and normal, as a string.
std::string absolute_file(const std::string& file, const fs::path& base_dir) {
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : base_dir / file;
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec);
    return (ec ? path : absolute).lexically_normal().string();
}

Json vec3(const glm::dvec3& v) {
    return Json::array({v.x, v.y, v.z});
}

std::string wrap(const char* list, std::size_t index, std::size_t part, Json entry) {
    Json o;
    o["list"] = list;
    o["index"] = index;
    o["part"] = part;
    o["entry"] = std::move(entry);
    return o.dump();
}

const char* style_name(MoleculeStyle style) {
    switch (style) {
    case MoleculeStyle::Sticks:
        return "sticks";
    case MoleculeStyle::Spheres:
        return "spheres";
    case MoleculeStyle::BallAndStick:
        return "ball-and-stick";
    case MoleculeStyle::Ribbon:
        return "ribbon";
    }
    return "ball-and-stick";
}

} // namespace

std::string volume_origin(const VolumeDesc& d, const fs::path& base_dir) {
    Json o;
    o["name"] = d.name;
    if (d.procedural) {
        const ProceduralSpec& spec = *d.procedural;
        Json p;
        p["kind"] = procedural_kind_name(spec.kind);
        p["size"] = Json::array({spec.size.x, spec.size.y, spec.size.z});
        if (spec.kind == ProceduralKind::Potential) {
            p["molecule"] = absolute_file(spec.molecule, base_dir);
            p["margin"] = spec.margin;
        } else {
            p["spacing"] = vec3(spec.spacing);
        }
        p["value"] = spec.value;
        if (spec.kind == ProceduralKind::Blobs)
            p["seed"] = spec.seed;
        o["file"] = "procedural";
        o["procedural"] = std::move(p);
    } else {
        o["file"] = absolute_file(d.file, base_dir);
    }
    if (d.downsample != 1)
        o["downsample"] = d.downsample;
    return o.dump();
}

std::string mesh_origin(const MeshDesc& d, std::size_t index, const fs::path& base) {
    Json o;
    o["name"] = d.name;
    if (d.file) {
        o["file"] = absolute_file(*d.file, base);
    } else {
        const ShapeDesc& s = *d.shape;
        Json shape;
        switch (s.kind) {
        case ShapeKind::Box:
            shape["kind"] = "box";
            shape["size"] = vec3(s.size);
            break;
        case ShapeKind::Cylinder:
            shape["kind"] = "cylinder";
            shape["radius"] = s.radius;
            shape["length"] = s.length;
            shape["segments"] = s.segments;
            break;
        case ShapeKind::Sphere:
            shape["kind"] = "sphere";
            shape["radius"] = s.radius;
            shape["subdivisions"] = s.subdivisions;
            break;
        }
        o["shape"] = std::move(shape);
    }
    return wrap("meshes", index, 0, std::move(o));
}

std::string lines_origin(const LinesDesc& d, std::size_t index, const fs::path& base) {
    Json o;
    o["name"] = d.name;
    o["file"] = absolute_file(d.file, base);
    o["radius"] = d.radius;
    o["sides"] = d.sides;
    o["max_lines"] = d.max_lines;
    return wrap("lines", index, 0, std::move(o));
}

std::string molecule_origin(const MoleculeDesc& d, std::size_t index, std::size_t part,
                            const fs::path& base) {
    Json o;
    o["name"] = d.name;
    o["file"] = absolute_file(d.file, base);
    o["style"] = style_name(d.style);
    o["bond_radius"] = d.bond_radius;
    o["atom_scale"] = d.atom_scale;
    o["subdivisions"] = d.subdivisions;
    if (d.look.color_given)
        o["color"] = vec3(d.look.color);
    return wrap("molecules", index, part, std::move(o));
}

std::string isosurface_origin(const IsosurfaceDesc& d, std::size_t index) {
    Json o;
    o["name"] = d.name;
    o["volume"] = d.volume;
    o["value"] = d.value;
    return wrap("isosurfaces", index, 0, std::move(o));
}

} // namespace volfuse::scene
