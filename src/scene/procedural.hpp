// Procedural test volumes: deterministic scalar fields on a regular grid, made without files
// (docs/scene-format.md, "Procedural volumes", is the contract these implement).
//
// The grid has `size` voxels with `spacing` world units between centres; its box is centred on
// the origin: world_from_index = translate(-(size - 1) / 2 * spacing) * scale(spacing). Fields
// are evaluated at voxel centres, in world units relative to the box, so they are the same on
// every machine (no std:: random distributions, whose output is implementation-defined).
//
// The `potential` kind is the exception: its grid covers a molecule's atoms (Å, the molecule's
// own frame) plus a margin, and its values are the Coulomb potential of the atoms' charges
// (make_potential(); procedural_potential.cpp).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <volfuse/molecule.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::scene {

enum class ProceduralKind {
    Sphere, // value * max(0, 1 - r): r = distance from the box centre, 1 on the inscribed ellipsoid
    Ramp,   // value * i / (nx - 1): 0 at the first voxel centre along x, value at the last
    Constant, // value everywhere
    Blobs,    // value * min(1, sum of 12 Gaussian blobs placed by `seed`)
    // value * sum_i q_i / max(r_i, 1 A) over the atoms of `molecule` (charges: atom_charge()),
    // in e/A; the grid spans the atoms' bounds plus `margin` on every side.
    Potential,
};

struct ProceduralSpec {
    ProceduralKind kind = ProceduralKind::Sphere;
    glm::ivec3 size{64};     // voxels, each >= 1
    glm::dvec3 spacing{1.0}; // world units between voxel centres, each > 0
    double value = 1.0;      // peak value
    std::uint64_t seed = 1;  // blobs only
    // Potential only: the .pdb/.cif file as the scene wrote it (resolved by build_scene()
    // against the scene's folder) and the margin around the atom bounds, Å (>= 0). `spacing`
    // is not used: it follows from the bounds and `size`.
    std::string molecule;
    double margin = 5.0;
};

inline constexpr int kProceduralBlobCount = 12;

std::optional<ProceduralKind> procedural_kind_from_name(std::string_view name);
const char* procedural_kind_name(ProceduralKind kind);

// A key equal for equal specs (to share one volume between scene entries).
std::string procedural_key(const ProceduralSpec& spec);

// The volume, with compute_range() done and source "procedural:KIND NXxNYxNZ".
// Not for ProceduralKind::Potential (make_potential()).
Volume make_procedural(const ProceduralSpec& spec);

// The charge of one atom in units of e, by the residue rule of docs/scene-format.md
// ("Procedural volumes", potential): ASP OD1/OD2 and GLU OE1/OE2 -0.5 each, LYS NZ +1,
// ARG NH1/NH2 +0.5 each, HIS 0, OXT -1, metal and halide ions (HETATM) by element, else 0.
// The N-terminal +1 needs the chain, so it is added by atom_charges(), not here.
double atom_charge(const Atom& atom);

// Every atom's charge (atom_charge() plus +1 on the N atom of each chain's first
// non-HETATM residue), in molecule.atoms order.
std::vector<double> atom_charges(const Molecule& molecule);

// The potential volume of spec (kind Potential) for molecule: voxel centres run from
// lo = min(atom positions) - margin to hi = max(atom positions) + margin, so
// world_from_index = translate(lo) * scale((hi - lo) / (size - 1)) (spacing 1 on an axis of
// one voxel), in the molecule's Å frame. Value at p: value * sum_i q_i / max(|p - x_i|, 1),
// summed exactly over every charged atom (no cutoff), threaded over z slices.
// Throws InputError when the molecule has no atoms. compute_range() done; source
// "procedural:potential NXxNYxNZ".
Volume make_potential(const ProceduralSpec& spec, const Molecule& molecule);

} // namespace volfuse::scene
