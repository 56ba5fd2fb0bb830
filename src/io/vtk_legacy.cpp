// The legacy VTK reader of vtk_legacy.hpp. The header is read as whitespace-separated keywords
// (case-insensitive, as VTK reads them) with line numbers for errors; BINARY data starts just
// after the newline that ends the LOOKUP_TABLE line (or the SCALARS line when there is none).
#include "vtk_legacy.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "raw_data.hpp"

namespace volfuse::io {
namespace {

constexpr std::size_t kProgressEvery = std::size_t(1) << 20; // ASCII values between callbacks

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f';
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) !=
            std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

// Printable, short: for quoting file content in messages.
std::string shown(std::string_view s) {
    std::string out;
    for (char c : s.substr(0, 48))
        out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    return "'" + out + (s.size() > 48 ? "...'" : "'");
}

// A cursor over the file's bytes that hands out tokens and lines and counts lines.
class Cursor {
public:
    Cursor(std::string_view text, std::string where) : text_(text), where_(std::move(where)) {}

    // The next whitespace-separated token; empty at the end of the file.
    std::string_view token() {
        while (pos_ < text_.size() && is_space(text_[pos_]))
            step();
        token_line_ = line_;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_]))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }
    // The rest of the current line without its line ending, moving past the newline.
    std::string_view rest_of_line() {
        token_line_ = line_;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n')
            ++pos_;
        std::string_view line = text_.substr(start, pos_ - start);
        if (pos_ < text_.size())
            step();
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        return line;
    }
    std::string_view required_token(const std::string& what) {
        const std::string_view t = token();
        if (t.empty())
            fail("file ends where " + what + " was expected");
        return t;
    }
    template <class T> T number(const std::string& what) {
        const std::string_view t = required_token(what);
        T value{};
        const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (error != std::errc() || end != t.data() + t.size())
            fail("expected " + what + ", found " + shown(t));
        return value;
    }
    std::size_t offset() const { return pos_; }
    void seek(std::size_t offset, int line) {
        pos_ = offset;
        line_ = line;
    }
    int line() const { return line_; }
    std::string where() const { return where_ + ":" + std::to_string(token_line_); }
    [[noreturn]] void fail(const std::string& what) const { throw InputError(where(), what); }

private:
    void step() {
        if (text_[pos_] == '\n')
            ++line_;
        ++pos_;
    }
    std::string_view text_;
    std::string where_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int token_line_ = 1;
};

std::optional<VoxelType> legacy_type(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, VoxelType>, 8> kTypes{{
        {"unsigned_char", VoxelType::U8},
        {"char", VoxelType::I8},
        {"unsigned_short", VoxelType::U16},
        {"short", VoxelType::I16},
        {"unsigned_int", VoxelType::U32},
        {"int", VoxelType::I32},
        {"float", VoxelType::F32},
        {"double", VoxelType::F64},
    }};
    for (const auto& [vtk_name, type] : kTypes)
        if (iequals(vtk_name, name))
            return type;
    return std::nullopt;
}

glm::dvec3 three_numbers(Cursor& in, const char* keyword) {
    glm::dvec3 v;
    for (int a = 0; a < 3; ++a) {
        v[a] = in.number<double>(std::string("three numbers after ") + keyword);
        if (!std::isfinite(v[a]))
            in.fail(std::string(keyword) + ": expected finite numbers");
    }
    return v;
}

struct Header {
    bool binary = false;
    std::optional<glm::ivec3> dims;
    glm::dvec3 origin{0.0};
    glm::dvec3 spacing{1.0};
    VoxelType type = VoxelType::F32;
};

