// What the mesh readers (ply.cpp, obj.cpp, stl.cpp, off.cpp) share: counts checked against the
// bytes that could hold them before anything is allocated, vertex indices checked against the
// vertex count, positions, normals and colours checked as they are read, polygons fanned into
// triangles, and progress reported every so many items. Nothing here trusts the file.
//
// The per-item checks take `where` as a callable returning the InputError location ("FILE:LINE"
// or "FILE, byte offset N"), so that the location is only built when a check fails.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <volfuse/mesh.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// "FILE:LINE", the `where` of an InputError in a text format.
std::string at_line(const std::string& file, int line);
// "FILE, byte offset N", the `where` of an InputError in a binary format.
std::string at_byte(const std::string& file, std::size_t offset);

// `count` items of `what` (for messages, e.g. "faces"), each taking at least `min_bytes` bytes,
// as a size_t; throws InputError(where, ...) when they cannot fit in `bytes_left` bytes. Call it
// before reserving or resizing anything by a count read from a file.
std::size_t checked_count(std::int64_t count, std::size_t min_bytes, std::size_t bytes_left,
                          const std::string& where, const std::string& what);

// A vertex count as the 32-bit index range of TriangleMesh allows; throws beyond it.
std::uint32_t checked_vertex_count(std::uint64_t count, const std::string& where);

[[noreturn]] void throw_bad_index(std::int64_t index, std::size_t vertex_count,
                                  const std::string& where);
[[noreturn]] void throw_bad_vector(const char* what, const glm::dvec3& v, const char* expected,
                                   const std::string& where);
[[noreturn]] void throw_bad_polygon(std::size_t corner_count, const std::string& where);

inline bool all_finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// `index` (0-based) when it is in [0, vertex_count); throws InputError(where(), ...) otherwise.
template <class Where>
std::uint32_t checked_index(std::int64_t index, std::size_t vertex_count, Where&& where) {
    if (index < 0 || std::uint64_t(index) >= vertex_count)
        throw_bad_index(index, vertex_count, where());
    return std::uint32_t(index);
}

// `p` when every coordinate is finite; throws otherwise.
template <class Where> glm::dvec3 checked_position(const glm::dvec3& p, Where&& where) {
    if (!all_finite(p))
        throw_bad_vector("vertex position", p, "finite numbers", where());
    return p;
}

// `n` scaled to unit length, or (0, 0, 0) when it is zero (real files hold such normals: they
// are filled from the faces by fill_missing_normals()); throws unless it is finite.
template <class Where> glm::dvec3 unit_normal(const glm::dvec3& n, Where&& where) {
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!all_finite(n) || !std::isfinite(length))
        throw_bad_vector("normal", n, "finite numbers", where());
    return length > 0.0 ? n / length : glm::dvec3(0.0);
}

// Replaces each zero normal of `mesh` (there are none when normals is empty) by the normalised
// sum of the area-weighted normals of the triangles using the vertex; a vertex in no triangle
// of non-zero area (which no renderer shades) gets (0, 0, 1). Afterwards every normal is unit.
void fill_missing_normals(TriangleMesh& mesh);

// `rgb` as float when every channel is in [0, 1]; throws otherwise.
template <class Where> glm::vec3 checked_color(const glm::dvec3& rgb, Where&& where) {
    for (int c = 0; c < 3; ++c)
        if (!(rgb[c] >= 0.0 && rgb[c] <= 1.0))
            throw_bad_vector("colour", rgb, "channels in [0, 1]", where());
    return glm::vec3(rgb);
}

// Appends the polygon `corners` (indices already checked) as the triangle fan (c0, ci, ci+1),
// which keeps the polygon's winding. Throws InputError(where, ...) below 3 corners.
template <class Where>
void add_polygon(std::vector<glm::uvec3>& triangles, std::span<const std::uint32_t> corners,
                 Where&& where) {
    if (corners.size() < 3)
        throw_bad_polygon(corners.size(), where());
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        triangles.emplace_back(corners[0], corners[i], corners[i + 1]);
}

// Calls `progress` (which may be empty) with done / total every 65536 items, and with 1 at the end.
class ProgressTicker {
public:
    ProgressTicker(const Progress& progress, std::size_t total)
        : progress_(progress), total_(total) {}
    void tick() {
        if (++done_ % 65536 == 0 && progress_ && total_ > 0)
            progress_(done_ < total_ ? double(done_) / double(total_) : 1.0);
    }
    void finish() const {
        if (progress_)
            progress_(1.0);
    }

private:
    const Progress& progress_; // outlives the ticker
    std::size_t total_;
    std::size_t done_ = 0;
};

} // namespace volfuse::io
