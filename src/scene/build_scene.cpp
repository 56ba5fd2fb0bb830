// SceneDesc -> Scene: loads the volumes (each distinct file or procedural spec once), bakes the
// transfer functions and applies the defaults that depend on the data: the value window (the
// data range) and the camera (framing the bounds of the volumes' world boxes and the meshes),
// as docs/scene-format.md states them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>
#include <volfuse/lines.hpp>
#include <volfuse/mesh.hpp>
#include <volfuse/molecule.hpp>

#include "geometry/atoms.hpp"
#include "geometry/marching_cubes.hpp"
#include "geometry/ribbon.hpp"
#include "geometry/shapes.hpp"
#include "geometry/tubes.hpp"
#include "scene_desc.hpp"
#include "scene_origin.hpp"

namespace volfuse::scene {

namespace {

namespace fs = std::filesystem;

// `file` of the scene's JSON key `key`, relative to the scene's folder unless absolute;
// throws InputError when it does not exist.
fs::path resolve(const std::string& file, const fs::path& base_dir, const std::string& source,
                 const std::string& key) {
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : base_dir / file;
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw InputError(source, key + ": no such file or directory: " + path.string());
    return path;
}

// The loaded volumes of one scene by file (canonical path) or procedural spec.
class VolumeCache {
public:
    VolumeCache(const SceneDesc& desc, fs::path base_dir, const SceneOverrides& overrides)
        : desc_(desc), base_dir_(std::move(base_dir)), in_memory_(overrides.volumes) {}

    // The volume as the file (or procedural spec) holds it, then downsampled as asked.
    std::shared_ptr<const Volume> get(const VolumeDesc& v, const Progress& progress) {
        std::shared_ptr<const Volume> full = get_full(v, progress);
        if (v.downsample == 1)
            return full;
        auto& slot = downsampled_[{full.get(), v.downsample}];
        if (!slot)
            slot = std::make_shared<const Volume>(downsample(*full, v.downsample));
        return slot;
    }

private:
    std::shared_ptr<const Volume> get_full(const VolumeDesc& v, const Progress& progress) {
        if (v.procedural) {
            const std::string key = procedural_key(*v.procedural);
            auto& slot = volumes_[key];
            if (!slot)
                slot = std::make_shared<const Volume>(make_procedural_volume(v, progress));
            return slot;
        }
        if (const auto given = in_memory_.find(v.file); given != in_memory_.end())
            return given->second;
        const fs::path file = resolve(v.file, base_dir_, desc_.source, v.path + ".file");
        std::error_code ec;
        fs::path key = fs::weakly_canonical(file, ec);
        if (ec)
            key = file.lexically_normal();
        auto& slot = volumes_[key.string()];
        if (!slot) {
            try {
                slot = std::make_shared<const Volume>(load_volume(file, progress));
            } catch (const InputError& e) {
                throw InputError(desc_.source, v.path + ".file: " + e.what());
            }
        }
        return slot;
    }

    // A procedural volume; the potential kind loads its molecule (relative to the scene).
    Volume make_procedural_volume(const VolumeDesc& v, const Progress& progress) const {
        const ProceduralSpec& spec = *v.procedural;
        if (spec.kind != ProceduralKind::Potential)
            return make_procedural(spec);
        const std::string where = v.path + ".procedural.molecule";
        const fs::path file = resolve(spec.molecule, base_dir_, desc_.source, where);
        try {
            return make_potential(spec, load_molecule(file, progress));
        } catch (const InputError& e) {
            throw InputError(desc_.source, where + ": " + e.what());
        }
    }