// Reads from the first line to the end of the SCALARS / LOOKUP_TABLE lines; the cursor is left
// at the first data token (ASCII) or byte (BINARY).
Header read_header(Cursor& in, std::size_t& point_count) {
    Header h;
    const std::string_view first = in.rest_of_line();
    if (!first.starts_with("# vtk DataFile Version"))
        in.fail("expected '# vtk DataFile Version x.x' on the first line, found " + shown(first));
    in.rest_of_line(); // title
    const std::string_view format = in.required_token("ASCII or BINARY");
    if (iequals(format, "BINARY"))
        h.binary = true;
    else if (!iequals(format, "ASCII"))
        in.fail("expected ASCII or BINARY, found " + shown(format));

    const std::string_view dataset = in.required_token("DATASET");
    if (!iequals(dataset, "DATASET"))
        in.fail("expected DATASET, found " + shown(dataset));
    const std::string_view kind = in.required_token("a dataset type");
    if (!iequals(kind, "STRUCTURED_POINTS"))
        in.fail("expected DATASET STRUCTURED_POINTS (volfuse reads image data), found " +
                shown(kind));

    while (true) {
        const std::string_view key = in.required_token("POINT_DATA");
        if (iequals(key, "DIMENSIONS")) {
            glm::ivec3 d;
            for (int a = 0; a < 3; ++a) {
                d[a] = in.number<int>("three positive integers after DIMENSIONS");
                if (d[a] < 1)
                    in.fail("DIMENSIONS: expected positive integers");
            }
            h.dims = d;
        } else if (iequals(key, "SPACING") || iequals(key, "ASPECT_RATIO")) {
            h.spacing = three_numbers(in, "SPACING");
            if (h.spacing.x == 0.0 || h.spacing.y == 0.0 || h.spacing.z == 0.0)
                in.fail("SPACING: expected nonzero numbers");
        } else if (iequals(key, "ORIGIN")) {
            h.origin = three_numbers(in, "ORIGIN");
        } else if (iequals(key, "POINT_DATA")) {
            const long long n = in.number<long long>("the point count after POINT_DATA");
            if (n < 1)
                in.fail("POINT_DATA: expected a positive count");
            point_count = std::size_t(n);
            break;
        } else if (iequals(key, "CELL_DATA")) {
            in.fail("CELL_DATA before POINT_DATA: volfuse reads point scalars only");
        } else {
            in.fail("expected DIMENSIONS, SPACING, ORIGIN or POINT_DATA, found " + shown(key));
        }
    }
    if (!h.dims)
        in.fail("POINT_DATA before DIMENSIONS");

    const std::string_view scalars = in.required_token("SCALARS");
    if (!iequals(scalars, "SCALARS"))
        in.fail("expected SCALARS after POINT_DATA (volfuse reads the first point scalars), "
                "found " +
                shown(scalars));
    // "SCALARS name type [components]" on one line.
    const std::string where = in.where();
    const std::string_view line = in.rest_of_line();
    Cursor fields(line, where);
    const std::string_view name = fields.token();
    const std::string_view type = fields.token();
    const std::string_view components = fields.token();
    if (name.empty() || type.empty())
        throw InputError(where, "expected SCALARS name type");
    const std::optional<VoxelType> voxel_type = legacy_type(type);
    if (!voxel_type)
        throw InputError(where, "SCALARS type " + shown(type) +
                                    ": expected unsigned_char, char, unsigned_short, short, "
                                    "unsigned_int, int, float or double");
    h.type = *voxel_type;
    if (!components.empty() && components != "1")
        throw InputError(where, "SCALARS with " + std::string(components) +
                                    " components: volfuse reads one-component scalars");

    // An optional "LOOKUP_TABLE name" line.
    const std::size_t before = in.offset();
    const int before_line = in.line();
    if (iequals(in.token(), "LOOKUP_TABLE")) {
        in.required_token("a lookup table name");
        in.rest_of_line();
    } else {
        in.seek(before, before_line);
    }
    return h;
}

} // namespace

Volume read_vtk_legacy_bytes(std::span<const std::uint8_t> bytes, const std::string& where,
                             const Progress& progress) {
    if (progress)
        progress(0.0);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    Cursor in(text, where);
    std::size_t point_count = 0;
    const Header h = read_header(in, point_count);

    const glm::ivec3 dims = *h.dims;
    const std::size_t count =
        checked_voxel_count(glm::i64vec3(dims), sizeof(float), where + ": DIMENSIONS");
    if (point_count != count)
        throw InputError(where, "POINT_DATA " + std::to_string(point_count) +
                                    " does not match DIMENSIONS " + std::to_string(dims.x) + " x " +
                                    std::to_string(dims.y) + " x " + std::to_string(dims.z) +
                                    " = " + std::to_string(count));

    Volume volume;
    volume.dims = dims;
    volume.source_type = h.type;
    volume.source = where;
    if (h.binary) {
        const std::size_t start = in.offset();
        const std::string data_where = where + ": binary data after line " +
                                       std::to_string(in.line() - 1) + " (byte " +
                                       std::to_string(start) + ")";
        volume.values =
            convert_voxels(bytes.subspan(start), h.type, Endian::Big, count, data_where);
    } else {
        std::vector<float> values;
        values.reserve(count);
        for (std::size_t n = 0; n < count; ++n) {
            const std::string_view t = in.token();
            if (t.empty())
                throw InputError(where + ":" + std::to_string(in.line()),
                                 "file ends after " + std::to_string(n) + " of the " +
                                     std::to_string(count) + " values POINT_DATA announced");
            double value = 0.0;
            const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
            if (error != std::errc() || end != t.data() + t.size())
                in.fail("value " + std::to_string(n) + ": expected a number, found " + shown(t));
            values.push_back(float(value));
            if (progress && (n + 1) % kProgressEvery == 0)
                progress(double(n + 1) / double(count));
        }
        volume.values = std::move(values);
    }
    glm::dmat4 m(1.0);
    for (int a = 0; a < 3; ++a)
        m[a][a] = h.spacing[a];
    m[3] = glm::dvec4(h.origin, 1.0);
    volume.world_from_index = m;
    volume.compute_range();
    if (progress)
        progress(1.0);
    return volume;
}

Volume read_vtk_legacy(const std::filesystem::path& path, const Progress& progress) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    return read_vtk_legacy_bytes(bytes, path.string(), progress);
}

} // namespace volfuse::io
