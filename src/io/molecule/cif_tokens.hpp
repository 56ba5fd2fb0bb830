// The tokens and tables of CIF 1.1 text (cif_tokens.cpp), as mmCIF files use it: data blocks,
// tag-value pairs and loop_ tables, with bare, '...' / "..." quoted and ;-delimited text field
// values and # comments. Only what mmcif.cpp needs: the tables of the first data block, one
// row at a time, so that a 20 MB _atom_site loop is never held as tokens.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace volfuse::io {

struct CifValue {
    std::string_view text; // without quotes or text-field delimiters; views the file's text
    bool quoted = false;   // quoted or a text field: "?" and "." are then literal strings
    int line = 0;          // where the value starts, from 1

    // The unquoted "?" (unknown) and "." (inapplicable) stand for no value.
    bool missing() const { return !quoted && (text == "?" || text == "."); }
};

// One table: its category ("atom_site", lowercase, without the leading '_') and item names
// (lowercase, e.g. "cartn_x"), in file order.
struct CifTable {
    std::string category;
    std::vector<std::string> items;
    int line = 0; // of the loop_ or of the first tag

    // The column of `item`, or -1.
    int column(std::string_view item) const;
};

// Calls `wanted(category)` for each table of the first data block of `text`, and `row(table,
// values)` (values.size() == table.items.size()) for each of its rows when wanted. Tag-value
// pairs of one category are one table of one row, delivered when the category ends. Throws
// InputError naming `file` and the line: no data block, unclosed quotes or text fields, a
// loop whose values do not fill its rows, a tag without a value, save frames.
void read_cif_tables(std::string_view text, const std::string& file,
                     const std::function<bool(const std::string& category)>& wanted,
                     const std::function<void(const CifTable&, const std::vector<CifValue>&)>& row);

} // namespace volfuse::io
