// NRRD reader: header fields are gathered first (each with its line, duplicates refused), then
// interpreted, so that field order in the file does not matter. Field names and spellings are
// those of the NRRD0005 specification (teem's nrrd/format.html).
#include "io/nrrd.hpp"

#include <cmath>
#include <map>
#include <optional>

#include <volfuse/error.hpp>

#include "io/orientation.hpp"
#include "io/readers.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

// Detached headers are small; attached ones end at the first blank line within this.
constexpr std::uint64_t kMaxHeaderBytes = 1 << 20;

struct Field {
    std::string value;
    int line = 0;
};

// Canonical names of the fields of NRRD0005, with the old one-word spellings teem accepts.
std::optional<std::string> canonical_field(const std::string& name) {
    static const std::map<std::string, std::string> aliases = {
        {"dimension", "dimension"},
        {"type", "type"},
        {"sizes", "sizes"},
        {"endian", "endian"},
        {"encoding", "encoding"},
        {"content", "content"},
        {"min", "min"},
        {"max", "max"},
        {"old min", "old min"},
        {"oldmin", "old min"},
        {"old max", "old max"},
        {"oldmax", "old max"},
        {"data file", "data file"},
        {"datafile", "data file"},
        {"line skip", "line skip"},
        {"lineskip", "line skip"},
        {"byte skip", "byte skip"},
        {"byteskip", "byte skip"},
        {"spacings", "spacings"},
        {"thicknesses", "thicknesses"},
        {"axis mins", "axis mins"},
        {"axismins", "axis mins"},
        {"axis maxs", "axis maxs"},
        {"axismaxs", "axis maxs"},
        {"centers", "centers"},
        {"centerings", "centers"},
        {"labels", "labels"},
        {"units", "units"},
        {"kinds", "kinds"},
        {"sample units", "sample units"},
        {"sampleunits", "sample units"},
        {"space", "space"},
        {"space dimension", "space dimension"},
        {"space units", "space units"},
        {"space origin", "space origin"},
        {"space directions", "space directions"},
        {"measurement frame", "measurement frame"},
        {"number", "number"},
        {"block size", "block size"},
        {"blocksize", "block size"},
    };
    auto it = aliases.find(name);
    if (it == aliases.end())
        return std::nullopt;
    return it->second;
}

VoxelType parse_type(const std::string& value, const std::string& where) {
    static const std::map<std::string, VoxelType> types = {
        {"signed char", VoxelType::I8},
        {"int8", VoxelType::I8},
        {"int8_t", VoxelType::I8},
        {"uchar", VoxelType::U8},
        {"unsigned char", VoxelType::U8},
        {"uint8", VoxelType::U8},
        {"uint8_t", VoxelType::U8},
        {"short", VoxelType::I16},
        {"short int", VoxelType::I16},
        {"signed short", VoxelType::I16},
        {"signed short int", VoxelType::I16},
        {"int16", VoxelType::I16},
        {"int16_t", VoxelType::I16},
        {"ushort", VoxelType::U16},
        {"unsigned short", VoxelType::U16},
        {"unsigned short int", VoxelType::U16},
        {"uint16", VoxelType::U16},
        {"uint16_t", VoxelType::U16},
        {"int", VoxelType::I32},
        {"signed int", VoxelType::I32},
        {"int32", VoxelType::I32},
        {"int32_t", VoxelType::I32},
        {"uint", VoxelType::U32},
        {"unsigned int", VoxelType::U32},
        {"uint32", VoxelType::U32},
        {"uint32_t", VoxelType::U32},
        {"float", VoxelType::F32},
        {"double", VoxelType::F64},
    };
    auto it = types.find(lowercase(value));
    if (it == types.end())
        throw InputError(where, "type: '" + value +
                                    "' is not supported; expected an 8-, 16- or 32-bit integer "
                                    "type, float or double");
    return it->second;
}

