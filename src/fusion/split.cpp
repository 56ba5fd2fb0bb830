// Plane splitting of convex polyhedra (see split.hpp).
#include "fusion/split.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace volfuse::fusion {

namespace {

int sign_of(double d, double epsilon) {
    return d > epsilon ? 1 : (d < -epsilon ? -1 : 0);
}

// Two unit vectors u, v spanning the plane with cross(u, v) = normal.
void plane_basis(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v) {
    const glm::dvec3 a = std::abs(n.x) < 0.6   ? glm::dvec3(1, 0, 0)
                         : std::abs(n.y) < 0.6 ? glm::dvec3(0, 1, 0)
                                               : glm::dvec3(0, 0, 1);
    u = glm::normalize(glm::cross(a, n));
    v = glm::cross(n, u);
}

// Convex hull of points on `plane`, counter-clockwise seen from the plane's front
// (Andrew's monotone chain); points closer than epsilon merge. May return < 3 points.
std::vector<glm::dvec3> cap_polygon(const std::vector<glm::dvec3>& points, const Plane& plane,
                                    double epsilon) {
    glm::dvec3 u, v;
    plane_basis(plane.normal, u, v);
    struct P2 {
        double x, y;
        glm::dvec3 p;
    };
    thread_local std::vector<P2> pts; // scratch, reused across calls
    pts.clear();
    for (const auto& p : points)
        pts.push_back({glm::dot(p, u), glm::dot(p, v), p});
    std::sort(pts.begin(), pts.end(),
              [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    auto cross = [](const P2& o, const P2& a, const P2& b) {
        return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    // Turns smaller than epsilon times the edge length count as straight.
    const double eps2 = epsilon * epsilon;
    auto left_turn = [&](const P2& o, const P2& a, const P2& b) {
        const double c = cross(o, a, b);
        const double dx = b.x - o.x, dy = b.y - o.y;
        return c > 0.0 && c * c > eps2 * (dx * dx + dy * dy);
    };
    thread_local std::vector<P2> hull;
    hull.resize(2 * pts.size() + 1);
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && !left_turn(hull[k - 2], hull[k - 1], pts[i]))
            --k;
        hull[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && !left_turn(hull[k - 2], hull[k - 1], pts[i]))
            --k;
        hull[k++] = pts[i];
    }
    std::vector<glm::dvec3> out;
    out.reserve(k);
    for (std::size_t i = 0; i + 1 < k; ++i) // the last point repeats the first
        if (out.empty() || glm::distance(out.back(), hull[i].p) > epsilon)
            out.push_back(hull[i].p);
    while (out.size() > 1 && glm::distance(out.back(), out.front()) <= epsilon)
        out.pop_back();
    return out;
}

} // namespace

Side classify(const ConvexPolyhedron& shape, const Plane& plane, double epsilon) {
    bool any_front = false, any_back = false;
    for (const Face& f : shape.faces()) {
        for (const auto& v : f.vertices) {
            const double d = plane.distance(v);
            any_front |= d > epsilon;
            any_back |= d < -epsilon;
        }
        if (any_front && any_back)
            return Side::spanning; // (checked once per face: cheap early exit)
    }
    return any_front ? Side::front : Side::back;
}

bool face_on_plane(const Face& face, const Plane& plane, double epsilon) {
    return std::all_of(face.vertices.begin(), face.vertices.end(),
                       [&](const glm::dvec3& p) { return std::abs(plane.distance(p)) <= epsilon; });
}

SplitResult split(ConvexPolyhedron shape, const Plane& plane, double epsilon) {
    SplitResult result;
    switch (classify(shape, plane, epsilon)) {
    case Side::front:
        result.front = std::move(shape);
        return result;
    case Side::back:
        result.back = std::move(shape);
        return result;
    case Side::spanning:
        break;
    }
    std::vector<Face> front_faces, back_faces;
    front_faces.reserve(shape.faces().size() + 1);
    back_faces.reserve(shape.faces().size() + 1);
    thread_local std::vector<glm::dvec3> on_plane; // cap corner candidates
    thread_local std::vector<double> d;            // scratch, reused across calls
    thread_local std::vector<int> s;
    on_plane.clear();
    for (const Face& face : shape.faces()) {
        const std::size_t n = face.vertices.size();
        d.resize(n);
        s.resize(n);
        bool any_front = false, any_back = false;
        for (std::size_t i = 0; i < n; ++i) {
            d[i] = plane.distance(face.vertices[i]);
            s[i] = sign_of(d[i], epsilon);
            any_front |= s[i] > 0;
            any_back |= s[i] < 0;
            if (s[i] == 0)
                on_plane.push_back(face.vertices[i]);
        }
        if (!any_front && !any_back)
            continue; // on the plane: the caps take its place
        if (!any_back) {
            front_faces.push_back(face);
            continue;
        }
        if (!any_front) {
            back_faces.push_back(face);
            continue;
        }
        Face f{{}, face.plane, face.boundary, face.open};
        Face b{{}, face.plane, face.boundary, face.open};
        f.vertices.reserve(n + 1);
        b.vertices.reserve(n + 1);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            if (s[i] >= 0)
                f.vertices.push_back(face.vertices[i]);
            if (s[i] <= 0)
                b.vertices.push_back(face.vertices[i]);
            if (s[i] * s[j] < 0) {
                const double t = d[i] / (d[i] - d[j]);
                const glm::dvec3 x = face.vertices[i] + t * (face.vertices[j] - face.vertices[i]);
                f.vertices.push_back(x);
                b.vertices.push_back(x);
                on_plane.push_back(x);
            }
        }
        assert(f.vertices.size() >= 3 && b.vertices.size() >= 3 && "split(): face lost corners");
        front_faces.push_back(std::move(f));
        back_faces.push_back(std::move(b));
    }
    std::vector<glm::dvec3> cap = cap_polygon(on_plane, plane, epsilon);
    if (cap.size() >= 3) {
        back_faces.push_back(Face{cap, plane, kCutFace, false});
        std::reverse(cap.begin(), cap.end());
        front_faces.push_back(Face{std::move(cap), plane.flipped(), kCutFace, false});
    }
    result.front = ConvexPolyhedron(std::move(front_faces));
    result.back = ConvexPolyhedron(std::move(back_faces));
    return result;
}

} // namespace volfuse::fusion
