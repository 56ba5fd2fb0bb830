// volfuse::load_molecule() (include/volfuse/molecule.hpp): picks the reader from the file's
// extension, compared without case, and checks that what the reader returns keeps the Molecule
// contract. The readers, one a file:
//
//   .pdb .ent     pdb.cpp     fixed-column PDB records
//   .cif .mmcif   mmcif.cpp   mmCIF tables (tokens and loops in cif_tokens.cpp)
//
// Shared rules (first model, first alternate location, element symbols) are in
// molecule_common.cpp.
#include <cassert>
#include <cmath>
#include <system_error>

#include <volfuse/error.hpp>
#include <volfuse/molecule.hpp>

#include "io/molecule/mmcif.hpp"
#include "io/molecule/pdb.hpp"
#include "io/text_fields.hpp"

namespace volfuse {

namespace {

using Reader = Molecule (*)(const std::filesystem::path&, const Progress&);

Reader pick_reader(const std::filesystem::path& path) {
    const std::string extension = io::lowercase(path.extension().string());
    if (extension == ".pdb" || extension == ".ent")
        return io::read_pdb;
    if (extension == ".cif" || extension == ".mmcif")
        return io::read_mmcif;
    throw InputError(path.string(), "unknown molecule format '" + extension +
                                        "': expected .pdb, .ent, .cif or .mmcif");
}

[[maybe_unused]] bool keeps_contract(const Molecule& m) {
    for (const Atom& a : m.atoms)
        if (a.element.empty() || !std::isfinite(a.position.x) || !std::isfinite(a.position.y) ||
            !std::isfinite(a.position.z) || a.chain != (a.chain_id.empty() ? ' ' : a.chain_id[0]))
            return false;
    const int n = int(m.atoms.size());
    for (std::size_t i = 0; i < m.bonds.size(); ++i) {
        const auto [a, b] = m.bonds[i];
        if (a < 0 || b >= n || a >= b || (i > 0 && !(m.bonds[i - 1] < m.bonds[i])))
            return false;
    }
    return true;
}

} // namespace

Molecule load_molecule(const std::filesystem::path& path, const Progress& progress) {
    const Reader reader = pick_reader(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string(), "no such file");
    Molecule molecule = reader(path, progress);
    assert(keeps_contract(molecule) && "load_molecule(): the reader broke the Molecule contract");
    return molecule;
}

} // namespace volfuse
