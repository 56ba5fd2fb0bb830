// Slab polygons of cells (see slab_polygon.hpp).
#include "render/slice/slab_polygon.hpp"

#include <algorithm>
#include <limits>

namespace volfuse::render {

namespace {

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain: the convex hull of `points`, counter-clockwise, without
// repeated or collinear points (fewer than 3 points when they span no area).
std::vector<glm::dvec2> convex_hull_2d(std::vector<glm::dvec2> points) {
    std::sort(points.begin(), points.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    if (points.size() < 3)
        return {};
    std::vector<glm::dvec2> hull(2 * points.size());
    std::size_t n = 0;
    for (const glm::dvec2& p : points) { // lower chain
        while (n >= 2 && cross(hull[n - 2], hull[n - 1], p) <= 0.0)
            --n;
        hull[n++] = p;
    }
    const std::size_t lower = n + 1;
    for (std::size_t i = points.size() - 1; i-- > 0;) { // upper chain
        while (n >= lower && cross(hull[n - 2], hull[n - 1], points[i]) <= 0.0)
            --n;
        hull[n++] = points[i];
    }
    hull.resize(n - 1); // the last point repeats the first
    return hull;
}

} // namespace

void depth_range(const fusion::ConvexPolyhedron& hull, const SlabView& view, double& lo,
                 double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const fusion::Face& f : hull.faces())
        for (const glm::dvec3& v : f.vertices) {
            const double z = view.depth(v);
            lo = std::min(lo, z);
            hi = std::max(hi, z);
        }
}

std::vector<glm::dvec3> slab_polygon(const fusion::ConvexPolyhedron& hull, const SlabView& view,
                                     double z0, double z1, double z_plane, double grow) {
    // The vertices of hull ∩ slab: the hull's vertices inside the slab and the crossings
    // of its edges with the slab's two bounding planes (every edge is seen from both of
    // its faces; the repeats vanish in the 2D hull).
    std::vector<glm::dvec2> points;
    auto add = [&](const glm::dvec3& p) {
        const glm::dvec3 r = p - view.eye;
        const double s = view.perspective ? z_plane / view.depth(p) : 1.0;
        points.emplace_back(glm::dot(r, view.right) * s, glm::dot(r, view.up) * s);
    };
    for (const fusion::Face& f : hull.faces())
        for (std::size_t i = 0; i < f.vertices.size(); ++i) {
            const glm::dvec3& p = f.vertices[i];
            const glm::dvec3& q = f.vertices[(i + 1) % f.vertices.size()];
            const double zp = view.depth(p), zq = view.depth(q);
            if (zp >= z0 && zp <= z1)
                add(p);
            for (double bound : {z0, z1})
                if ((zp < bound && zq > bound) || (zp > bound && zq < bound))
                    add(glm::mix(p, q, (bound - zp) / (zq - zp)));
        }
    const std::vector<glm::dvec2> outline = convex_hull_2d(std::move(points));
    if (outline.empty())
        return {};
    glm::dvec2 centre(0.0);
    for (const glm::dvec2& p : outline)
        centre += p;
    centre /= double(outline.size());
    std::vector<glm::dvec3> polygon;
    polygon.reserve(outline.size());
    const glm::dvec3 origin = view.eye + z_plane * view.forward;
    for (glm::dvec2 p : outline) {
        const double r = glm::length(p - centre);
        if (grow > 0.0 && r > 0.0)
            p += (p - centre) * (grow / r);
        polygon.push_back(origin + p.x * view.right + p.y * view.up);
    }
    return polygon;
}

} // namespace volfuse::render
