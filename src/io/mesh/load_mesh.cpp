// volfuse::load_mesh() (include/volfuse/mesh.hpp): picks the reader from the file's extension,
// compared without case, and checks that what the reader returns keeps the TriangleMesh
// contract. The readers, one a file:
//
//   .ply  ply.cpp    ascii, binary_little_endian, binary_big_endian. Vertex x, y, z of any
//                    numeric type; optional nx ny nz; optional red green blue (or diffuse_*):
//                    uchar / 255, ushort / 65535, float and double as they are. Faces from the
//                    list vertex_indices or vertex_index of any integer types. Other elements
//                    and properties (lists too) are skipped; triangle strips are refused.
//   .obj  obj.cpp    v (x y z [w] or x y z r g b), vn, f in the v, v/vt, v//vn, v/vt/vn forms,
//                    negative indices. When every face corner names a normal, each distinct
//                    (v, vn) pair is one vertex; otherwise there are no normals.
//   .stl  stl.cpp    binary when the size is 84 + 50 n for the count n at byte 80 (even if the
//                    header says "solid"), else ascii; equal positions are merged so triangles
//                    share indices; facet normals are not kept.
//   .off  off.cpp    [ST][C][N]OFF (OFF, COFF, NOFF, ...) ascii, '#' comments; vertex colours
//                    as integers / 255 or reals as they are; face colours are not kept.
//
// Every reader fans polygons of more than 3 vertices (c0, ci, ci+1), checks every count against
// the bytes left before allocating, every index against the vertex count, positions finite,
// normals finite (then scaled to unit length; zero normals, which real files hold, are filled
// from the adjacent faces by fill_missing_normals()) and colours in [0, 1], and throws
// InputError naming the file, the line (text) or byte offset (binary), and what was expected.
// Colours are returned as the file stores them (no sRGB decoding).
#include <cassert>
#include <system_error>

#include <volfuse/error.hpp>
#include <volfuse/mesh.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/mesh/obj.hpp"
#include "io/mesh/off.hpp"
#include "io/mesh/ply.hpp"
#include "io/mesh/stl.hpp"
#include "io/text_fields.hpp"

namespace volfuse {

namespace {

using Reader = TriangleMesh (*)(const std::filesystem::path&, const Progress&);

Reader pick_reader(const std::filesystem::path& path) {
    const std::string extension = io::lowercase(path.extension().string());
    if (extension == ".ply")
        return io::read_ply;
    if (extension == ".obj")
        return io::read_obj;
    if (extension == ".stl")
        return io::read_stl;
    if (extension == ".off")
        return io::read_off;
    throw InputError(path.string(),
                     "unknown mesh format '" + extension + "': expected .ply, .obj, .stl or .off");
}

[[maybe_unused]] bool keeps_contract(const TriangleMesh& mesh) {
    const std::size_t n = mesh.positions.size();
    for (const glm::uvec3& t : mesh.triangles)
        if (t.x >= n || t.y >= n || t.z >= n)
            return false;
    return (mesh.normals.empty() || mesh.normals.size() == n) &&
           (mesh.colors.empty() || mesh.colors.size() == n);
}

} // namespace

TriangleMesh load_mesh(const std::filesystem::path& path, const Progress& progress) {
    const Reader reader = pick_reader(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string(), "no such file");
    TriangleMesh mesh = reader(path, progress);
    io::fill_missing_normals(mesh);
    assert(keeps_contract(mesh) && "load_mesh(): the reader broke the TriangleMesh contract");
    return mesh;
}

} // namespace volfuse
