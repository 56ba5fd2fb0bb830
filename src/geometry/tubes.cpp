// Tubes around polylines by parallel-transported frames (see tubes.hpp).
#include "geometry/tubes.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace volfuse::geometry {
namespace {

// Rotates `v` by the smallest rotation taking unit `from` to unit `to`; when they are
// opposite, by half a turn about `v` itself (which leaves v as it is).
glm::dvec3 rotate_between(const glm::dvec3& v, const glm::dvec3& from, const glm::dvec3& to) {
    const double c = glm::dot(from, to);
    if (1.0 + c < 1e-12)
        return v;
    // Rodrigues' formula with axis k = from x to, |k| = sin: the (1 - cos) / sin^2 term
    // written as 1 / (1 + cos), exact and stable as the angle goes to zero.
    const glm::dvec3 k = glm::cross(from, to);
    return c * v + glm::cross(k, v) + k * (glm::dot(k, v) / (1.0 + c));
}

// A unit vector at right angles to unit `t`: across the axis least aligned with it.
glm::dvec3 any_normal(const glm::dvec3& t) {
    const glm::dvec3 a = glm::abs(t);
    const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                            : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    return glm::normalize(glm::cross(t, axis));
}

// `n` made exactly unit and at right angles to unit `t` (removes rounding drift).
glm::dvec3 orthonormalize(const glm::dvec3& n, const glm::dvec3& t) {
    const glm::dvec3 m = n - glm::dot(n, t) * t;
    const double length = glm::length(m);
    return length > 1e-12 ? m / length : any_normal(t);
}

} // namespace

std::vector<glm::dvec3> distinct_points(const std::vector<glm::dvec3>& line) {
    std::vector<glm::dvec3> kept;
    if (line.empty())
        return kept;
    glm::dvec3 lo = line.front(), hi = line.front();
    for (const glm::dvec3& p : line) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double tolerance = 1e-9 * glm::length(hi - lo);
    kept.push_back(line.front());
    for (const glm::dvec3& p : line)
        if (glm::length(p - kept.back()) > tolerance)
            kept.push_back(p);
    return kept;
}

std::vector<LineFrame> transport_frames(const std::vector<glm::dvec3>& line) {
    const std::vector<glm::dvec3> points = distinct_points(line);
    std::vector<LineFrame> frames;
    if (points.size() < 2)
        return frames;
    const std::size_t n = points.size();
    std::vector<glm::dvec3> directions(n - 1); // unit direction of segment i -> i + 1
    for (std::size_t i = 0; i + 1 < n; ++i)
        directions[i] = glm::normalize(points[i + 1] - points[i]);

    frames.resize(n);
    frames[0] = {points[0], directions[0], any_normal(directions[0])};
    for (std::size_t i = 1; i < n; ++i) {
        const LineFrame& previous = frames[i - 1];
        const glm::dvec3& in = directions[i - 1];
        glm::dvec3 tangent = in;
        if (i + 1 < n) {
            const glm::dvec3 sum = in + directions[i];
            if (glm::length(sum) > 1e-8) {
                tangent = glm::normalize(sum);
            } else {
                // Turning back: the halfway direction, a quarter turn of `in` about the
                // normal carried onto `in`, so that the whole turn is about that normal.
                const glm::dvec3 m =
                    orthonormalize(rotate_between(previous.normal, previous.tangent, in), in);
                tangent = glm::normalize(glm::cross(m, in));
            }
        }
        const glm::dvec3 normal =
            orthonormalize(rotate_between(previous.normal, previous.tangent, tangent), tangent);
        frames[i] = {points[i], tangent, normal};
    }
    return frames;
}

bool append_tube(TriangleMesh& mesh, const std::vector<glm::dvec3>& line, double radius,
                 int sides) {
    assert(radius > 0 && sides >= 3 && "append_tube(): bad parameters");
    assert(mesh.normals.size() == mesh.positions.size() &&
           "append_tube(): mesh normals must match its positions");
    const std::vector<LineFrame> frames = transport_frames(line);
    if (frames.size() < 2)
        return false;
    const auto ring_size = unsigned(sides);
    const auto base = unsigned(mesh.positions.size());
    const auto rings = unsigned(frames.size());

    // Rings: vertex k of ring i at angle 2 pi k / sides from the normal towards the
    // binormal, counter-clockwise about the tangent.
    for (const LineFrame& f : frames) {
        const glm::dvec3 binormal = glm::cross(f.tangent, f.normal);
        for (unsigned k = 0; k < ring_size; ++k) {
            const double a = 2.0 * std::numbers::pi * double(k) / double(ring_size);
            const glm::dvec3 radial = std::cos(a) * f.normal + std::sin(a) * binormal;
            mesh.positions.push_back(f.point + radius * radial);
            mesh.normals.push_back(radial);
        }
    }
    const unsigned start_centre = base + rings * ring_size, end_centre = start_centre + 1;
    mesh.positions.push_back(frames.front().point);
    mesh.normals.push_back(-frames.front().tangent);
    mesh.positions.push_back(frames.back().point);
    mesh.normals.push_back(frames.back().tangent);

    auto vertex = [&](unsigned ring, unsigned k) {
        return base + ring * ring_size + k % ring_size;
    };
    for (unsigned i = 0; i + 1 < rings; ++i)
        for (unsigned k = 0; k < ring_size; ++k) {
            const unsigned a = vertex(i, k), b = vertex(i, k + 1), c = vertex(i + 1, k + 1),
                           d = vertex(i + 1, k);
            mesh.triangles.emplace_back(a, b, c);
            mesh.triangles.emplace_back(a, c, d);
        }
    for (unsigned k = 0; k < ring_size; ++k) {
        mesh.triangles.emplace_back(start_centre, vertex(0, k + 1), vertex(0, k));
        mesh.triangles.emplace_back(end_centre, vertex(rings - 1, k), vertex(rings - 1, k + 1));
    }
    return true;
}

TriangleMesh make_tubes(const std::vector<std::vector<glm::dvec3>>& lines, double radius,
                        int sides) {
    TriangleMesh mesh;
    for (const std::vector<glm::dvec3>& line : lines)
        append_tube(mesh, line, radius, sides);
    return mesh;
}

} // namespace volfuse::geometry
