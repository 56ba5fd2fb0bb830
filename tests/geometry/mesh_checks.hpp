// Checks on triangle meshes shared by the geometry tests: closed and consistently wound
// (every edge used exactly twice, once each way), signed volume by the divergence
// theorem, surface area, and agreement of vertex normals with face normals.
#pragma once

#include <gtest/gtest.h>

#include <volfuse/mesh.hpp>

namespace volfuse::testing {

// Success when every directed edge (a, b) of a triangle occurs exactly once and (b, a)
// occurs exactly once too; otherwise names the first offending edge.
::testing::AssertionResult is_closed(const TriangleMesh& mesh);

// Volume enclosed by a closed mesh, positive when wound counter-clockwise seen from
// outside: the sum over triangles of dot(a, cross(b, c)) / 6.
double signed_volume(const TriangleMesh& mesh);

double surface_area(const TriangleMesh& mesh);

// Mean over the corners of non-degenerate triangles of dot(unit face normal, vertex
// normal): 1 when the normals equal the face normals everywhere.
double mean_normal_agreement(const TriangleMesh& mesh);

// Success when there is one normal per position and every normal has unit length
// within 1e-9.
::testing::AssertionResult has_unit_normals(const TriangleMesh& mesh);

} // namespace volfuse::testing
