// The checks and helpers the molecule readers share (see molecule_common.hpp).
#include "io/molecule/molecule_common.hpp"

#include <cctype>

#include <volfuse/error.hpp>

namespace volfuse::io {

namespace {

bool is_letter(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

} // namespace

std::string element_symbol(std::string_view symbol, const std::string& where) {
    if (symbol.empty() || symbol.size() > 2 || !is_letter(symbol[0]) ||
        (symbol.size() == 2 && !is_letter(symbol[1])))
        throw InputError(where, "element '" + std::string(symbol) +
                                    "': expected a chemical symbol of 1 or 2 letters");
    std::string out(symbol);
    out[0] = char(std::toupper(static_cast<unsigned char>(out[0])));
    if (out.size() == 2)
        out[1] = char(std::tolower(static_cast<unsigned char>(out[1])));
    return out;
}

std::string element_from_name(std::string_view name, bool pdb_columns, bool hetero,
                              const std::string& where) {
    std::string letters;
    if (pdb_columns) {
        for (char c : name.substr(0, 2))
            if (is_letter(c))
                letters += c;
    } else {
        for (char c : name)
            if (is_letter(c)) {
                letters += c;
                break;
            }
    }
    if (letters.empty())
        throw InputError(where, "atom name '" + std::string(name) +
                                    "' gives no element and the file names none: expected "
                                    "an element symbol");
    const bool full_name = name.size() == 4 && name[3] != ' ';
    if (letters.size() == 2 && (!hetero || full_name) &&
        std::string_view("HCNOSP").find(
            char(std::toupper(static_cast<unsigned char>(letters[0])))) != std::string_view::npos)
        letters.resize(1);
    return element_symbol(letters, where);
}

void require_atoms(const Molecule& molecule, const std::string& file, const char* expected) {
    if (molecule.atoms.empty())
        throw InputError(file, std::string("no atoms: expected ") + expected);
}

} // namespace volfuse::io
