// Scene JSON -> SceneDesc: every key, type and range of docs/scene-format.md is checked here;
// nothing is loaded. Defaults that need the data (window, camera placement) are left to
// build_scene().
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include <volfuse/io.hpp>

#include "json_reader.hpp"
#include "scene_desc.hpp"

namespace volfuse::scene {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

glm::dvec3 non_zero_vec3(const JsonValue& v) {
    const glm::dvec3 x = v.vec3();
    if (glm::length(x) == 0.0)
        v.fail("expected a non-zero vector");
    return x;
}

glm::dvec4 colour(const JsonValue& v) {
    const std::string what = "[r, g, b] or [r, g, b, a] in [0, 1]";
    if (!v.json().is_array())
        v.fail_expected(what);
    const std::vector<JsonValue> e = v.elements();
    if (e.size() != 3 && e.size() != 4)
        v.fail("expected " + what + ", got " + std::to_string(e.size()) + " elements");
    glm::dvec4 c(1.0);
    for (std::size_t i = 0; i < e.size(); ++i)
        c[int(i)] = e[i].number_in(0.0, 1.0);
    return c;
}

CameraDesc parse_camera(const JsonValue& v) {
    const JsonObject o(v, {"projection", "eye", "target", "up", "fov", "height"});
    CameraDesc c;
    c.path = v.path();
    if (auto p = o.get("projection")) {
        const std::string s = p->string();
        if (s == "perspective")
            c.projection = Projection::Perspective;
        else if (s == "orthographic")
            c.projection = Projection::Orthographic;
        else
            p->fail("expected \"perspective\" or \"orthographic\", got \"" + s + "\"");
    }
    if (auto p = o.get("eye"))
        c.eye = p->vec3();
    if (auto p = o.get("target"))
        c.target = p->vec3();
    if (auto p = o.get("up"))
        c.up = non_zero_vec3(*p);
    if (auto p = o.get("fov"))
        c.fov_y_deg = p->number_in(0.0, 180.0, true, true);
    if (auto p = o.get("height"))
        c.height = p->number_in(0.0, kInf, true);
    if (c.eye && c.target && *c.eye == *c.target)
        v.fail("eye and target are the same point");
    return c;
}

void parse_image(const JsonValue& v, SceneDesc& desc) {
    const JsonObject o(v, {"size", "background"});
    if (auto p = o.get("size")) {
        const std::vector<JsonValue> e = p->elements();
        if (e.size() != 2)
            p->numbers(2, "[width, height]"); // fails with the count
        desc.width = int(e[0].integer_in(1, kMaxImageSize));
        desc.height = int(e[1].integer_in(1, kMaxImageSize));
    }
    if (auto p = o.get("background"))
        desc.background = colour(*p);
}

glm::dmat4 parse_transform(const JsonValue& v) {
    if (v.json().is_array()) {
        const std::vector<double> m = v.numbers(16, "(a column-major 4x4 matrix)");
        glm::dmat4 t;
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row)
                t[col][row] = m[std::size_t(col * 4 + row)];
        if (t[0][3] != 0.0 || t[1][3] != 0.0 || t[2][3] != 0.0 || t[3][3] != 1.0)
            v.fail("expected an affine matrix (bottom row 0, 0, 0, 1; elements 3, 7, 11, 15 "
                   "of the column-major list)");
        if (std::abs(glm::determinant(glm::dmat3(t))) < 1e-12)
            v.fail("the matrix is singular");
        return t;
    }
    if (!v.json().is_object())
        v.fail_expected("an object {translate, rotate, scale} or 16 numbers");
    const JsonObject o(v, {"translate", "rotate", "scale"});
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (auto p = o.get("translate"))
        t = glm::translate(glm::dmat4(1.0), p->vec3());
    if (auto p = o.get("rotate")) {
        const JsonObject rot(*p, {"axis", "angle"});
        const glm::dvec3 axis = non_zero_vec3(rot.require("axis"));
        const double angle = rot.require("angle").number();
        r = glm::rotate(glm::dmat4(1.0), glm::radians(angle), glm::normalize(axis));
    }
    if (auto p = o.get("scale")) {
        const glm::dvec3 k = p->vec3();
        if (k.x == 0.0 || k.y == 0.0 || k.z == 0.0)
            p->fail("expected non-zero scale factors");
        s = glm::scale(glm::dmat4(1.0), k);
    }
    return t * r * s;
}

