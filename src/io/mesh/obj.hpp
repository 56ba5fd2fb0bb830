// The Wavefront OBJ reader (obj.cpp).
#pragma once

#include <filesystem>

#include <volfuse/mesh.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// Reads v (x y z, x y z w with w ignored, or x y z r g b with colours in [0, 1]: all vertices
// or none), vn, and f with the corner forms v, v/vt, v//vn and v/vt/vn, positive (from 1) or
// negative (relative to the end) indices, faces of more than 3 corners fanned. OBJ gives a
// normal per face corner while TriangleMesh has one per vertex, so when every corner names a
// normal each distinct (v, vn) pair becomes one vertex (positions are repeated where the file
// shares a position between normals); when no corner or only some corners name one the mesh has
// no normals. vt, vp, g, o, s, usemtl, mtllib, l and p and the free-form attribute statements
// are skipped; free-form curves and surfaces (curv, curv2, surf) and unknown statements are
// refused, and so are line continuations (a trailing backslash). Throws InputError naming the
// file and the line.
// Normals are scaled to unit length; zero normals stay zero here (load_mesh() fills them).
TriangleMesh read_obj(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
