// Construction and measures of convex polyhedra (see convex_polyhedron.hpp).
#include "fusion/convex_polyhedron.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <limits>

#include "fusion/split.hpp"

namespace volfuse::fusion {

Plane polygon_plane(const std::vector<glm::dvec3>& vertices) {
    glm::dvec3 n{0.0};
    glm::dvec3 mean{0.0};
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const glm::dvec3& a = vertices[i];
        const glm::dvec3& b = vertices[(i + 1) % vertices.size()];
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                        (a.x - b.x) * (a.y + b.y));
        mean += a;
    }
    assert(glm::length(n) > 0.0 && "polygon_plane(): degenerate polygon");
    return Plane::through(mean / double(vertices.size()), n);
}

namespace {

// Six quads over 8 corners indexed by bits (i, j, k); order gives -i, +i, -j, +j, -k, +k.
ConvexPolyhedron box_from_corners(const std::array<glm::dvec3, 8>& c) {
    static constexpr int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                        {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    glm::dvec3 centre{0.0};
    for (const auto& p : c)
        centre += p / 8.0;
    std::vector<Face> faces;
    for (int f = 0; f < 6; ++f) {
        Face face;
        for (int v = 0; v < 4; ++v)
            face.vertices.push_back(c[quads[f][v]]);
        face.plane = polygon_plane(face.vertices);
        if (face.plane.distance(centre) > 0.0) { // mirrored frame: turn the face around
            std::reverse(face.vertices.begin(), face.vertices.end());
            face.plane = face.plane.flipped();
        }
        face.boundary = f;
        face.open = true;
        faces.push_back(std::move(face));
    }
    return ConvexPolyhedron(std::move(faces));
}

} // namespace

ConvexPolyhedron ConvexPolyhedron::from_box(const glm::dmat4& world_from_index,
                                            const glm::ivec3& dims) {
    std::array<glm::dvec3, 8> c;
    for (int b = 0; b < 8; ++b) {
        const glm::dvec3 index((b & 1) ? dims.x - 0.5 : -0.5, (b & 2) ? dims.y - 0.5 : -0.5,
                               (b & 4) ? dims.z - 0.5 : -0.5);
        c[b] = glm::dvec3(world_from_index * glm::dvec4(index, 1.0));
    }
    return box_from_corners(c);
}

ConvexPolyhedron ConvexPolyhedron::from_bounds(const Bounds3& bounds) {
    std::array<glm::dvec3, 8> c;
    for (int b = 0; b < 8; ++b)
        c[b] = glm::dvec3((b & 1) ? bounds.hi.x : bounds.lo.x, (b & 2) ? bounds.hi.y : bounds.lo.y,
                          (b & 4) ? bounds.hi.z : bounds.lo.z);
    return box_from_corners(c);
}

ConvexPolyhedron ConvexPolyhedron::from_halfspaces(const Bounds3& bounds,
                                                   const std::vector<Plane>& halfspaces) {
    ConvexPolyhedron shape = from_bounds(bounds);
    const glm::dvec3 size = bounds.hi - bounds.lo;
    const double epsilon = 1e-12 * std::max({size.x, size.y, size.z, 1e-300});
    for (std::size_t i = 0; i < halfspaces.size() && !shape.empty(); ++i) {
        SplitResult parts = split(std::move(shape), halfspaces[i], epsilon);
        shape = std::move(parts.back);
        for (Face& face : shape.faces()) // the cap lies on the clip plane: name it
            if (face.boundary == kCutFace) {
                face.boundary = 6 + int(i);
                face.open = true;
            }
    }
    return shape;
}

double ConvexPolyhedron::volume() const {
    if (faces_.empty())
        return 0.0;
    const glm::dvec3 apex = centroid();
    double sum = 0.0;
    for (const Face& f : faces_) {
        const glm::dvec3& a = f.vertices[0];
        for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i)
            sum += glm::dot(a - apex, glm::cross(f.vertices[i] - apex, f.vertices[i + 1] - apex));
    }
    return std::max(0.0, sum / 6.0);
}

glm::dvec3 ConvexPolyhedron::centroid() const {
    glm::dvec3 sum{0.0};
    std::size_t n = 0;
    for (const Face& f : faces_)
        for (const auto& v : f.vertices) {
            sum += v;
            ++n;
        }
    return n ? sum / double(n) : sum;
}

Bounds3 ConvexPolyhedron::bounds() const {
    if (faces_.empty())
        return {};
    Bounds3 b{glm::dvec3(std::numeric_limits<double>::infinity()),
              glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (const Face& f : faces_)
        for (const auto& v : f.vertices) {
            b.lo = glm::min(b.lo, v);
            b.hi = glm::max(b.hi, v);
        }
    return b;
}

bool ConvexPolyhedron::has_open_face() const {
    return std::any_of(faces_.begin(), faces_.end(), [](const Face& f) { return f.open; });
}

bool ConvexPolyhedron::contains(const glm::dvec3& p, double tolerance) const {
    if (faces_.empty())
        return false;
    return std::all_of(faces_.begin(), faces_.end(),
                       [&](const Face& f) { return f.plane.distance(p) <= tolerance; });
}

void ConvexPolyhedron::distance_range(const Plane& plane, double& lo, double& hi) const {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const Face& f : faces_)
        for (const auto& v : f.vertices) {
            const double d = plane.distance(v);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
}

} // namespace volfuse::fusion
