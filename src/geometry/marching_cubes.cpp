// Marching cubes with cell cases derived from a face rule (see marching_cubes.hpp).
//
// Cells span 2 x 2 x 2 voxel centres; corner c of a cell sits at offset (c & 1, c >> 1 & 1,
// c >> 2 & 1) from its lowest corner. The grid is padded by one layer of outside points
// on every side (index -1 and dims), so cells run from -1 to dims - 1 on each axis.
#include "geometry/marching_cubes.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace volfuse::geometry {
namespace {

// The cell's faces, corners counter-clockwise seen from outside the cell.
constexpr int kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                              {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};

// The 12 cell edges: lowest corner and axis (0 x, 1 y, 2 z).
struct CellEdge {
    int corner;
    int axis;
};

// A closed isoline loop on the cell's faces, as cell edge indices in order: the
// surface's boundary in the cell, counter-clockwise seen from outside (from the lower
// values). A loop crossing some face twice gets a centre vertex to fan around: a fan
// from one of its vertices could join two points of that face, and the cell across
// the face could make the same join, which would use that edge four times.
struct Loop {
    std::uint8_t size = 0;
    std::array<std::uint8_t, 12> edges{};
    bool centre = false;
};

struct CaseTable {
    std::array<CellEdge, 12> edges{};
    int edge_between[8][8]{}; // edge index of corners a and b, or -1
    // Loops of case m (bit c set when corner c is inside): loops[first[m] .. first[m + 1]).
    std::array<int, 257> first{};
    std::vector<Loop> loops;
};

// Derives every case. On each face, walking its corners counter-clockwise, an "entry"
// edge goes from an outside corner to an inside one and an "exit" edge back out; each
// entry is joined to the first exit after it (which keeps diagonal inside corners
// apart). A crossed edge is an entry on one of its two faces and an exit on the other,
// so the joins form closed loops; each loop, in entry-to-exit order, winds
// counter-clockwise seen from the outside region.
CaseTable make_case_table() {
    CaseTable table;
    for (auto& row : table.edge_between)
        for (int& e : row)
            e = -1;
    int count = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (int a = 0; a < 8; ++a)
            if (!(a & (1 << axis))) {
                const int b = a | (1 << axis);
                table.edges[std::size_t(count)] = {a, axis};
                table.edge_between[a][b] = table.edge_between[b][a] = count++;
            }
    assert(count == 12 && "make_case_table(): a cube has 12 edges");

    for (int mask = 0; mask < 256; ++mask) {
        table.first[std::size_t(mask)] = int(table.loops.size());
        auto inside = [mask](int corner) { return (mask >> corner & 1) != 0; };
        std::array<int, 12> next, face_of;
        next.fill(-1);
        for (int f = 0; f < 6; ++f) {
            const int* face = kFaces[f];
            for (int i = 0; i < 4; ++i) {
                if (inside(face[i]) || !inside(face[(i + 1) % 4]))
                    continue; // not an entry
                for (int j = i + 1; j < i + 4; ++j)
                    if (inside(face[j % 4]) && !inside(face[(j + 1) % 4])) {
                        const auto entry =
                            std::size_t(table.edge_between[face[i]][face[(i + 1) % 4]]);
                        next[entry] = table.edge_between[face[j % 4]][face[(j + 1) % 4]];
                        face_of[entry] = f; // the face of the join leaving `entry`
                        break;
                    }
            }
        }
        std::array<bool, 12> used{};
        for (int start = 0; start < 12; ++start) {
            if (next[std::size_t(start)] < 0 || used[std::size_t(start)])
                continue;
            Loop loop;
            int faces_crossed = 0; // bit f: the loop has crossed face f
            for (int e = start; !used[std::size_t(e)]; e = next[std::size_t(e)]) {
                assert(next[std::size_t(e)] >= 0 && "make_case_table(): open isoline loop");
                used[std::size_t(e)] = true;
                loop.edges[loop.size++] = std::uint8_t(e);
                const int bit = 1 << face_of[std::size_t(e)];
                loop.centre = loop.centre || (faces_crossed & bit) != 0;
                faces_crossed |= bit;
            }
            assert(loop.size >= 3 && loop.edges[0] == start &&
                   "make_case_table(): isoline loop does not close");
            table.loops.push_back(loop);
        }
    }
    table.first[256] = int(table.loops.size());
    return table;
}

const CaseTable& case_table() {
    static const CaseTable table = make_case_table();
    return table;
}

} // namespace