ProceduralSpec parse_procedural(const JsonValue& v) {
    const JsonObject o(v, {"kind", "size", "spacing", "value", "seed", "molecule", "margin"});
    ProceduralSpec spec;
    const JsonValue kind = o.require("kind");
    const std::string name = kind.string();
    const std::optional<ProceduralKind> k = procedural_kind_from_name(name);
    if (!k)
        kind.fail(
            "expected \"sphere\", \"ramp\", \"constant\", \"blobs\" or \"potential\", got \"" +
            name + "\"");
    spec.kind = *k;
    if (spec.kind == ProceduralKind::Potential) {
        spec.molecule = o.require("molecule").non_empty_string();
        if (auto p = o.get("margin"))
            spec.margin = p->number_in(0.0, 1e6);
        if (auto p = o.get("spacing"))
            p->fail("not used by \"potential\" (the spacing follows from the atoms and size)");
    } else {
        for (const char* key : {"molecule", "margin"})
            if (auto p = o.get(key))
                p->fail("only allowed with \"kind\": \"potential\"");
    }
    if (auto p = o.get("size")) {
        const std::vector<JsonValue> e = p->elements();
        if (e.size() != 3)
            p->numbers(3, "[nx, ny, nz]");
        for (int a = 0; a < 3; ++a)
            spec.size[a] = int(e[std::size_t(a)].integer_in(1, kMaxProceduralSize));
        const double count = double(spec.size.x) * spec.size.y * spec.size.z;
        if (count > double(max_voxel_count()))
            p->fail("too many voxels for this machine's memory (at most " +
                    std::to_string(max_voxel_count()) + " as float)");
    }
    if (auto p = o.get("spacing")) {
        const std::vector<JsonValue> e = p->elements();
        if (e.size() != 3)
            p->numbers(3, "[sx, sy, sz]");
        for (int a = 0; a < 3; ++a)
            spec.spacing[a] = e[std::size_t(a)].number_in(0.0, kInf, true);
    }
    if (auto p = o.get("value")) // stored as float32
        spec.value =
            p->number_in(-std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
    if (auto p = o.get("seed"))
        spec.seed = std::uint64_t(p->integer_in(0, std::numeric_limits<long long>::max()));
    return spec;
}

TransferDesc parse_transfer(const JsonValue& v) {
    const JsonObject o(v, {"preset", "points", "opacity_unit", "preintegrated"});
    TransferDesc t;
    t.path = v.path();
    if (o.has("preset") && o.has("points"))
        v.fail("give either \"preset\" or \"points\", not both");
    if (auto p = o.get("preset"))
        t.preset = p->non_empty_string(); // checked against the presets by build_scene()
    if (auto p = o.get("points")) {
        const std::vector<JsonValue> points = p->elements();
        if (points.empty())
            p->fail("expected at least one point [s, r, g, b, a]");
        for (const JsonValue& point : points) {
            point.numbers(5, "[s, r, g, b, a]"); // the count and the types
            const std::vector<JsonValue> e = point.elements();
            ControlPoint cp;
            cp.s = e[0].number_in(0.0, 1.0);
            for (int c = 0; c < 4; ++c)
                cp.rgba[c] = e[std::size_t(c + 1)].number_in(0.0, 1.0);
            t.points.push_back(cp);
        }
    }
    if (auto p = o.get("opacity_unit"))
        t.opacity_unit = p->number_in(0.0, kInf, true);
    if (auto p = o.get("preintegrated"))
        t.preintegrated = p->boolean();
    return t;
}

// Keys not given keep their value in `s`.
Shading parse_shading(const JsonValue& v, Shading s = {}) {
    const JsonObject o(v, {"enabled", "ambient", "diffuse", "specular", "shininess"});
    if (auto p = o.get("enabled"))
        s.enabled = p->boolean();
    if (auto p = o.get("ambient"))
        s.ambient = p->number_in(0.0, kInf);
    if (auto p = o.get("diffuse"))
        s.diffuse = p->number_in(0.0, kInf);
    if (auto p = o.get("specular"))
        s.specular = p->number_in(0.0, kInf);
    if (auto p = o.get("shininess"))
        s.shininess = p->number_in(0.0, kInf, true);
    return s;
}

// "ch2" for "../data/ch2.nii.gz", "series" for "dicom/series/".
std::string default_name(const std::string& file) {
    std::filesystem::path p(file);
    if (p.filename().empty())
        p = p.parent_path();
    std::filesystem::path name = p.filename();
    if (name.extension() == ".gz")
        name = name.stem();
    const std::string stem = name.stem().string();
    return stem.empty() ? file : stem;
}

ClipPlane parse_clip_plane(const JsonValue& v) {
    const JsonObject o(v, {"point", "normal"});
    ClipPlane c;
    c.point = o.require("point").vec3();
    c.normal = glm::normalize(non_zero_vec3(o.require("normal")));
    return c;
}

std::vector<ClipPlane> parse_clip_planes(const JsonValue& v) {
    std::vector<ClipPlane> planes;
    for (const JsonValue& e : v.elements())
        planes.push_back(parse_clip_plane(e));
    return planes;
}

VolumeDesc parse_volume(const JsonValue& v) {
    const JsonObject o(v, {"name", "file", "procedural", "transform", "window", "transfer_function",
                           "shading", "downsample", "clip_planes"});
    VolumeDesc d;
    d.path = v.path();
    d.transfer.path = json_child_path(v.path(), "transfer_function");
    d.file = o.require("file").non_empty_string();
    if (d.file == "procedural") {
        d.procedural = parse_procedural(o.require("procedural"));
    } else if (auto p = o.get("procedural")) {
        p->fail("only allowed with \"file\": \"procedural\"");
    }
    if (auto p = o.get("name"))
        d.name = p->non_empty_string();
    else
        d.name = d.procedural ? procedural_kind_name(d.procedural->kind) : default_name(d.file);
    if (auto p = o.get("transform"))
        d.transform = parse_transform(*p);
    if (auto p = o.get("window")) {
        const std::vector<double> w = p->numbers(2, "[lo, hi]");
        if (!(w[1] > w[0]))
            p->fail("expected hi > lo in [lo, hi]");
        d.window = glm::dvec2(w[0], w[1]);
    }
    if (auto p = o.get("transfer_function"))
        d.transfer = parse_transfer(*p);
    if (auto p = o.get("shading"))
        d.shading = parse_shading(*p);
    if (auto p = o.get("downsample"))
        d.downsample = int(p->integer_in(1, kMaxDownsample));
    if (auto p = o.get("clip_planes"))
        d.clip_planes = parse_clip_planes(*p);
    return d;
}

// The appearance keys shared by all geometry; `o` must allow them.
Appearance parse_appearance(const JsonObject& o) {
    Appearance a;
    if (auto p = o.get("transform"))
        a.transform = parse_transform(*p);
    if (auto p = o.get("color")) {
        if (p->json().is_array() && p->json().size() == 4)
            p->fail("expected [r, g, b]; the opacity is the key \"opacity\"");
        a.color = glm::dvec3(colour(*p));
        a.color_given = true;
    }
    if (auto p = o.get("opacity"))
        a.opacity = p->number_in(0.0, 1.0);
    if (auto p = o.get("shading"))
        a.shading = parse_shading(*p, a.shading);
    return a;
}

ShapeDesc parse_shape(const JsonValue& v) {
    const JsonObject o(v, {"kind", "size", "radius", "length", "segments", "subdivisions"});
    ShapeDesc s;
    const JsonValue kind = o.require("kind");
    const std::string name = kind.string();
    const std::initializer_list<const char*> box_keys = {"size"};
    const std::initializer_list<const char*> cylinder_keys = {"radius", "length", "segments"};
    const std::initializer_list<const char*> sphere_keys = {"radius", "subdivisions"};
    std::initializer_list<const char*> allowed;
    if (name == "box") {
        s.kind = ShapeKind::Box;
        allowed = box_keys;
    } else if (name == "cylinder") {
        s.kind = ShapeKind::Cylinder;
        allowed = cylinder_keys;
    } else if (name == "sphere") {
        s.kind = ShapeKind::Sphere;
        allowed = sphere_keys;
    } else {
        kind.fail("expected \"box\", \"cylinder\" or \"sphere\", got \"" + name + "\"");
    }
    for (const char* key : {"size", "radius", "length", "segments", "subdivisions"})
        if (o.has(key) && std::find_if(allowed.begin(), allowed.end(), [&](const char* a) {
                              return std::string(a) == key;
                          }) == allowed.end())
            o.require(key).fail("not a parameter of a " + name);
    if (auto p = o.get("size")) {
        s.size = p->vec3();
        if (!(s.size.x > 0 && s.size.y > 0 && s.size.z > 0))
            p->fail("expected three sizes > 0");
    }
    if (auto p = o.get("radius"))
        s.radius = p->number_in(0.0, kInf, true);
    if (auto p = o.get("length"))
        s.length = p->number_in(0.0, kInf, true);
    if (auto p = o.get("segments"))
        s.segments = int(p->integer_in(3, 1024));
    if (auto p = o.get("subdivisions"))
        s.subdivisions = int(p->integer_in(0, 6));
    return s;
}

MeshDesc parse_mesh(const JsonValue& v) {
    const JsonObject o(v, {"name", "file", "shape", "transform", "color", "opacity", "shading"});
    MeshDesc d;
    d.path = v.path();
    if (o.has("file") == o.has("shape"))
        v.fail("give either \"file\" or \"shape\"");
    if (auto p = o.get("file"))
        d.file = p->non_empty_string();
    if (auto p = o.get("shape"))
        d.shape = parse_shape(*p);
    if (auto p = o.get("name"))
        d.name = p->non_empty_string();
    else
        d.name = d.file ? default_name(*d.file) : "shape";
    d.look = parse_appearance(o);
    return d;
}

LinesDesc parse_lines(const JsonValue& v) {
    const JsonObject o(v, {"name", "file", "radius", "sides", "max_lines", "transform", "color",
                           "opacity", "shading"});
    LinesDesc d;
    d.path = v.path();
    d.file = o.require("file").non_empty_string();
    d.name = o.has("name") ? o.require("name").non_empty_string() : default_name(d.file);
    if (auto p = o.get("radius"))
        d.radius = p->number_in(0.0, kInf, true);
    if (auto p = o.get("sides"))
        d.sides = int(p->integer_in(3, 64));
    if (auto p = o.get("max_lines"))
        d.max_lines = std::size_t(p->integer_in(0, 1LL << 40));
    d.look = parse_appearance(o);
    return d;
}

MoleculeDesc parse_molecule(const JsonValue& v) {
    const JsonObject o(v, {"name", "file", "style", "bond_radius", "atom_scale", "subdivisions",
                           "transform", "color", "opacity", "shading"});
    MoleculeDesc d;
    d.path = v.path();
    d.file = o.require("file").non_empty_string();
    d.name = o.has("name") ? o.require("name").non_empty_string() : default_name(d.file);
    if (auto p = o.get("style")) {
        const std::string s = p->string();
        if (s == "sticks")
            d.style = MoleculeStyle::Sticks;
        else if (s == "spheres")
            d.style = MoleculeStyle::Spheres;
        else if (s == "ball-and-stick")
            d.style = MoleculeStyle::BallAndStick;
        else if (s == "ribbon")
            d.style = MoleculeStyle::Ribbon;
        else
            p->fail("expected \"sticks\", \"spheres\", \"ball-and-stick\" or \"ribbon\", got \"" +
                    s + "\"");
    }
    if (auto p = o.get("bond_radius"))
        d.bond_radius = p->number_in(0.0, kInf, true);
    if (auto p = o.get("atom_scale"))
        d.atom_scale = p->number_in(0.0, kInf, true);
    if (auto p = o.get("subdivisions"))
        d.subdivisions = int(p->integer_in(0, 4));
    d.look = parse_appearance(o);
    return d;
}

IsosurfaceDesc parse_isosurface(const JsonValue& v) {
    const JsonObject o(v, {"name", "volume", "value", "transform", "color", "opacity", "shading"});
    IsosurfaceDesc d;
    d.path = v.path();
    d.volume = o.require("volume").non_empty_string();
    d.value = o.require("value").number();
    d.name = o.has("name") ? o.require("name").non_empty_string() : d.volume + "-iso";
    if (o.has("transform"))
        o.require("transform").fail("an isosurface sits where its volume is; place the volume");
    d.look = parse_appearance(o);
    return d;
}

// The value named by string `v`, one of two; anything else fails naming both.
template <class T>
T one_of(const JsonValue& v, const char* a, T value_a, const char* b, T value_b) {
    const std::string s = v.string();
    if (s == a)
        return value_a;
    if (s != b)
        v.fail(std::string("expected \"") + a + "\" or \"" + b + "\", got \"" + s + "\"");
    return value_b;
}

RenderSettings parse_render(const JsonValue& v) {
    const JsonObject o(v, {"renderer", "step", "early_termination", "bsp", "shaders", "abuffer",
                           "brick_size", "gradients", "gpu_memory", "oracle", "oracle_threshold",
                           "adaptive"});
    RenderSettings r;
    if (auto p = o.get("adaptive")) {
        const JsonObject a(*p, {"lmax"});
        if (auto q = a.get("lmax"))
            r.adaptive_lmax = int(q->integer_in(0, kMaxAdaptiveLmax));
    }
    if (auto p = o.get("abuffer")) {
        const JsonObject a(*p, {"arrays", "paging", "initial_pool"});
        if (auto q = a.get("arrays")) {
            r.abuffer.arrays.clear();
            for (const JsonValue& e : q->elements()) {
                const int size = int(e.integer_in(1, kMaxABufferArray));
                if (!r.abuffer.arrays.empty() && size <= r.abuffer.arrays.back())
                    e.fail("expected sizes in increasing order");
                r.abuffer.arrays.push_back(size);
            }
            if (r.abuffer.arrays.empty())
                q->fail("expected at least one array size");
        }
        if (auto q = a.get("paging"))
            r.abuffer.paging = q->boolean();
        if (auto q = a.get("initial_pool"))
            r.abuffer.initial_pool = std::size_t(q->integer_in(0, 1LL << 32));
    }
    if (auto p = o.get("bsp"))
        r.bsp =
            one_of(*p, "fast", BspScheme::Fast, "minimum-complexity", BspScheme::MinimumComplexity);
    if (auto p = o.get("shaders"))
        r.shaders = one_of(*p, "per-count", ShaderScheme::PerCount, "per-combination",
                           ShaderScheme::PerCombination);
    if (auto p = o.get("renderer"))
        r.renderer = p->non_empty_string(); // the renderer names live in volfuse_render
    if (auto p = o.get("step"))
        r.step = p->number_in(0.0, kInf, true);
    if (auto p = o.get("early_termination"))
        r.early_termination = p->boolean();
    if (auto p = o.get("gradients"))
        r.gradients = one_of(*p, "precomputed", GradientMode::Precomputed, "central-differences",
                             GradientMode::CentralDifferences);
    if (auto p = o.get("gpu_memory")) // MiB
        r.gpu_memory = std::uint64_t(p->number_in(0.0, double(1 << 30), true) * double(1 << 20));
    if (auto p = o.get("oracle")) {
        const std::string s = p->non_empty_string();
        if (s == "none")
            r.oracle = OracleMode::None;
        else if (s == "minimum")
            r.oracle = OracleMode::Minimum;
        else if (s == "data")
            r.oracle = OracleMode::Data;
        else if (s == "depth")
            r.oracle = OracleMode::Depth;
        else
            p->fail("expected \"none\", \"minimum\", \"data\" or \"depth\", got \"" + s + "\"");
    }
    if (auto p = o.get("oracle_threshold"))
        r.oracle_threshold = p->number_in(0.0, 1.0, true);
    if (auto p = o.get("brick_size")) {
        r.brick_size = int(p->integer_in(0, 1 << 16));
        if (r.brick_size != 0 && r.brick_size < kMinBrickSize)
            p->fail("expected 0 (auto) or at least " + std::to_string(kMinBrickSize) + ", got " +
                    std::to_string(r.brick_size));
    }
    return r;
}

} // namespace

