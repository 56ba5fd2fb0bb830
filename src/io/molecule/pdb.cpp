// The PDB reader (see pdb.hpp): one pass over the lines, then the CONECT serials resolved to
// atom indices.
#include "io/molecule/pdb.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/molecule/molecule_common.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

// Columns first..last (1-based, inclusive) of `line`; shorter (or empty) where the line ends.
std::string_view columns(std::string_view line, std::size_t first, std::size_t last) {
    if (line.size() < first)
        return {};
    return line.substr(first - 1, std::min(last, line.size()) - first + 1);
}

char column(std::string_view line, std::size_t c) {
    return line.size() >= c ? line[c - 1] : ' ';
}

std::string where_columns(const std::string& file, int line, std::size_t first, std::size_t last) {
    return at_line(file, line) + " (columns " + std::to_string(first) + "-" + std::to_string(last) +
           ")";
}

// A decimal or hybrid-36 number in a field of `width` columns (right-justified decimal; a
// hybrid-36 value fills the field: A0000 is 100000 for width 5, a0000 follows ZZZZZ).
std::int64_t parse_number(std::string_view field, std::size_t width, const std::string& where,
                          const char* what) {
    const std::string_view word = trim(field);
    if (word.size() == width && std::isalpha(static_cast<unsigned char>(word[0]))) {
        const bool upper = std::isupper(static_cast<unsigned char>(word[0]));
        std::int64_t value = 0;
        for (char c : word) {
            int digit = -1;
            if (c >= '0' && c <= '9')
                digit = c - '0';
            else if (upper && c >= 'A' && c <= 'Z')
                digit = c - 'A' + 10;
            else if (!upper && c >= 'a' && c <= 'z')
                digit = c - 'a' + 10;
            if (digit < 0)
                throw InputError(where, std::string(what) + " '" + std::string(word) +
                                            "': expected a decimal or hybrid-36 number");
            value = value * 36 + digit;
        }
        std::int64_t power36 = 1, power10 = 1;
        for (std::size_t i = 0; i + 1 < width; ++i)
            power36 *= 36;
        for (std::size_t i = 0; i < width; ++i)
            power10 *= 10;
        return value - 10 * power36 + power10 + (upper ? 0 : 26 * power36);
    }
    return parse_int(word, where, what);
}

double coordinate(std::string_view line, std::size_t first, const std::string& file, int number) {
    const std::string where = where_columns(file, number, first, first + 7);
    const double value = parse_double(trim(columns(line, first, first + 7)), where, "coordinate");
    if (!std::isfinite(value))
        throw InputError(where, "coordinate: expected a finite number");
    return value;
}

int residue_number(std::string_view line, std::size_t first, const std::string& file, int number) {
    const std::string where = where_columns(file, number, first, first + 3);
    // 4 columns: -999 to 9999 in decimal, at most 2436111 in hybrid-36; fits an int.
    return int(parse_number(columns(line, first, first + 3), 4, where, "residue number"));
}

class PdbReader {
public:
    explicit PdbReader(std::string file) : file_(std::move(file)) {}

    void atom(std::string_view line, int number, bool hetero) {
        if (!alt_.keep(std::string(1, column(line, 17)))) {
            note_serial(line, number, -1);
            return;
        }
        Atom atom;
        atom.hetero = hetero;
        atom.position = {coordinate(line, 31, file_, number), coordinate(line, 39, file_, number),
                         coordinate(line, 47, file_, number)};
        const std::string_view raw_name = columns(line, 13, 16);
        atom.name = std::string(trim(raw_name));
        if (atom.name.empty())
            throw InputError(where_columns(file_, number, 13, 16), "expected an atom name");
        atom.residue = std::string(trim(columns(line, 18, 20)));
        atom.chain = column(line, 22);
        atom.chain_id = atom.chain == ' ' ? std::string() : std::string(1, atom.chain);
        atom.residue_number = residue_number(line, 23, file_, number);
        // Entries in the pre-1996 format hold a line number in columns 77-80, not an element.
        std::string_view element = trim(columns(line, 77, 78));
        if (std::all_of(element.begin(), element.end(),
                        [](char c) { return c >= '0' && c <= '9'; }))
            element = {};
        atom.element = element.empty()
                           ? element_from_name(raw_name, true, hetero, at_line(file_, number))
                           : element_symbol(element, where_columns(file_, number, 77, 78));
        note_serial(line, number, int(molecule.atoms.size()));
        molecule.atoms.push_back(std::move(atom));
    }