PayloadEncoding parse_encoding(const std::string& value, const std::string& where) {
    std::string e = lowercase(value);
    if (e == "raw")
        return PayloadEncoding::Raw;
    if (e == "gzip" || e == "gz")
        return PayloadEncoding::Compressed;
    if (e == "ascii" || e == "text" || e == "txt")
        return PayloadEncoding::Ascii;
    throw InputError(where,
                     "encoding: '" + value + "' is not supported; expected raw, gzip or ascii");
}

// Named spaces: how many coordinates they have and how their x and y relate to RAS.
struct NamedSpace {
    int dimension = 3;
    bool negate_x = false;
    bool negate_y = false;
};

NamedSpace parse_space(const std::string& value, const std::string& where) {
    std::string s = lowercase(value);
    if (s == "right-anterior-superior" || s == "ras" || s == "scanner-xyz" ||
        s == "3d-right-handed")
        return {3, false, false};
    if (s == "left-anterior-superior" || s == "las")
        return {3, true, false};
    if (s == "left-posterior-superior" || s == "lps")
        return {3, true, true};
    throw InputError(where, "space: '" + value +
                                "' is not supported; expected right-anterior-superior, "
                                "left-anterior-superior, left-posterior-superior, scanner-xyz "
                                "or 3D-right-handed (time spaces and 3D-left-handed are not)");
}

// A parenthesised vector "(x,y,z)", or nullopt for "none".
using MaybeVector = std::optional<std::vector<double>>;

std::vector<MaybeVector> parse_vectors(std::string_view text, const std::string& where,
                                       const std::string& key) {
    std::vector<MaybeVector> vectors;
    std::size_t i = 0;
    while (true) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t'))
            ++i;
        if (i == text.size())
            break;
        if (text.substr(i, 4) == "none") {
            vectors.push_back(std::nullopt);
            i += 4;
            continue;
        }
        if (text[i] != '(')
            throw InputError(where, key + ": expected '(' or 'none', got '" +
                                        std::string(text.substr(i)) + "'");
        std::size_t close = text.find(')', i);
        if (close == std::string_view::npos)
            throw InputError(where, key + ": missing ')' in '" + std::string(text) + "'");
        std::string inner(text.substr(i + 1, close - i - 1));
        for (char& c : inner)
            if (c == ',')
                c = ' ';
        vectors.push_back(parse_doubles(inner, 0, where, key));
        i = close + 1;
    }
    return vectors;
}

bool spatial_kind(const std::string& kind) {
    std::string k = lowercase(kind);
    return k == "domain" || k == "space" || k == "???" || k == "none";
}

class HeaderParser {
public:
    HeaderParser(std::string_view text, const std::filesystem::path& path)
        : path_(path), file_(path.string()) {
        gather(text);
    }
    NrrdHeader interpret();

private:
    std::string at(int line) const { return file_ + ":" + std::to_string(line); }
    // "FILE:LINE" of `field`, or just FILE when it is absent (arguments may be evaluated before
    // required() has refused a missing field).
    std::string at(const std::string& field) const {
        auto it = fields_.find(field);
        return it == fields_.end() ? file_ : at(it->second.line);
    }
    bool has(const std::string& field) const { return fields_.count(field) != 0; }
    const std::string& value(const std::string& field) const { return fields_.at(field).value; }
    const std::string& required(const std::string& field) const {
        if (!has(field))
            throw InputError(file_, "missing required field '" + field + "'");
        return value(field);
    }
    void gather(std::string_view text);
    std::vector<bool> spatial_axes(std::size_t dimension,
                                   const std::vector<MaybeVector>* directions) const;
    glm::dmat4 orientation(const std::vector<std::int64_t>& sizes,
                           const std::vector<std::size_t>& axes,
                           const std::vector<MaybeVector>* directions) const;

    std::filesystem::path path_;
    std::string file_;
    std::map<std::string, Field> fields_;
};

