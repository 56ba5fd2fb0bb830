// Atoms of a molecular structure as they come from PDB and mmCIF files, before a scene places
// them; geometry/ turns them into spheres, sticks and a backbone ribbon. Positions are the
// file's Cartesian coordinates in ångström (1 Å = 0.1 nm), in the file's own frame.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include <volfuse/progress.hpp>

namespace volfuse {

struct Atom {
    glm::dvec3 position{0.0}; // Å, finite
    // Chemical element, capitalised as in the periodic table ("C", "Fe"); never empty.
    std::string element;
    std::string name;    // atom name without padding ("CA", "OXT")
    std::string residue; // residue (component) name ("ALA", "HOH")
    // Chain identifier: its first character ('A'), ' ' when the file leaves it blank.
    // mmCIF chain IDs may be longer ("AA", "L5"): chain_id holds the whole ID and is what
    // tells chains apart; for PDB files it is the one character.
    char chain = ' ';
    std::string chain_id;
    int residue_number = 0; // author residue number (PDB resSeq, mmCIF auth_seq_id)
    bool hetero = false;    // HETATM (ligands, water, modified residues)
};

struct SecondaryStructure {
    enum Kind { Helix, Sheet };
    Kind kind = Helix;
    char chain = ' ';     // as Atom::chain
    std::string chain_id; // as Atom::chain_id
    // First and last residue_number of the element, inclusive, as the file gives them.
    int first = 0, last = 0;
};

struct Molecule {
    std::vector<Atom> atoms;
    std::vector<SecondaryStructure> structure; // file order; empty when the file has none
    // Bonds the file lists (PDB CONECT records), as indices into atoms, each pair once with
    // first < second, sorted. Covalent bonds by distance come from the geometry stage; mmCIF
    // files give none here.
    std::vector<std::pair<int, int>> bonds;
};

// Reading molecules; the format comes from the file name (compared without case):
//   .pdb, .ent     PDB: ATOM/HETATM (fixed columns), HELIX, SHEET, CONECT
//   .cif, .mmcif   mmCIF: _atom_site, _struct_conf (HELX*), _struct_sheet_range
// Only the first model is read (MODEL/ENDMDL, pdbx_PDB_model_num), and of alternate locations
// only atoms without one or with the file's first alternate location ID (usually 'A').
// Throws InputError naming the file, the line and what was expected.
Molecule load_molecule(const std::filesystem::path& path, const Progress& progress = {});

} // namespace volfuse
