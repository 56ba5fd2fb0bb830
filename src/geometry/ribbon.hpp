// Backbone ribbons for proteins (cartoon style): a smooth curve through the C-alpha atoms
// of a chain, swept by a flat section that is wide in helices and strands and a thin round
// tube in coils. The flat side follows the peptide planes (the carbonyl O of each
// residue) where they are known, and parallel transport otherwise.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include <volfuse/mesh.hpp>

namespace volfuse::geometry {

enum class Secondary { Coil, Helix, Sheet };

struct BackboneResidue {
    glm::dvec3 ca{0.0};
    std::optional<glm::dvec3> o; // carbonyl oxygen, when the file has it
    Secondary secondary = Secondary::Coil;
};

struct RibbonStyle {
    double helix_width = 2.2, sheet_width = 1.8; // Å, across the flat side
    double thickness = 0.35;                     // Å, of helices and strands
    double coil_radius = 0.3;                    // Å
    int samples_per_residue = 6;                 // curve points between two C-alphas
    int sides = 8;                               // section vertices
};

// The simple rule used when a file has no HELIX/SHEET records: residue i starts a helix
// when its C-alphas i..i+3 are 4.5..6.2 Å apart from i to i+3 (an alpha helix has about
// 5.0-5.4), runs of at least 4; a strand where consecutive i to i+2 distances exceed
// 6.4 Å (extended chains have about 6.4-7.0), runs of at least 3.
std::vector<Secondary> guess_secondary(const std::vector<glm::dvec3>& ca);

// A closed, outward-wound ribbon along one chain (at least 2 residues; returns an empty
// mesh otherwise) with unit normals. The curve is the centripetal-free uniform
// Catmull-Rom spline through the C-alphas (end points repeated).
TriangleMesh make_ribbon(const std::vector<BackboneResidue>& chain, const RibbonStyle& style = {});

} // namespace volfuse::geometry
