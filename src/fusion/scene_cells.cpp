// Scene objects for the BSP and the cells it makes (see scene_cells.hpp).
#include "fusion/scene_cells.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include <volfuse/error.hpp>

#include "fusion/split.hpp"

namespace volfuse::fusion {

ConvexPolyhedron volume_shape(const SceneVolume& v) {
    ConvexPolyhedron shape = ConvexPolyhedron::from_box(v.world_from_index(), v.volume->dims);
    const Bounds3 b = shape.bounds();
    const glm::dvec3 size = b.hi - b.lo;
    const double epsilon = 1e-12 * std::max({size.x, size.y, size.z, 1e-300});
    for (std::size_t c = 0; c < v.clip_planes.size() && !shape.empty(); ++c) {
        const ClipPlane& clip = v.clip_planes[c];
        // Kept where dot(p - point, normal) >= 0: behind the plane with normal -normal.
        SplitResult parts =
            split(std::move(shape), Plane::through(clip.point, -clip.normal), epsilon);
        shape = std::move(parts.back);
        for (Face& face : shape.faces())
            if (face.boundary == kCutFace) {
                face.boundary = 6 + int(c);
                face.open = true;
            }
    }
    return shape;
}

std::optional<ConvexPolyhedron> convex_mesh_shape(const SceneMesh& mesh, std::string& why) {
    const TriangleMesh& m = *mesh.mesh;
    std::vector<glm::dvec3> world(m.positions.size());
    Bounds3 b{glm::dvec3(std::numeric_limits<double>::infinity()),
              glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (std::size_t v = 0; v < world.size(); ++v) {
        world[v] = mesh.world_position(std::uint32_t(v));
        b.lo = glm::min(b.lo, world[v]);
        b.hi = glm::max(b.hi, world[v]);
    }
    const double size = glm::length(b.hi - b.lo);
    if (!(size > 0.0)) {
        why = "it has no extent";
        return std::nullopt;
    }
    // Closed: each directed edge once, and its reverse once.
    std::map<std::pair<unsigned, unsigned>, int> edges;
    for (const glm::uvec3& t : m.triangles)
        for (int e = 0; e < 3; ++e)
            ++edges[{t[e], t[(e + 1) % 3]}];
    for (const auto& [edge, count] : edges) {
        const auto reverse = edges.find({edge.second, edge.first});
        if (count != 1 || reverse == edges.end() || reverse->second != 1) {
            why = "it is not closed (edge " + std::to_string(edge.first) + "-" +
                  std::to_string(edge.second) + " is not shared by exactly two triangles)";
            return std::nullopt;
        }
    }
    const double tolerance = 1e-7 * size;
    std::vector<Plane> planes;
    for (const glm::uvec3& t : m.triangles) {
        const glm::dvec3 n = glm::cross(world[t.y] - world[t.x], world[t.z] - world[t.x]);
        if (glm::length(n) <= 1e-12 * size * size)
            continue; // degenerate: no plane of its own
        const Plane p = Plane::through(world[t.x], n);
        for (const glm::dvec3& w : world)
            if (p.distance(w) > tolerance) {
                why = "it is not convex (a vertex lies in front of a triangle's plane)";
                return std::nullopt;
            }
        const bool known = std::any_of(planes.begin(), planes.end(), [&](const Plane& q) {
            return glm::dot(q.normal, p.normal) > 1.0 - 1e-12 &&
                   std::abs(q.offset - p.offset) <= tolerance;
        });
        if (!known)
            planes.push_back(p);
    }
    const glm::dvec3 margin(0.01 * size);
    ConvexPolyhedron shape =
        ConvexPolyhedron::from_halfspaces({b.lo - margin, b.hi + margin}, planes);
    for (Face& f : shape.faces())
        f.boundary -= 6; // from_halfspaces numbers the planes from 6; no box face survives
    if (shape.empty() || shape.volume() <= 0.0) {
        why = "it encloses no volume";
        return std::nullopt;
    }
    return shape;
}

SceneCells build_scene_cells(const Scene& scene, const BspOptions& options) {
    SceneCells out;
    out.volume_count = int(scene.volumes.size());
    std::vector<ConvexPolyhedron> shapes;
    std::vector<int> ids;
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        ConvexPolyhedron s = volume_shape(scene.volumes[i]);
        if (!s.empty()) {
            shapes.push_back(std::move(s));
            ids.push_back(int(i));
        }
    }
    for (std::size_t j = 0; j < scene.meshes.size(); ++j) {
        std::string why;
        std::optional<ConvexPolyhedron> s = convex_mesh_shape(scene.meshes[j], why);
        if (!s)
            throw InputError(scene.source, "meshes[" + std::to_string(j) + "] (" +
                                               scene.meshes[j].name +
                                               "): the cell renderers take closed convex meshes "
                                               "only, and " +
                                               why);
        std::vector<Plane> planes;
        for (const Face& f : s->faces())
            planes.push_back(f.plane);
        out.mesh_planes.push_back(std::move(planes));
        shapes.push_back(std::move(*s));
        ids.push_back(out.volume_count + int(j));
    }
    out.tree = BspTree::build(shapes, ids, options);
    const double eps = std::max(
        out.tree.epsilon(), 1e-9 * [&] {
            double extent = 0.0;
            for (const ConvexPolyhedron& s : shapes) {
                const Bounds3 b = s.bounds();
                extent = std::max(extent, glm::length(b.hi - b.lo));
            }
            return extent;
        }());
    out.cell_of.assign(out.tree.nodes().size(), -1);
    for (std::size_t n = 0; n < out.tree.nodes().size(); ++n) {
        const BspNode& node = out.tree.nodes()[n];
        if (!node.is_leaf() || node.hull.empty())
            continue;
        Cell cell;
        cell.node = int(n);
        for (int id : node.objects)
            (id < out.volume_count ? cell.volumes : cell.meshes)
                .push_back(id < out.volume_count ? id : id - out.volume_count);
        for (const Face& f : node.hull.faces()) {
            int on = -1;
            for (int j : cell.meshes) {
                for (const Plane& p : out.mesh_planes[std::size_t(j)])
                    if (glm::dot(p.normal, f.plane.normal) > 0.0 && face_on_plane(f, p, eps)) {
                        on = j;
                        break;
                    }
                if (on >= 0)
                    break;
            }
            cell.face_mesh.push_back(on);
        }
        out.cell_of[n] = int(out.cells.size());
        out.cells.push_back(std::move(cell));
    }
    return out;
}

} // namespace volfuse::fusion
