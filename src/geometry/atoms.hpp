// Molecules as triangles: spheres for atoms, cylinders for sticks (bonds), the bonds
// themselves found from covalent radii, and the per-element radii and colours they need.
// Lengths are in the molecule's units (angstroms for PDB and mmCIF files).
#pragma once

#include <glm/glm.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include <volfuse/mesh.hpp>

namespace volfuse::geometry {

// One icosphere (shapes.hpp make_sphere(), `subdivisions` 0..6) per centre, scaled to
// its radius (> 0) and moved there; all share one template, so each sphere has the same
// vertex and triangle count, in the order of `centres`. `radii` has one entry per
// centre. `colors`, when not empty, has one entry per centre and fills mesh.colors.
// Normals are filled in.
TriangleMesh make_spheres(const std::vector<glm::dvec3>& centres, const std::vector<double>& radii,
                          int subdivisions, const std::vector<glm::vec3>& colors = {});

// One closed cylinder (a two-point tube, tubes.hpp append_tube()) per segment from
// `first` to `second`; segments of (near) zero length are left out. `colors`, when not
// empty, has one entry per segment and fills mesh.colors. radius > 0, sides >= 3.
TriangleMesh make_cylinders(const std::vector<std::pair<glm::dvec3, glm::dvec3>>& segments,
                            double radius, int sides, const std::vector<glm::vec3>& colors = {});

// Bonds by distance: atoms i < j are bonded when 0.4 <= |p_i - p_j| <= r_i + r_j +
// tolerance (the rule of RasMol and Jmol, lengths in angstroms; closer pairs are taken
// as alternate locations, not bonds). `covalent_radii` has one entry per position. A
// uniform grid of cells as wide as the longest possible bond hashes the atoms, so the
// cost is linear in the atom count for molecules of bounded density. Pairs come sorted.
std::vector<std::pair<int, int>> covalent_bonds(const std::vector<glm::dvec3>& positions,
                                                const std::vector<double>& covalent_radii,
                                                double tolerance = 0.45);

// Covalent radius in angstroms of an element symbol (case and surrounding blanks
// ignored, as PDB's right-justified element column gives them): H 0.31, C 0.76, N 0.71,
// O 0.66, P 1.07, S 1.05 (Cordero et al. 2008, carbon sp3); any other symbol 0.77.
double element_radius(std::string_view symbol);

// CPK colour of an element symbol, rgb in [0, 1] (Jmol's colours, taken as they are
// like every colour in volfuse): H white, C grey, N blue, O red, P orange, S yellow;
// any other symbol deep pink.
glm::vec3 element_color(std::string_view symbol);

} // namespace volfuse::geometry
