// Triangle meshes as they come from files or from the geometry generators, before a
// scene places them (DESIGN.md §1 "Geometry": triangles only inside the renderers).
// Positions are in the file's own units and frame; a scene's transform maps them to
// world space.
#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

#include <volfuse/progress.hpp>

namespace volfuse {

struct TriangleMesh {
    std::vector<glm::dvec3> positions;
    // Vertex indices, counter-clockwise seen from the outside (front) side. Every index
    // is < positions.size(); degenerate triangles are kept as the file gives them.
    std::vector<glm::uvec3> triangles;
    // Per-vertex unit normals from the file, or empty (renderers then use face normals).
    std::vector<glm::dvec3> normals;
    // Per-vertex colours (linear 0..1 rgb) from the file, or empty.
    std::vector<glm::vec3> colors;
};

// Reading triangle meshes; the format comes from the file name:
//   .ply  PLY, ascii and binary (both byte orders); faces with more than 3 vertices
//         are fanned into triangles
//   .obj  Wavefront OBJ (v, vn, f with any of the v/vt/vn forms; negative indices)
//   .stl  STL, ascii and binary
//   .off  OFF (and COFF, NOFF)
// Every reader checks every count and index against the file's size before allocating
// and throws InputError naming the file, the line (text formats) and what was expected.
TriangleMesh load_mesh(const std::filesystem::path& path, const Progress& progress = {});

} // namespace volfuse