    void helix(std::string_view line, int number) {
        structure(line, number, SecondaryStructure::Helix, 20, 22, 32, 34);
    }
    void sheet(std::string_view line, int number) {
        structure(line, number, SecondaryStructure::Sheet, 22, 23, 33, 34);
    }

    void conect(std::string_view line, int number) {
        const std::string where = where_columns(file_, number, 7, 11);
        const std::int64_t from = parse_number(columns(line, 7, 11), 5, where, "atom serial");
        for (std::size_t first = 12; first <= 27; first += 5) {
            const std::string_view field = columns(line, first, first + 4);
            if (trim(field).empty())
                continue;
            const std::int64_t to = parse_number(
                field, 5, where_columns(file_, number, first, first + 4), "bonded atom serial");
            conects_.push_back({from, to, number});
        }
    }

    // Resolves the CONECT serials; call after the last line.
    void finish() {
        for (const Conect& c : conects_) {
            const int a = atom_of(c.from, c.line), b = atom_of(c.to, c.line);
            if (a >= 0 && b >= 0 && a != b)
                molecule.bonds.emplace_back(std::min(a, b), std::max(a, b));
        }
        std::sort(molecule.bonds.begin(), molecule.bonds.end());
        molecule.bonds.erase(std::unique(molecule.bonds.begin(), molecule.bonds.end()),
                             molecule.bonds.end());
    }

    Molecule molecule;

private:
    struct Conect {
        std::int64_t from, to;
        int line;
    };
    static constexpr int kDropped = -1;  // an atom of another alternate location
    static constexpr int kRepeated = -2; // a serial given to two atoms

    void structure(std::string_view line, int number, SecondaryStructure::Kind kind,
                   std::size_t chain_column, std::size_t first_column, std::size_t end_chain,
                   std::size_t last_column) {
        SecondaryStructure s;
        s.kind = kind;
        s.chain = column(line, chain_column);
        if (column(line, end_chain) != s.chain)
            throw InputError(at_line(file_, number), std::string("the element starts in chain '") +
                                                         s.chain + "' and ends in chain '" +
                                                         column(line, end_chain) +
                                                         "': expected one chain");
        s.chain_id = s.chain == ' ' ? std::string() : std::string(1, s.chain);
        s.first = residue_number(line, first_column, file_, number);
        s.last = residue_number(line, last_column, file_, number);
        molecule.structure.push_back(s);
    }

    void note_serial(std::string_view line, int number, int index) {
        const std::int64_t serial =
            parse_number(columns(line, 7, 11), 5, where_columns(file_, number, 7, 11), "serial");
        auto [it, inserted] = serials_.try_emplace(serial, index);
        if (!inserted)
            it->second = kRepeated;
    }

    int atom_of(std::int64_t serial, int line) const {
        const auto it = serials_.find(serial);
        if (it == serials_.end())
            throw InputError(at_line(file_, line), "CONECT names atom serial " +
                                                       std::to_string(serial) +
                                                       ": expected the serial of an atom");
        if (it->second == kRepeated)
            throw InputError(at_line(file_, line),
                             "CONECT names atom serial " + std::to_string(serial) +
                                 ", which several atoms have: expected a unique serial");
        return it->second;
    }

    std::string file_;
    AltLocFilter alt_;
    std::unordered_map<std::int64_t, int> serials_; // of the first model: atom index or k*
    std::vector<Conect> conects_;
};

} // namespace

Molecule read_pdb(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    PdbReader reader(file);
    reader.molecule.atoms.reserve(text.size() / 81); // at most one atom per 81-byte line
    LineCursor cursor(text);
    TextLine line;
    bool first_model_done = false;
    ProgressTicker ticker(progress, text.size() / 81);
    while (cursor.next(line)) {
        const std::string_view record = trim(columns(line.text, 1, 6));
        if (record == "END")
            break;
        if (record == "ENDMDL") {
            first_model_done = true;
        } else if (record == "ATOM" || record == "HETATM") {
            if (!first_model_done)
                reader.atom(line.text, line.number, record == "HETATM");
        } else if (record == "HELIX") {
            reader.helix(line.text, line.number);
        } else if (record == "SHEET") {
            reader.sheet(line.text, line.number);
        } else if (record == "CONECT") {
            reader.conect(line.text, line.number);
        }
        ticker.tick();
    }
    reader.finish();
    require_atoms(reader.molecule, file, "ATOM or HETATM records (a PDB file)");
    ticker.finish();
    return std::move(reader.molecule);
}

} // namespace volfuse::io