void HeaderParser::gather(std::string_view text) {
    LineCursor lines(text);
    TextLine line;
    if (!lines.next(line) || line.text.substr(0, 7) != "NRRD000" || line.text.size() != 8 ||
        line.text[7] < '1' || line.text[7] > '5')
        throw InputError(at(1), "not a NRRD file: expected the magic line NRRD0001 to NRRD0005");
    while (lines.next(line)) {
        std::string_view t = line.text;
        if (t.empty())
            break; // the blank line ending the header
        if (t.front() == '#')
            continue;
        std::size_t field_sep = t.find(": ");
        std::size_t pair_sep = t.find(":=");
        if (pair_sep != std::string_view::npos &&
            (field_sep == std::string_view::npos || pair_sep < field_sep))
            continue; // key/value pairs carry no geometry
        if (field_sep == std::string_view::npos)
            throw InputError(at(line.number),
                             "expected 'field: value', got '" + std::string(t) + "'");
        std::string name = lowercase(trim(t.substr(0, field_sep)));
        auto canonical = canonical_field(name);
        if (!canonical)
            throw InputError(at(line.number), "unknown field '" + name + "'");
        if (has(*canonical))
            throw InputError(at(line.number), "field '" + *canonical +
                                                  "' given twice (first on "
                                                  "line " +
                                                  std::to_string(fields_[*canonical].line) + ")");
        fields_[*canonical] = {std::string(trim(t.substr(field_sep + 2))), line.number};
    }
}

// Which axes are positions in space: those with a space direction when directions are given,
// else those whose kind is domain-like, else all of a 2-D or 3-D array and the first three of a
// 4-D one.
std::vector<bool> HeaderParser::spatial_axes(std::size_t dimension,
                                             const std::vector<MaybeVector>* directions) const {
    std::vector<bool> spatial(dimension, true);
    if (directions) {
        for (std::size_t a = 0; a < dimension; ++a)
            spatial[a] = (*directions)[a].has_value();
    } else if (has("kinds")) {
        auto kinds = split_words(value("kinds"));
        if (kinds.size() != dimension)
            throw InputError(at("kinds"), "kinds: expected " + std::to_string(dimension) +
                                              " kinds, got " + std::to_string(kinds.size()));
        for (std::size_t a = 0; a < dimension; ++a)
            spatial[a] = spatial_kind(std::string(kinds[a]));
    } else if (dimension == 4) {
        spatial[3] = false;
    }
    return spatial;
}