    const SceneDesc& desc_;
    fs::path base_dir_;
    const std::map<std::string, std::shared_ptr<const Volume>>& in_memory_;
    std::map<std::string, std::shared_ptr<const Volume>> volumes_;
    std::map<std::pair<const Volume*, int>, std::shared_ptr<const Volume>> downsampled_;
};

std::shared_ptr<const TriangleMesh> make_mesh(const MeshDesc& m, const fs::path& base_dir,
                                              const std::string& source,
                                              const SceneOverrides& overrides) {
    if (m.shape) {
        const ShapeDesc& s = *m.shape;
        switch (s.kind) {
        case ShapeKind::Box:
            return std::make_shared<const TriangleMesh>(geometry::make_box(s.size));
        case ShapeKind::Cylinder:
            return std::make_shared<const TriangleMesh>(
                geometry::make_cylinder(s.radius, s.length, s.segments));
        case ShapeKind::Sphere:
            return std::make_shared<const TriangleMesh>(
                geometry::make_sphere(s.radius, s.subdivisions));
        }
    }
    if (const auto given = overrides.meshes.find(*m.file); given != overrides.meshes.end())
        return given->second;
    const fs::path file = resolve(*m.file, base_dir, source, m.path + ".file");
    try {
        return std::make_shared<const TriangleMesh>(load_mesh(file));
    } catch (const InputError& e) {
        throw InputError(source, m.path + ".file: " + e.what());
    }
}

TransferFunction make_transfer(const TransferDesc& t, const std::string& source) {
    try {
        if (t.points.empty())
            return TransferFunction::preset(t.preset, t.opacity_unit);
        return TransferFunction(t.points, t.opacity_unit);
    } catch (const std::invalid_argument& e) {
        throw InputError(source,
                         t.path + (t.points.empty() ? ".preset: " : ".points: ") + e.what());
    }
}

// The data range, or [v - 1, v] for a volume holding the single value v (so s = 1 there).
glm::dvec2 default_window(const Volume& volume) {
    const double lo = volume.min_value, hi = volume.max_value;
    return hi > lo ? glm::dvec2(lo, hi) : glm::dvec2(hi - 1.0, hi);
}

// The union of the volumes' world boxes and the meshes' world bounds.
Box3 union_box(const std::vector<SceneVolume>& volumes, const std::vector<SceneMesh>& meshes) {
    Box3 box{glm::dvec3(std::numeric_limits<double>::infinity()),
             glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (const SceneVolume& v : volumes) {
        const Box3 b = world_bounds(v.world_from_index(), v.volume->dims);
        box.lo = glm::min(box.lo, b.lo);
        box.hi = glm::max(box.hi, b.hi);
    }
    for (const SceneMesh& m : meshes)
        for (std::size_t v = 0; v < m.mesh->positions.size(); ++v) {
            const glm::dvec3 p = m.world_position(std::uint32_t(v));
            box.lo = glm::min(box.lo, p);
            box.hi = glm::max(box.hi, p);
        }
    return box;
}

// The default camera frames the scene as VTK's vtkRenderer::ResetCamera() does: the sphere
// about the target through the farthest corner of `box` (the box's bounding sphere when the
// target is its centre; radius 0.5 for an empty box, as VTK takes) fits the view. The eye
// looks along +y from D = r / sin(a / 2) away, a the smaller of the vertical field of view and
// the horizontal one of a width x height image; the orthographic height is 2r, or more when
// the width is the tighter side so that the width is 2r.
Camera make_camera(const CameraDesc& c, const Box3& box, int width, int height,
                   const std::string& source) {
    Camera camera;
    camera.projection = c.projection;
    camera.target = c.target.value_or(0.5 * (box.lo + box.hi));
    camera.up = c.up;
    camera.fov_y_deg = c.fov_y_deg;
    double radius = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                           corner & 4 ? box.hi.z : box.lo.z);
        radius = std::max(radius, glm::length(p - camera.target));
    }
    if (radius == 0.0)
        radius = 0.5;
    const double aspect = double(width) / double(height);
    if (c.eye) {
        camera.eye = *c.eye;
    } else {
        const double half_y = 0.5 * glm::radians(c.fov_y_deg);
        const double half_x = std::atan(std::tan(half_y) * aspect);
        const double distance = radius / std::sin(std::min(half_y, half_x));
        camera.eye = camera.target + glm::dvec3(0.0, -distance, 0.0);
    }
    camera.height = c.height.value_or(aspect >= 1.0 ? 2.0 * radius : 2.0 * radius / aspect);
    if (camera.eye == camera.target)
        throw InputError(source, c.path + ": eye and target are the same point");
    const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
    if (glm::length(glm::cross(forward, glm::normalize(camera.up))) < 1e-6)
        throw InputError(source, c.path + ".up: parallel to the view direction (from eye to "
                                          "target); give another up or eye");
    return camera;
}

void place(SceneMesh& m, const Appearance& look) {
    m.transform = look.transform;
    m.color = look.color;
    m.opacity = look.opacity;
    m.shading = look.shading;
}

// Every k-th line of `set`, k chosen so that at most `max_lines` (> 0) remain.
std::vector<std::vector<glm::dvec3>> every_kth(const LineSet& set, std::size_t max_lines) {
    const std::size_t every = (set.lines.size() + max_lines - 1) / max_lines;
    std::vector<std::vector<glm::dvec3>> kept;
    for (std::size_t i = 0; i < set.lines.size(); i += every)
        kept.push_back(set.lines[i]);
    return kept;
}

SceneMesh make_lines_mesh(const LinesDesc& d, const fs::path& base_dir, const std::string& source,
                          const SceneOverrides& overrides) {
    LineSet read;
    const LineSet* set = &read;
    if (const auto given = overrides.lines.find(d.file); given != overrides.lines.end()) {
        set = given->second.get(); // in memory: drawn from as given, never copied whole
    } else {
        try {
            read = load_lines(resolve(d.file, base_dir, source, d.path + ".file"));
        } catch (const InputError& e) {
            throw InputError(source, d.path + ".file: " + e.what());
        }
    }
    const bool thin = d.max_lines > 0 && set->lines.size() > d.max_lines;
    std::vector<std::vector<glm::dvec3>> kept;
    if (thin)
        kept = every_kth(*set, d.max_lines);
    SceneMesh m;
    m.name = d.name;
    m.mesh = std::make_shared<const TriangleMesh>(
        geometry::make_tubes(thin ? kept : set->lines, d.radius, d.sides));
    if (m.mesh->triangles.empty())
        throw InputError(source, d.path + ": no streamline has two distinct points");
    place(m, d.look);
    return m;
}

// One backbone ribbon per chain (thesis of seed 003's Protein scene): C-alphas in file
// order, the carbonyl O of each residue for the flat side, secondary structure from the
// file's HELIX/SHEET records or, when it has none, from the C-alpha rule. Chains are
// coloured from a small palette unless the scene gives a colour.
std::vector<SceneMesh> make_ribbon_meshes(const MoleculeDesc& d, const Molecule& mol) {
    std::map<std::string, std::vector<geometry::BackboneResidue>> chains;
    std::map<std::string, std::vector<int>> numbers;
    for (const Atom& a : mol.atoms) {
        if (a.hetero)
            continue;
        auto& chain = chains[a.chain_id];
        auto& nums = numbers[a.chain_id];
        if (a.name == "CA") {
            chain.push_back({a.position, std::nullopt, geometry::Secondary::Coil});
            nums.push_back(a.residue_number);
        } else if (a.name == "O" && !chain.empty() && nums.back() == a.residue_number) {
            chain.back().o = a.position;
        }
    }
    static const glm::dvec3 palette[] = {{0.9, 0.35, 0.3},   {0.3, 0.6, 0.95}, {0.95, 0.8, 0.3},
                                         {0.45, 0.85, 0.45}, {0.8, 0.5, 0.9},  {0.95, 0.6, 0.3}};
    std::vector<SceneMesh> out;
    for (auto& [id, chain] : chains) {
        const std::vector<int>& nums = numbers[id];
        if (mol.structure.empty()) {
            std::vector<glm::dvec3> ca;
            for (const geometry::BackboneResidue& r : chain)
                ca.push_back(r.ca);
            const std::vector<geometry::Secondary> ss = geometry::guess_secondary(ca);
            for (std::size_t i = 0; i < chain.size(); ++i)
                chain[i].secondary = ss[i];
        } else {
            for (const SecondaryStructure& e : mol.structure)
                if (e.chain_id == id)
                    for (std::size_t i = 0; i < chain.size(); ++i)
                        if (nums[i] >= e.first && nums[i] <= e.last)
                            chain[i].secondary = e.kind == SecondaryStructure::Helix
                                                     ? geometry::Secondary::Helix
                                                     : geometry::Secondary::Sheet;
        }
        TriangleMesh mesh = geometry::make_ribbon(chain);
        if (mesh.triangles.empty())
            continue;
        SceneMesh m;
        m.name = d.name + "/ribbon/" + (id.empty() ? std::string("-") : id);
        m.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
        place(m, d.look);
        if (!d.look.color_given)
            m.color = palette[out.size() % std::size(palette)];
        out.push_back(std::move(m));
    }
    return out;
}

// One mesh per element (CPK colours) unless the scene gives a colour; bonds (from the file
// and by distance) as sticks coloured by the element of each half.
std::vector<SceneMesh> make_molecule_meshes(const MoleculeDesc& d, const fs::path& base_dir,
                                            const std::string& source) {
    Molecule mol;
    try {
        mol = load_molecule(resolve(d.file, base_dir, source, d.path + ".file"));
    } catch (const InputError& e) {
        throw InputError(source, d.path + ".file: " + e.what());
    }
    if (mol.atoms.empty())
        throw InputError(source, d.path + ".file: the file holds no atoms");
    if (d.style == MoleculeStyle::Ribbon) {
        std::vector<SceneMesh> ribbons = make_ribbon_meshes(d, mol);
        if (ribbons.empty())
            throw InputError(source, d.path + ": no chain has two C-alpha atoms for a ribbon");
        return ribbons;
    }
    std::vector<glm::dvec3> positions;
    std::vector<double> radii;
    for (const Atom& a : mol.atoms) {
        positions.push_back(a.position);
        radii.push_back(geometry::element_radius(a.element));
    }
    std::vector<std::pair<int, int>> bonds = geometry::covalent_bonds(positions, radii);
    bonds.insert(bonds.end(), mol.bonds.begin(), mol.bonds.end());
    std::sort(bonds.begin(), bonds.end());
    bonds.erase(std::unique(bonds.begin(), bonds.end()), bonds.end());
    std::map<std::string, std::pair<std::vector<glm::dvec3>, std::vector<double>>> atoms;
    std::map<std::string, std::vector<std::pair<glm::dvec3, glm::dvec3>>> sticks;
    const bool by_element = !d.look.color_given;
    const double scale = d.style == MoleculeStyle::Spheres ? 1.0 : d.atom_scale;
    for (std::size_t i = 0; i < mol.atoms.size(); ++i) {
        auto& group = atoms[by_element ? mol.atoms[i].element : ""];
        group.first.push_back(positions[i]);
        group.second.push_back(radii[i] * scale);
    }
    if (d.style != MoleculeStyle::Spheres)
        for (const auto& [a, b] : bonds) {
            const glm::dvec3 mid = 0.5 * (positions[std::size_t(a)] + positions[std::size_t(b)]);
            sticks[by_element ? mol.atoms[std::size_t(a)].element : ""].emplace_back(
                positions[std::size_t(a)], mid);
            sticks[by_element ? mol.atoms[std::size_t(b)].element : ""].emplace_back(
                mid, positions[std::size_t(b)]);
        }
    std::vector<SceneMesh> out;
    auto emit = [&](const std::string& element, TriangleMesh mesh, const char* part) {
        if (mesh.triangles.empty())
            return;
        SceneMesh m;
        m.name = d.name + "/" + part + (element.empty() ? "" : "/" + element);
        m.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
        place(m, d.look);
        if (by_element)
            m.color = glm::dvec3(geometry::element_color(element));
        out.push_back(std::move(m));
    };
    if (d.style != MoleculeStyle::Sticks)
        for (const auto& [element, group] : atoms)
            emit(element, geometry::make_spheres(group.first, group.second, d.subdivisions),
                 "atoms");
    for (const auto& [element, segments] : sticks)
        emit(element, geometry::make_cylinders(segments, d.bond_radius, 8), "bonds");
    return out;
}

SceneMesh make_isosurface(const IsosurfaceDesc& d, const Scene& scene, const std::string& source) {
    const auto it = std::find_if(scene.volumes.begin(), scene.volumes.end(),
                                 [&](const SceneVolume& v) { return v.name == d.volume; });
    if (it == scene.volumes.end())
        throw InputError(source, d.path + ".volume: no volume is named \"" + d.volume + "\"");
    SceneMesh m;
    m.name = d.name;
    m.mesh = std::make_shared<const TriangleMesh>(
        geometry::marching_cubes(*it->volume, d.value, it->world_from_index()));
    if (m.mesh->triangles.empty()) {
        std::ostringstream what; // numbers in 6 significant digits, no trailing zeros
        what << d.path << ".value: the volume never crosses " << d.value << " (its range is "
             << it->volume->min_value << " .. " << it->volume->max_value << ")";
        throw InputError(source, what.str());
    }
    place(m, d.look);
    m.transform = glm::dmat4(1.0); // marching_cubes gave world positions
    return m;
}

} // namespace

