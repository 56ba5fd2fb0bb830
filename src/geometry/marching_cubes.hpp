// Isosurfaces of volumes by marching cubes on the voxel-centre grid: a closed, welded,
// outward-oriented triangle mesh of the boundary of {value >= iso}.
//
// The 256 cell cases are not the classic hand-made tables: they are derived once, at
// first use, from a rule on the cell's faces. On a face with two inside corners on a
// diagonal the inside corners are kept apart (the isoline cuts each off on its own);
// as the rule looks only at the face's four corners, the two cells sharing a face
// always cut it the same way, so the surface has no cracks. The isolines on the six
// faces chain into closed loops, each fanned into triangles from one of its vertices,
// or around a new vertex at its centre when it crosses some face twice (rare).
#pragma once

#include <glm/glm.hpp>

#include <volfuse/mesh.hpp>
#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::geometry {

// The surface between inside voxels (value >= iso) and outside ones (value < iso), on
// the grid of voxel centres (index space, Volume's integer indices). Outside the
// volume counts as outside, so a surface reaching the border is closed by a cap on
// the volume's box (index -0.5 and dims - 0.5) and the mesh is always closed: every
// edge is used by exactly two triangles, once each way (vertices are shared along
// each grid edge, between all cells using it). Vertices on grid edges lie where the
// linear interpolation of the two voxel values equals iso (possibly on a voxel, making
// degenerate triangles, which are kept).
//
// Positions are world_from_index applied to index space (pass volume.world_from_index
// for the file's world frame, or a scene's composed transform). Triangles are
// counter-clockwise seen from outside, in world space (the winding is reversed when
// world_from_index mirrors). Normals point outward, that is towards lower values:
// minus the volume's central-difference gradient (one-sided at the border),
// interpolated along the edge and taken to world space by the inverse transpose; on
// the caps, at loop centres and where the gradient vanishes, the area-weighted mean of
// the adjacent face normals. `progress` is called once per slab of cells along k. iso is finite.
TriangleMesh marching_cubes(const Volume& volume, double iso, const glm::dmat4& world_from_index,
                            const Progress& progress = {});

} // namespace volfuse::geometry
