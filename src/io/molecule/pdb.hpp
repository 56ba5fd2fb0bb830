// The PDB reader (pdb.cpp).
#pragma once

#include <filesystem>

#include <volfuse/molecule.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// Fixed-column PDB records (wwPDB format 3.3; lines may stop short of column 80, missing
// columns read as blanks):
//   ATOM/HETATM  serial 7-11, name 13-16, altLoc 17, resName 18-20, chainID 22, resSeq 23-26,
//                x y z 31-38 39-46 47-54, element 77-78 (guessed from the name when
//                blank or, as in pre-1996 entries, a line number)
//   HELIX        initChainID 20, initSeqNum 22-25, endChainID 32, endSeqNum 34-37
//   SHEET        initChainID 22, initSeqNum 23-26, endChainID 33, endSeqNum 34-37
//   CONECT       serial 7-11, bonded serials 12-16, 17-21, 22-26, 27-31
//   MODEL/ENDMDL atoms after the first ENDMDL are not read; END stops reading
// Serial and residue numbers may be decimal or hybrid-36 (the wwPDB scheme for numbers past
// 99999 / 9999). CONECT serials must name atoms of the file: bonds to atoms dropped by the
// first-model or alternate-location rules are left out, unknown or repeated serials refused.
// Other records are skipped. Throws InputError naming the file, the line and the columns.
Molecule read_pdb(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
