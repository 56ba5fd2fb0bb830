// The checks and helpers the mesh readers share (see mesh_common.hpp).
#include "io/mesh/mesh_common.hpp"

#include <limits>

#include <volfuse/error.hpp>

namespace volfuse::io {

std::string at_line(const std::string& file, int line) {
    return file + ":" + std::to_string(line);
}

std::string at_byte(const std::string& file, std::size_t offset) {
    return file + ", byte offset " + std::to_string(offset);
}

std::size_t checked_count(std::int64_t count, std::size_t min_bytes, std::size_t bytes_left,
                          const std::string& where, const std::string& what) {
    if (count < 0)
        throw InputError(where,
                         std::to_string(count) + " " + what + ": expected a count of zero or more");
    const std::uint64_t n = std::uint64_t(count);
    if (n > std::numeric_limits<std::size_t>::max() ||
        (min_bytes > 0 && n > bytes_left / min_bytes))
        throw InputError(where, std::to_string(count) + " " + what + " need at least " +
                                    std::to_string(min_bytes) + " bytes each, but only " +
                                    std::to_string(bytes_left) + " bytes are left in the file");
    return std::size_t(n);
}

std::uint32_t checked_vertex_count(std::uint64_t count, const std::string& where) {
    if (count > std::numeric_limits<std::uint32_t>::max())
        throw InputError(where, std::to_string(count) +
                                    " vertices: expected at most 2^32 - 1 (32-bit indices)");
    return std::uint32_t(count);
}

void throw_bad_index(std::int64_t index, std::size_t vertex_count, const std::string& where) {
    throw InputError(where, "vertex index " + std::to_string(index) +
                                " out of range: expected 0 to " +
                                std::to_string(std::int64_t(vertex_count) - 1) + " (" +
                                std::to_string(vertex_count) + " vertices)");
}

void throw_bad_vector(const char* what, const glm::dvec3& v, const char* expected,
                      const std::string& where) {
    throw InputError(where, std::string(what) + " (" + std::to_string(v.x) + ", " +
                                std::to_string(v.y) + ", " + std::to_string(v.z) + "): expected " +
                                expected);
}

void throw_bad_polygon(std::size_t corner_count, const std::string& where) {
    throw InputError(where, "face with " + std::to_string(corner_count) +
                                " vertices: expected at least 3");
}

void fill_missing_normals(TriangleMesh& mesh) {
    std::vector<std::size_t> missing;
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        if (mesh.normals[i] == glm::dvec3(0.0))
            missing.push_back(i);
    if (missing.empty())
        return;
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        const glm::dvec3 twice_area_normal = glm::cross(b - a, c - a);
        for (int k = 0; k < 3; ++k)
            sums[t[k]] += twice_area_normal;
    }
    for (std::size_t i : missing) {
        const double length = glm::length(sums[i]);
        mesh.normals[i] =
            length > 0.0 && std::isfinite(length) ? sums[i] / length : glm::dvec3(0.0, 0.0, 1.0);
    }
}

} // namespace volfuse::io
