// The STL reader (stl.cpp): ascii and binary.
#pragma once

#include <filesystem>

#include <volfuse/mesh.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// A file whose size is exactly 84 + 50 n bytes, n being the triangle count at byte 80, is binary
// (even when its 80-byte header starts with "solid", as many binary files' do); otherwise one
// that starts with "solid" is ascii (one or more solids); anything else is refused, naming
// the size a binary file with that count would have. STL repeats every position in every
// triangle: exactly equal positions are merged (in first-seen order) so that triangles share
// indices. The facet normals and binary attribute bytes are not kept (normals stay empty:
// renderers use face normals); the winding is the file's.
TriangleMesh read_stl(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