Scene build_scene(const SceneDesc& desc, const fs::path& base_dir, const Progress& progress,
                  const SceneOverrides& overrides) {
    Scene scene;
    scene.source = desc.source;
    scene.width = desc.width;
    scene.height = desc.height;
    scene.background = desc.background;
    scene.render = desc.render;

    VolumeCache cache(desc, base_dir, overrides);
    const double count = double(desc.volumes.size());
    for (std::size_t i = 0; i < desc.volumes.size(); ++i) {
        const VolumeDesc& d = desc.volumes[i];
        Progress part;
        if (progress)
            part = [&progress, i, count](double f) { progress((double(i) + f) / count); };
        SceneVolume v;
        v.name = d.name;
        v.volume = cache.get(d, part);
        v.transform = d.transform;
        const glm::dvec2 window = d.window.value_or(default_window(*v.volume));
        v.window_lo = window.x;
        v.window_hi = window.y;
        v.tf = make_transfer(d.transfer, desc.source);
        v.preintegrated = d.transfer.preintegrated;
        v.shading = d.shading;
        v.clip_planes = desc.clip_planes;
        v.clip_planes.insert(v.clip_planes.end(), d.clip_planes.begin(), d.clip_planes.end());
        if (!overrides.volumes.count(d.file)) // in memory: nothing to write back
            v.origin = volume_origin(d, base_dir);
        scene.volumes.push_back(std::move(v));
    }
    for (std::size_t i = 0; i < desc.meshes.size(); ++i) {
        const MeshDesc& d = desc.meshes[i];
        SceneMesh m;
        m.name = d.name;
        m.mesh = make_mesh(d, base_dir, desc.source, overrides);
        if (m.mesh->triangles.empty())
            throw InputError(desc.source, d.path + ": the mesh has no triangles");
        place(m, d.look);
        if (!d.file || !overrides.meshes.count(*d.file))
            m.origin = mesh_origin(d, i, base_dir);
        scene.meshes.push_back(std::move(m));
    }
    for (std::size_t i = 0; i < desc.lines.size(); ++i) {
        scene.meshes.push_back(make_lines_mesh(desc.lines[i], base_dir, desc.source, overrides));
        if (!overrides.lines.count(desc.lines[i].file)) // in memory: nothing to write back
            scene.meshes.back().origin = lines_origin(desc.lines[i], i, base_dir);
    }
    for (std::size_t i = 0; i < desc.molecules.size(); ++i) {
        std::size_t part = 0;
        for (SceneMesh& m : make_molecule_meshes(desc.molecules[i], base_dir, desc.source)) {
            m.origin = molecule_origin(desc.molecules[i], i, part++, base_dir);
            scene.meshes.push_back(std::move(m));
        }
    }
    for (std::size_t i = 0; i < desc.isosurfaces.size(); ++i) {
        scene.meshes.push_back(make_isosurface(desc.isosurfaces[i], scene, desc.source));
        scene.meshes.back().origin = isosurface_origin(desc.isosurfaces[i], i);
    }
    if (progress)
        progress(1.0);
    scene.camera = make_camera(desc.camera, union_box(scene.volumes, scene.meshes), desc.width,
                               desc.height, desc.source);
    return scene;
}

} // namespace volfuse::scene
