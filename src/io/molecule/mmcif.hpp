// The mmCIF reader (mmcif.cpp).
#pragma once

#include <filesystem>

#include <volfuse/molecule.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// Reads the first data block (cif_tokens.hpp):
//   _atom_site          Cartn_x/y/z (required); type_symbol (else guessed from the atom name);
//                       label_atom_id (else auth_atom_id); label_comp_id (else auth_comp_id);
//                       auth_asym_id (else label_asym_id); auth_seq_id (else label_seq_id;
//                       0 when neither has a value, as for some ligands); group_PDB (HETATM:
//                       hetero); label_alt_id; pdbx_PDB_model_num (rows of the first row's
//                       model only)
//   _struct_conf        rows whose conf_type_id starts with HELX: helices
//   _struct_sheet_range strands
// Secondary structure takes its chain and residue numbers from the beg_/end_ items of the same
// kind (auth or label) as the atoms'. Bonds are not read (mmCIF has no CONECT records).
// Throws InputError naming the file, the line and the item.
Molecule read_mmcif(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
