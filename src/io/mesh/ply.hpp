// The PLY reader (ply.cpp): ascii, binary_little_endian and binary_big_endian.
#pragma once

#include <filesystem>

#include <volfuse/mesh.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// Reads the "vertex" element (x, y, z of any numeric type; optional nx, ny, nz; optional
// red, green, blue or diffuse_red, diffuse_green, diffuse_blue as uchar / 255, ushort / 65535, or
// float and double as they are) and the "face" element (the list vertex_indices or
// vertex_index, any integer types; faces of more than 3 vertices fanned). Every other element
// and property, lists included, is skipped. Throws InputError naming the file and the line
// (ascii) or byte offset (binary).
// Normals are scaled to unit length; zero normals stay zero here (load_mesh() fills them).
TriangleMesh read_ply(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
