// The mmCIF reader (see mmcif.hpp): the tables of cif_tokens.hpp turned into atoms and
// secondary structure elements.
#include "io/molecule/mmcif.hpp"

#include <cmath>
#include <optional>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/molecule/cif_tokens.hpp"
#include "io/molecule/molecule_common.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

// The _atom_site columns used, -1 where the table lacks them.
struct AtomColumns {
    int x = -1, y = -1, z = -1, type = -1, label_atom = -1, auth_atom = -1, label_comp = -1,
        auth_comp = -1, auth_asym = -1, label_asym = -1, auth_seq = -1, label_seq = -1, group = -1,
        alt = -1, model = -1;

    explicit AtomColumns(const CifTable& t)
        : x(t.column("cartn_x")), y(t.column("cartn_y")), z(t.column("cartn_z")),
          type(t.column("type_symbol")), label_atom(t.column("label_atom_id")),
          auth_atom(t.column("auth_atom_id")), label_comp(t.column("label_comp_id")),
          auth_comp(t.column("auth_comp_id")), auth_asym(t.column("auth_asym_id")),
          label_asym(t.column("label_asym_id")), auth_seq(t.column("auth_seq_id")),
          label_seq(t.column("label_seq_id")), group(t.column("group_pdb")),
          alt(t.column("label_alt_id")), model(t.column("pdbx_pdb_model_num")) {}
};

// A secondary structure element with both kinds of chain ID and residue numbers, resolved once
// the atoms have shown which kind they use.
struct RawElement {
    SecondaryStructure::Kind kind;
    std::optional<std::string> auth_chain, label_chain;
    std::optional<int> auth_first, auth_last, label_first, label_last;
    int line;
};

class MmcifReader {
public:
    explicit MmcifReader(std::string file) : file_(std::move(file)) {}

    static bool wanted(const std::string& category) {
        return category == "atom_site" || category == "struct_conf" ||
               category == "struct_sheet_range";
    }

    void row(const CifTable& table, const std::vector<CifValue>& values) {
        if (table.category == "atom_site")
            atom(table, values);
        else if (table.category == "struct_conf")
            element(table, values, SecondaryStructure::Helix);
        else
            element(table, values, SecondaryStructure::Sheet);
    }

    // Resolves the secondary structure; call after the last table.
    void finish() {
        for (const RawElement& raw : elements_) {
            const auto& chain = auth_chain_ ? raw.auth_chain : raw.label_chain;
            const auto& first = auth_seq_ ? raw.auth_first : raw.label_first;
            const auto& last = auth_seq_ ? raw.auth_last : raw.label_last;
            const std::string kind = auth_seq_ ? "auth" : "label";
            if (!chain || !first || !last)
                throw InputError(at_line(file_, raw.line),
                                 std::string("secondary structure element without ") +
                                     (auth_chain_ ? "beg_auth_asym_id" : "beg_label_asym_id") +
                                     ", beg_" + kind + "_seq_id or end_" + kind +
                                     "_seq_id: expected the chain and residue range the atoms "
                                     "use");
            SecondaryStructure s;
            s.kind = raw.kind;
            s.chain_id = *chain;
            s.chain = chain_char(s.chain_id);
            s.first = *first;
            s.last = *last;
            molecule.structure.push_back(s);
        }
    }

    Molecule molecule;

private:
    std::string where(const CifValue& v, const CifTable& t, std::string_view item) const {
        return at_line(file_, v.line) + " (_" + t.category + "." + std::string(item) + ")";
    }

    // The value in column `c` when the table has it and it is not ? or .
    static const CifValue* get(const std::vector<CifValue>& values, int c) {
        if (c < 0 || values[std::size_t(c)].missing())
            return nullptr;
        return &values[std::size_t(c)];
    }

    int integer(const CifValue& v, const CifTable& t, std::string_view item) const {
        const std::int64_t n = parse_int(v.text, where(v, t, item), std::string(item));
        if (n < -1000000000 || n > 1000000000)
            throw InputError(where(v, t, item),
                             std::to_string(n) + ": expected a number within +-10^9");
        return int(n);
    }

    double coordinate(const std::vector<CifValue>& values, int c, const CifTable& t,
                      const char* item) const {
        const CifValue* v = get(values, c);
        if (!v)
            throw InputError(at_line(file_, values.front().line),
                             std::string("atom without _atom_site.") + item +
                                 ": expected a coordinate");
        const double value = parse_double(v->text, where(*v, t, item), item);
        if (!std::isfinite(value))
            throw InputError(where(*v, t, item), "expected a finite coordinate");
        return value;
    }