glm::dmat4 HeaderParser::orientation(const std::vector<std::int64_t>& sizes,
                                     const std::vector<std::size_t>& axes,
                                     const std::vector<MaybeVector>* directions) const {
    std::optional<NamedSpace> space;
    int space_dimension = 0;
    if (has("space") && has("space dimension"))
        throw InputError(at("space dimension"), "give 'space' or 'space dimension', not both");
    if (has("space")) {
        space = parse_space(value("space"), at("space"));
        space_dimension = space->dimension;
    } else if (has("space dimension")) {
        space_dimension =
            int(parse_int(value("space dimension"), at("space dimension"), "space dimension"));
        if (space_dimension < 1 || space_dimension > 3)
            throw InputError(at("space dimension"), "space dimension: expected 1 to 3, got " +
                                                        std::to_string(space_dimension));
    }
    auto to_3d = [&](const std::vector<double>& v, const std::string& where,
                     const std::string& key) {
        if (int(v.size()) != space_dimension)
            throw InputError(
                where, key + ": expected vectors of " + std::to_string(space_dimension) +
                           " components (the space dimension), got " + std::to_string(v.size()));
        glm::dvec3 out(0.0);
        for (std::size_t c = 0; c < v.size(); ++c)
            out[int(c)] = v[c];
        return out;
    };

    glm::dvec3 columns[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (directions) {
        if (space_dimension == 0)
            throw InputError(at("space directions"),
                             "space directions need a 'space' or 'space dimension' field");
        for (std::size_t n = 0; n < axes.size(); ++n)
            columns[n] = to_3d(*(*directions)[axes[n]], at("space directions"), "space directions");
    } else if (has("spacings")) {
        auto words = split_words(value("spacings"));
        if (words.size() != sizes.size())
            throw InputError(at("spacings"), "spacings: expected " + std::to_string(sizes.size()) +
                                                 " values, got " + std::to_string(words.size()));
        for (std::size_t n = 0; n < axes.size(); ++n) {
            double s = parse_double(words[axes[n]], at("spacings"), "spacings");
            if (!std::isfinite(s) || s == 0.0)
                throw InputError(at("spacings"), "spacings: axis " + std::to_string(axes[n]) +
                                                     " is spatial and needs a finite, non-zero "
                                                     "spacing, got '" +
                                                     std::string(words[axes[n]]) + "'");
            columns[n] = glm::dvec3(0.0);
            columns[n][int(n)] = s;
        }
    }
    // `axis mins` and `centers` could also place a grid without space fields; NRRD files from
    // medical tools use `space origin`, so they are not read (such grids sit at the origin).
    if (axes.size() == 2)
        columns[2] = completing_axis(columns[0], columns[1]);

    glm::dvec3 origin(0.0);
    if (has("space origin")) {
        if (space_dimension == 0)
            throw InputError(at("space origin"),
                             "space origin needs a 'space' or 'space dimension' field");
        auto vectors = parse_vectors(value("space origin"), at("space origin"), "space origin");
        if (vectors.size() != 1 || !vectors[0])
            throw InputError(at("space origin"), "space origin: expected one vector '(x,y,z)'");
        origin = to_3d(*vectors[0], at("space origin"), "space origin");
    }
    glm::dmat4 m = affine_from_axes(columns[0], columns[1], columns[2], origin);
    if (space && (space->negate_x || space->negate_y)) {
        // LPS -> RAS negates x and y (DESIGN.md §1); LAS -> RAS negates x only.
        for (int c = 0; c < 4; ++c) {
            if (space->negate_x)
                m[c][0] = -m[c][0];
            if (space->negate_y)
                m[c][1] = -m[c][1];
        }
    }
    check_world_from_index(m, file_, "the orientation (space directions/spacings)");
    return m;
}

NrrdHeader HeaderParser::interpret() {
    NrrdHeader h;
    const std::int64_t dimension = parse_int(required("dimension"), at("dimension"), "dimension");
    if (dimension < 2 || dimension > 4)
        throw InputError(at("dimension"), "dimension: " + std::to_string(dimension) +
                                              " is not supported; expected 2, 3 or 4");
    h.type = parse_type(required("type"), at("type"));
    auto sizes = parse_ints(required("sizes"), std::size_t(dimension), at("sizes"), "sizes");
    for (auto s : sizes)
        if (s < 1)
            throw InputError(at("sizes"), "sizes: expected sizes >= 1, got " + std::to_string(s));
    h.encoding = parse_encoding(required("encoding"), at("encoding"));
    if (has("endian")) {
        std::string e = lowercase(value("endian"));
        if (e != "little" && e != "big")
            throw InputError(at("endian"),
                             "endian: expected little or big, got '" + value("endian") + "'");
        h.endian = e == "little" ? Endian::Little : Endian::Big;
    } else if (voxel_type_size(h.type) > 1 && h.encoding != PayloadEncoding::Ascii) {
        throw InputError(file_, "missing field 'endian' (required for " +
                                    std::string(voxel_type_name(h.type)) + " " + value("encoding") +
                                    " data)");
    }

    std::optional<std::vector<MaybeVector>> directions;
    if (has("space directions")) {
        directions =
            parse_vectors(value("space directions"), at("space directions"), "space directions");
        if (directions->size() != sizes.size())
            throw InputError(at("space directions"), "space directions: expected " +
                                                         std::to_string(sizes.size()) +
                                                         " entries (one per axis), got " +
                                                         std::to_string(directions->size()));
    }

    // Spatial axes become i, j, k. One other axis is allowed: of size 1 anywhere, or last
    // (a time series or list), in which case its first sample is read, as for 4-D NIfTI.
    auto spatial = spatial_axes(sizes.size(), directions ? &*directions : nullptr);
    std::vector<std::size_t> axes;
    for (std::size_t a = 0; a < sizes.size(); ++a) {
        if (spatial[a]) {
            axes.push_back(a);
        } else if (sizes[a] > 1 && a + 1 != sizes.size()) {
            throw InputError(file_, "axis " + std::to_string(a) + " (size " +
                                        std::to_string(sizes[a]) +
                                        ") is not spatial: per-voxel vectors or colours are "
                                        "not supported");
        }
    }
    if (axes.size() < 2 || axes.size() > 3)
        throw InputError(file_,
                         "expected 2 or 3 spatial axes, found " + std::to_string(axes.size()));
    for (std::size_t n = 0; n < axes.size(); ++n)
        h.dims[int(n)] = sizes[axes[n]];

    h.world_from_index = orientation(sizes, axes, directions ? &*directions : nullptr);

    if (has("data file")) {
        const std::string& name = value("data file");
        if (name == "LIST" || name.rfind("LIST ", 0) == 0 || name.find('%') != std::string::npos)
            throw InputError(at("data file"), "data file: '" + name +
                                                  "': data split over several files is not "
                                                  "supported");
        std::filesystem::path data(name);
        h.data_file = data.is_absolute() ? data : path_.parent_path() / data;
    }
    if (has("line skip")) {
        auto n = parse_int(value("line skip"), at("line skip"), "line skip");
        if (n < 0)
            throw InputError(at("line skip"), "line skip: expected >= 0");
        h.line_skip = std::uint64_t(n);
    }
    if (has("byte skip")) {
        h.byte_skip = parse_int(value("byte skip"), at("byte skip"), "byte skip");
        if (h.byte_skip < -1)
            throw InputError(at("byte skip"), "byte skip: expected >= -1");
        if (h.byte_skip == -1 && h.encoding != PayloadEncoding::Raw)
            throw InputError(at("byte skip"), "byte skip: -1 is only meaningful for raw encoding");
    }
    return h;
}

} // namespace

