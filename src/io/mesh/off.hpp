// The OFF reader (off.cpp): Geomview's Object File Format, ascii.
#pragma once

#include <filesystem>

#include <volfuse/mesh.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// Reads the keyword line ([ST][C][N]OFF, optionally followed by the counts), the counts
// "vertices faces [edges]", one vertex a line (x y z, then nx ny nz for N, r g b [a] for C,
// s t for ST) and one face a line (n i1 ... in, then an optional face colour, which is not
// kept). '#' starts a comment; blank lines are skipped. Vertex colours written as integers are
// divided by 255, those with a decimal point or exponent are taken as they are; alpha is not
// kept. Faces of more than 3 vertices are fanned. 4OFF, nOFF and binary OFF are refused.
// Throws InputError naming the file and the line.
// Normals are scaled to unit length; zero normals stay zero here (load_mesh() fills them).
TriangleMesh read_off(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