    void atom(const CifTable& t, const std::vector<CifValue>& values) {
        if (columns_table_ != &t || columns_line_ != t.line) {
            columns_ = AtomColumns(t);
            columns_table_ = &t;
            columns_line_ = t.line;
            if (columns_->x < 0 || columns_->y < 0 || columns_->z < 0)
                throw InputError(at_line(file_, t.line),
                                 "_atom_site without Cartn_x, Cartn_y and Cartn_z: expected "
                                 "Cartesian coordinates");
            auth_chain_ = columns_->auth_asym >= 0;
            auth_seq_ = columns_->auth_seq >= 0;
        }
        const AtomColumns& c = *columns_;
        if (c.model >= 0) {
            const std::string_view model = values[std::size_t(c.model)].text;
            if (!first_model_)
                first_model_ = std::string(model);
            if (model != *first_model_)
                return;
        }
        const CifValue* alt = get(values, c.alt);
        if (!alt_.keep(alt ? alt->text : std::string_view()))
            return;

        Atom atom;
        atom.position = {coordinate(values, c.x, t, "cartn_x"),
                         coordinate(values, c.y, t, "cartn_y"),
                         coordinate(values, c.z, t, "cartn_z")};
        const CifValue* group = get(values, c.group);
        atom.hetero = group && group->text == "HETATM";
        const CifValue* name =
            get(values, c.label_atom) ? get(values, c.label_atom) : get(values, c.auth_atom);
        if (name)
            atom.name = std::string(name->text);
        const CifValue* residue =
            get(values, c.label_comp) ? get(values, c.label_comp) : get(values, c.auth_comp);
        if (residue)
            atom.residue = std::string(residue->text);
        const CifValue* chain =
            get(values, c.auth_asym) ? get(values, c.auth_asym) : get(values, c.label_asym);
        if (chain)
            atom.chain_id = std::string(chain->text);
        atom.chain = chain_char(atom.chain_id);
        if (const CifValue* seq = get(values, c.auth_seq))
            atom.residue_number = integer(*seq, t, "auth_seq_id");
        else if (const CifValue* label_seq = get(values, c.label_seq))
            atom.residue_number = integer(*label_seq, t, "label_seq_id");
        if (const CifValue* type = get(values, c.type))
            atom.element = element_symbol(type->text, where(*type, t, "type_symbol"));
        else if (name)
            atom.element =
                element_from_name(name->text, false, atom.hetero, where(*name, t, "label_atom_id"));
        else
            throw InputError(at_line(file_, values.front().line),
                             "atom without type_symbol or an atom name: expected its element");
        molecule.atoms.push_back(std::move(atom));
    }

    void element(const CifTable& t, const std::vector<CifValue>& values,
                 SecondaryStructure::Kind kind) {
        if (kind == SecondaryStructure::Helix) {
            const CifValue* type = get(values, t.column("conf_type_id"));
            if (!type || type->text.substr(0, 4) != "HELX")
                return; // turns and other conformations
        }
        RawElement raw{kind, {}, {}, {}, {}, {}, {}, values.front().line};
        auto text = [&](const char* item) -> std::optional<std::string> {
            const CifValue* v = get(values, t.column(item));
            return v ? std::optional<std::string>(std::string(v->text)) : std::nullopt;
        };
        auto number = [&](const char* item) -> std::optional<int> {
            const CifValue* v = get(values, t.column(item));
            return v ? std::optional<int>(integer(*v, t, item)) : std::nullopt;
        };
        raw.auth_chain = text("beg_auth_asym_id");
        raw.label_chain = text("beg_label_asym_id");
        raw.auth_first = number("beg_auth_seq_id");
        raw.auth_last = number("end_auth_seq_id");
        raw.label_first = number("beg_label_seq_id");
        raw.label_last = number("end_label_seq_id");
        elements_.push_back(std::move(raw));
    }

    std::string file_;
    std::optional<AtomColumns> columns_;
    const CifTable* columns_table_ = nullptr; // the table columns_ was found for
    int columns_line_ = 0;
    bool auth_chain_ = true, auth_seq_ = true; // which IDs the atoms use
    std::optional<std::string> first_model_;
    AltLocFilter alt_;
    std::vector<RawElement> elements_;
};

} // namespace

Molecule read_mmcif(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    MmcifReader reader(file);
    ProgressTicker ticker(progress, text.size() / 90); // about 90 bytes an _atom_site row
    read_cif_tables(
        text, file, [](const std::string& category) { return MmcifReader::wanted(category); },
        [&](const CifTable& table, const std::vector<CifValue>& values) {
            reader.row(table, values);
            ticker.tick();
        });
    reader.finish();
    require_atoms(reader.molecule, file, "an _atom_site table (an mmCIF file)");
    ticker.finish();
    return std::move(reader.molecule);
}

} // namespace volfuse::io