NrrdHeader parse_nrrd_header(std::string_view text, const std::filesystem::path& header_path) {
    return HeaderParser(text, header_path).interpret();
}

Volume read_nrrd(const std::filesystem::path& path, const Progress& progress) {
    const std::string where = path.string();
    auto prefix = read_file_range(path, 0, kMaxHeaderBytes);
    std::string_view text(reinterpret_cast<const char*>(prefix.data()), prefix.size());

    // The header ends at the first blank line; a detached header may simply end.
    std::size_t header_end = std::string_view::npos;
    {
        LineCursor lines(text);
        TextLine line;
        while (lines.next(line)) {
            if (line.text.empty() && line.end <= text.size() && line.number > 1) {
                header_end = line.end;
                break;
            }
        }
    }
    std::uint64_t data_start = 0;
    std::string_view header_text;
    if (header_end != std::string_view::npos) {
        header_text = text.substr(0, header_end);
        data_start = header_end;
    } else if (prefix.size() < kMaxHeaderBytes) {
        header_text = text;
        data_start = prefix.size();
    } else {
        throw InputError(where, "no blank line ends the NRRD header within its first 1 MiB");
    }
    const NrrdHeader h = parse_nrrd_header(header_text, path);

    Payload payload;
    payload.encoding = h.encoding;
    payload.file = h.data_file.empty() ? path : h.data_file;
    std::uint64_t start = h.data_file.empty() ? data_start : 0;
    if (h.line_skip > 0)
        start = skip_lines(payload.file, start, h.line_skip);
    if (h.encoding == PayloadEncoding::Compressed) {
        payload.offset = start;
        payload.inflated_skip = std::uint64_t(h.byte_skip);
    } else if (h.byte_skip == -1) {
        payload.at_end = true;
    } else {
        payload.offset = start + std::uint64_t(h.byte_skip);
    }

    return read_payload_volume(payload, h.dims, h.type, h.endian, h.world_from_index, path, where,
                               progress);
}

} // namespace volfuse::io
