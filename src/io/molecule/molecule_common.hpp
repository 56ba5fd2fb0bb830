// What the PDB and mmCIF readers (pdb.cpp, mmcif.cpp) share: element symbols checked and
// capitalised, the element guessed from an atom name, the first-alternate-location rule, the
// chain character of a chain ID, and the end-of-reading checks of a Molecule.
#pragma once

#include <string>
#include <string_view>

#include <volfuse/molecule.hpp>

namespace volfuse::io {

// `symbol` (1 or 2 letters, any case, e.g. "FE") as "Fe"; throws InputError(where, ...)
// unless it is 1 or 2 ASCII letters.
std::string element_symbol(std::string_view symbol, const std::string& where);

// The element of an atom whose file gives none, from its name: the letters of the PDB
// columns 13-14 (digits dropped), or for a name not aligned to columns (mmCIF) its first
// letter. A two-letter guess from an ATOM record or a 4-character name whose first letter is
// H, C, N, O, S or P is taken as that one letter ("HG11" is a hydrogen, not mercury).
// Throws when the name holds no letter.
std::string element_from_name(std::string_view name, bool pdb_columns, bool hetero,
                              const std::string& where);

// Keeps atoms with no alternate location (blank, "." or "?") and those with the first
// alternate location ID met in the file; drops the others.
class AltLocFilter {
public:
    bool keep(std::string_view alt) {
        if (alt.empty() || alt == "." || alt == "?" || alt == " ")
            return true;
        if (first_.empty())
            first_ = std::string(alt);
        return alt == first_;
    }

private:
    std::string first_;
};

// The Atom::chain character of `chain_id`: its first character, ' ' when empty.
inline char chain_char(std::string_view chain_id) {
    return chain_id.empty() ? ' ' : chain_id.front();
}

// Throws InputError(file, ...) when `molecule` has no atom (a file that is not a structure).
void require_atoms(const Molecule& molecule, const std::string& file, const char* expected);

} // namespace volfuse::io