TriangleMesh marching_cubes(const Volume& volume, double iso, const glm::dmat4& world_from_index,
                            const Progress& progress) {
    assert(std::isfinite(iso) && "marching_cubes(): iso must be finite");
    assert(volume.values.size() == volume.voxel_count() && volume.dims.x >= 1 &&
           volume.dims.y >= 1 && volume.dims.z >= 1 && "marching_cubes(): bad volume");
    const CaseTable& table = case_table();
    const glm::ivec3 dims = volume.dims;

    // Voxel values with the padding; non-finite voxels count as outside, like the padding.
    auto real = [&](const glm::ivec3& p) {
        return glm::all(glm::greaterThanEqual(p, glm::ivec3(0))) &&
               glm::all(glm::lessThan(p, dims)) && std::isfinite(volume.at(p.x, p.y, p.z));
    };
    auto is_inside = [&](const glm::ivec3& p) {
        return real(p) && double(volume.at(p.x, p.y, p.z)) >= iso;
    };
    // Central differences in index units, one-sided at the border (0 on a 1-voxel axis).
    auto gradient = [&](const glm::ivec3& p) {
        glm::dvec3 g(0.0);
        for (int axis = 0; axis < 3; ++axis) {
            glm::ivec3 lo = p, hi = p;
            lo[axis] = std::max(p[axis] - 1, 0);
            hi[axis] = std::min(p[axis] + 1, dims[axis] - 1);
            if (hi[axis] > lo[axis])
                g[axis] =
                    (double(volume.at(hi.x, hi.y, hi.z)) - double(volume.at(lo.x, lo.y, lo.z))) /
                    double(hi[axis] - lo[axis]);
        }
        return g;
    };

    TriangleMesh mesh;
    std::vector<glm::dvec3> outward; // index-space outward normal per vertex, 0: use faces

    // Edge vertices of two planes of grid points (k = slab and slab + 1): 3 per point,
    // one per axis, owned by the edge's lower end; z edges live with the lower plane.
    const int px = dims.x + 2, py = dims.y + 2;
    const std::size_t plane_size = std::size_t(px) * std::size_t(py) * 3;
    std::vector<int> lower(plane_size, -1), upper(plane_size, -1);
    // Inside flags of the same two planes, per grid point.
    std::vector<std::uint8_t> inside_lower(std::size_t(px) * std::size_t(py)),
        inside_upper(inside_lower.size());
    auto fill_inside = [&](std::vector<std::uint8_t>& flags, int k) {
        for (int j = -1; j <= dims.y; ++j)
            for (int i = -1; i <= dims.x; ++i)
                flags[std::size_t(j + 1) * std::size_t(px) + std::size_t(i + 1)] =
                    is_inside({i, j, k});
    };

    auto edge_vertex = [&](const glm::ivec3& a, int axis, int slab) {
        std::vector<int>& plane = a.z == slab ? lower : upper;
        int& slot = plane[(std::size_t(a.y + 1) * std::size_t(px) + std::size_t(a.x + 1)) * 3 +
                          std::size_t(axis)];
        if (slot >= 0)
            return unsigned(slot);
        glm::ivec3 b = a;
        b[axis] += 1;
        glm::dvec3 position(a), normal(0.0);
        if (real(a) && real(b)) {
            const double va = volume.at(a.x, a.y, a.z), vb = volume.at(b.x, b.y, b.z);
            const double t = (iso - va) / (vb - va); // va, vb on opposite sides: vb != va
            position[axis] += t;
            normal = -((1.0 - t) * gradient(a) + t * gradient(b));
            if (!(glm::length(normal) > 0.0) || !std::isfinite(glm::length(normal)))
                normal = glm::dvec3(0.0);
        } else {
            position[axis] += 0.5; // on the volume's box
        }
        assert(mesh.positions.size() < std::size_t(std::numeric_limits<int>::max()) &&
               "marching_cubes(): more than 2^31 vertices");
        slot = int(mesh.positions.size());
        mesh.positions.push_back(position);
        outward.push_back(normal);
        return unsigned(slot);
    };

    fill_inside(inside_lower, -1);
    for (int slab = -1; slab < dims.z; ++slab) {
        fill_inside(inside_upper, slab + 1);
        for (int j = -1; j < dims.y; ++j)
            for (int i = -1; i < dims.x; ++i) {
                int mask = 0;
                for (int c = 0; c < 8; ++c) {
                    const auto& flags = (c & 4) ? inside_upper : inside_lower;
                    const std::size_t at = std::size_t(j + 1 + (c >> 1 & 1)) * std::size_t(px) +
                                           std::size_t(i + 1 + (c & 1));
                    mask |= int(flags[at]) << c;
                }
                if (mask == 0 || mask == 255)
                    continue;
                for (int l = table.first[std::size_t(mask)]; l < table.first[std::size_t(mask) + 1];
                     ++l) {
                    const Loop& loop = table.loops[std::size_t(l)];
                    unsigned vertex[12];
                    for (int v = 0; v < loop.size; ++v) {
                        const CellEdge& edge = table.edges[loop.edges[std::size_t(v)]];
                        const glm::ivec3 a(i + (edge.corner & 1), j + (edge.corner >> 1 & 1),
                                           slab + (edge.corner >> 2 & 1));
                        vertex[v] = edge_vertex(a, edge.axis, slab);
                    }
                    if (!loop.centre) {
                        for (int v = 1; v + 1 < loop.size; ++v)
                            mesh.triangles.emplace_back(vertex[0], vertex[v], vertex[v + 1]);
                        continue;
                    }
                    glm::dvec3 centre(0.0);
                    for (int v = 0; v < loop.size; ++v)
                        centre += mesh.positions[vertex[v]];
                    const auto c = unsigned(mesh.positions.size());
                    mesh.positions.push_back(centre / double(loop.size));
                    outward.push_back(glm::dvec3(0.0)); // normal from the faces
                    for (int v = 0; v < loop.size; ++v)
                        mesh.triangles.emplace_back(c, vertex[v], vertex[(v + 1) % loop.size]);
                }
            }
        std::swap(lower, upper);
        std::fill(upper.begin(), upper.end(), -1);
        std::swap(inside_lower, inside_upper);
        if (progress)
            progress(double(slab + 2) / double(dims.z + 1));
    }

    // To world space: positions by the affine map, normals by its inverse transpose,
    // winding reversed under a mirror.
    const glm::dmat3 linear(world_from_index);
    const glm::dmat3 normal_matrix = glm::inverse(glm::transpose(linear));
    for (glm::dvec3& p : mesh.positions)
        p = glm::dvec3(world_from_index * glm::dvec4(p, 1.0));
    if (glm::determinant(linear) < 0.0)
        for (glm::uvec3& t : mesh.triangles)
            std::swap(t.y, t.z);
    mesh.normals.assign(mesh.positions.size(), glm::dvec3(0.0));
    bool any_from_faces = false;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        if (outward[v] == glm::dvec3(0.0))
            any_from_faces = true;
        else
            mesh.normals[v] = glm::normalize(normal_matrix * outward[v]);
    }
    if (any_from_faces) {
        std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
        for (const glm::uvec3& t : mesh.triangles) {
            const glm::dvec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                            mesh.positions[t.z] - mesh.positions[t.x]);
            for (int v = 0; v < 3; ++v)
                sums[t[v]] += n;
        }
        for (std::size_t v = 0; v < mesh.positions.size(); ++v)
            if (outward[v] == glm::dvec3(0.0)) {
                const double length = glm::length(sums[v]);
                // A vertex of degenerate triangles only: any unit vector will do.
                mesh.normals[v] = length > 0.0 ? sums[v] / length : glm::dvec3(0.0, 0.0, 1.0);
            }
    }
    return mesh;
}

} // namespace volfuse::geometry