SceneDesc parse_scene_desc(const nlohmann::json& document, const std::string& source) {
    const JsonValue root(document, "", source);
    const JsonObject o(root, {"camera", "image", "volumes", "clip_planes", "meshes", "lines",
                              "molecules", "isosurfaces", "render"});
    SceneDesc desc;
    desc.source = source;
    if (auto p = o.get("camera"))
        desc.camera = parse_camera(*p);
    if (auto p = o.get("image"))
        parse_image(*p, desc);
    if (auto p = o.get("volumes"))
        for (const JsonValue& e : p->elements())
            desc.volumes.push_back(parse_volume(e));
    if (auto p = o.get("clip_planes"))
        desc.clip_planes = parse_clip_planes(*p);
    if (auto p = o.get("meshes"))
        for (const JsonValue& e : p->elements())
            desc.meshes.push_back(parse_mesh(e));
    if (auto p = o.get("lines"))
        for (const JsonValue& e : p->elements())
            desc.lines.push_back(parse_lines(e));
    if (auto p = o.get("molecules"))
        for (const JsonValue& e : p->elements())
            desc.molecules.push_back(parse_molecule(e));
    if (auto p = o.get("isosurfaces"))
        for (const JsonValue& e : p->elements())
            desc.isosurfaces.push_back(parse_isosurface(e));
    if (desc.volumes.empty() && desc.meshes.empty() && desc.lines.empty() && desc.molecules.empty())
        root.fail("expected at least one volume or mesh (keys \"volumes\", \"meshes\", "
                  "\"lines\", \"molecules\")");
    if (auto p = o.get("render"))
        desc.render = parse_render(*p);
    return desc;
}

} // namespace volfuse::scene
