// INRIMAGE-4 reader. The header is gathered first (each key with its line, duplicates refused),
// then interpreted, so that key order does not matter. The key spellings and values are those
// CGAL's ImageIO writes and reads (inr_impl.h); TYPE=fixed is CImg's spelling of signed fixed.
#include "io/inrimage.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <volfuse/error.hpp>

#include "io/inflate_stream.hpp"
#include "io/orientation.hpp"
#include "io/readers.hpp"
#include "io/text_fields.hpp"
#include "io/voxel_payload.hpp"

namespace volfuse::io {

namespace {

// Headers are 256 bytes, or a few times that with long comments; the "##}" line must come
// within this.
constexpr std::uint64_t kMaxHeaderBytes = 1 << 20;

constexpr std::string_view kMagicLine = "#INRIMAGE-4#{";
constexpr std::string_view kEndLine = "##}";

struct Field {
    std::string value;
    int line = 0;
};

// TYPE: how the bits of a voxel are read.
enum class WordKind { Unsigned, Signed, Float };

WordKind parse_word_kind(const std::string& value, const std::string& where) {
    std::string words;
    for (auto word : split_words(value))
        words += (words.empty() ? "" : " ") + lowercase(word);
    if (words == "unsigned fixed")
        return WordKind::Unsigned;
    if (words == "signed fixed" || words == "fixed")
        return WordKind::Signed;
    if (words == "float")
        return WordKind::Float;
    throw InputError(where, "TYPE: '" + value +
                                "' is not supported; expected unsigned fixed, signed fixed or "
                                "float");
}

// PIXSIZE: "N bits", N = 8, 16, 32 or 64.
int parse_pixel_bits(const std::string& value, const std::string& where) {
    auto words = split_words(value);
    if (words.size() == 2 && words[1] == "bits") {
        for (int bits : {8, 16, 32, 64})
            if (words[0] == std::to_string(bits))
                return bits;
    }
    throw InputError(where,
                     "PIXSIZE: expected 8 bits, 16 bits, 32 bits or 64 bits, got '" + value + "'");
}

VoxelType voxel_type(WordKind kind, int bits, const std::string& type, const std::string& where) {
    const std::string combination =
        "TYPE=" + type + " with PIXSIZE=" + std::to_string(bits) + " bits";
    if (kind == WordKind::Float) {
        if (bits == 32)
            return VoxelType::F32;
        if (bits == 64)
            return VoxelType::F64;
        throw InputError(where, combination + ": expected 32 or 64 bits for float voxels");
    }
    const bool is_signed = kind == WordKind::Signed;
    switch (bits) {
    case 8:
        return is_signed ? VoxelType::I8 : VoxelType::U8;
    case 16:
        return is_signed ? VoxelType::I16 : VoxelType::U16;
    case 32:
        return is_signed ? VoxelType::I32 : VoxelType::U32;
    }
    throw InputError(where, combination +
                                ": 64-bit integers are not supported; expected 8, 16 or 32 bits");
}

// CPU: the machine that wrote the file, standing for its byte order.
Endian parse_cpu(const std::string& value, const std::string& where) {
    const std::string cpu = lowercase(trim(value));
    if (cpu == "decm" || cpu == "alpha" || cpu == "pc" || cpu == "linux")
        return Endian::Little;
    if (cpu == "sun" || cpu == "sgi")
        return Endian::Big;
    throw InputError(where, "CPU: '" + value +
                                "' is not known; expected decm, alpha, pc or linux "
                                "(little-endian), or sun or sgi (big-endian)");
}

class HeaderParser {
public:
    HeaderParser(std::string_view text, const std::string& where) : file_(where) { gather(text); }
    InrimageHeader interpret();

private:
    std::string at(int line) const { return file_ + ":" + std::to_string(line); }
    // "FILE:LINE" of `key`, or just FILE when it is absent.
    std::string at(const std::string& key) const {
        auto it = fields_.find(key);
        return it == fields_.end() ? file_ : at(it->second.line);
    }
    bool has(const std::string& key) const { return fields_.count(key) != 0; }
    const std::string& value(const std::string& key) const { return fields_.at(key).value; }
    const std::string& required(const std::string& key) const {
        if (!has(key))
            throw InputError(file_, "missing key " + key);
        return value(key);
    }
    // `key` as a size >= 1.
    std::int64_t size(const std::string& key) const;
    // `key` as a finite number, `fallback` when absent.
    double number(const std::string& key, double fallback) const;
    void gather(std::string_view text);

    std::string file_;
    std::map<std::string, Field> fields_;
    std::uint64_t data_offset_ = 0;
};

void HeaderParser::gather(std::string_view text) {
    LineCursor lines(text);
    TextLine line;
    if (!lines.next(line) || trim(line.text) != kMagicLine)
        throw InputError(at(1), "not an INRIMAGE-4 file: expected the magic line '" +
                                    std::string(kMagicLine) + "'");
    // Find the end first, so that a header without one is reported as such rather than by
    // the first line of voxels read as text.
    std::size_t end = std::string_view::npos;
    for (LineCursor scan = lines; scan.next(line);) {
        if (trim(line.text) == kEndLine) {
            end = line.end;
            break;
        }
    }
    if (end == std::string_view::npos)
        throw InputError(file_, "no '" + std::string(kEndLine) +
                                    "' line ends the INRIMAGE header in the first " +
                                    std::to_string(text.size()) +
                                    " bytes (a truncated file, or not INRIMAGE-4)");
    data_offset_ = end;
    while (lines.next(line) && line.end < end) {
        std::string_view t = trim(line.text);
        if (t.empty() || t.front() == '#')
            continue; // padding, or a comment (CGAL's "user strings")
        std::size_t eq = t.find('=');
        if (eq == std::string_view::npos || eq == 0)
            throw InputError(at(line.number),
                             "expected 'KEY=VALUE', got '" +
                                 std::string(t.substr(0, std::min<std::size_t>(t.size(), 60))) +
                                 "'");
        std::string key(trim(t.substr(0, eq)));
        if (has(key))
            throw InputError(at(line.number), "key " + key + " given twice (first on line " +
                                                  std::to_string(fields_[key].line) + ")");
        fields_[key] = {std::string(trim(t.substr(eq + 1))), line.number};
    }
}

std::int64_t HeaderParser::size(const std::string& key) const {
    const std::int64_t n = parse_int(required(key), at(key), key);
    if (n < 1)
        throw InputError(at(key), key + ": expected a size >= 1, got " + std::to_string(n));
    return n;
}

double HeaderParser::number(const std::string& key, double fallback) const {
    if (!has(key))
        return fallback;
    const double x = parse_double(value(key), at(key), key);
    if (!std::isfinite(x))
        throw InputError(at(key), key + ": expected a finite number, got '" + value(key) + "'");
    return x;
}

InrimageHeader HeaderParser::interpret() {
    InrimageHeader h;
    h.data_offset = data_offset_;
    h.dims = {size("XDIM"), size("YDIM"), size("ZDIM")};
    if (has("VDIM")) {
        const std::int64_t components = parse_int(value("VDIM"), at("VDIM"), "VDIM");
        if (components != 1)
            throw InputError(at("VDIM"), "VDIM: " + std::to_string(components) +
                                             " components per voxel; only scalar images "
                                             "(VDIM=1) are supported");
    }

    const WordKind kind = parse_word_kind(required("TYPE"), at("TYPE"));
    const int bits = parse_pixel_bits(required("PIXSIZE"), at("PIXSIZE"));
    h.type = voxel_type(kind, bits, value("TYPE"), at("PIXSIZE"));
    if (has("SCALE") && value("SCALE") != "2**0")
        throw InputError(at("SCALE"), "SCALE: '" + value("SCALE") +
                                          "' is not supported; expected 2**0 (fixed-point "
                                          "scaling is not applied)");
    if (has("CPU"))
        h.endian = parse_cpu(value("CPU"), at("CPU"));
    else if (voxel_type_size(h.type) > 1)
        throw InputError(file_, "missing key CPU (the byte order of " +
                                    std::string(voxel_type_name(h.type)) + " voxels)");

    // Geometry: spacing and the position of voxel (0, 0, 0); no rotation.
    glm::dvec3 spacing(1.0), origin(0.0), rotation(0.0);
    const char* axes = "XYZ";
    for (int a = 0; a < 3; ++a) {
        const std::string v = std::string("V") + axes[a];
        spacing[a] = number(v, 1.0);
        if (!(spacing[a] > 0.0))
            throw InputError(at(v), v + ": expected a positive voxel size, got '" + value(v) + "'");
        origin[a] = number(std::string("T") + axes[a], 0.0);
        rotation[a] = number(std::string("R") + axes[a], 0.0);
        // The image centre (integer voxel indices) places nothing, but must be well formed.
        const std::string centre = std::string(1, axes[a]) + "O";
        if (has(centre))
            parse_int(value(centre), at(centre), centre);
    }
    if (rotation != glm::dvec3(0.0))
        throw InputError(at(rotation.x != 0.0 ? "RX" : (rotation.y != 0.0 ? "RY" : "RZ")),
                         "RX/RY/RZ: rotated images are not supported (rotation vector " +
                             std::to_string(rotation.x) + " " + std::to_string(rotation.y) + " " +
                             std::to_string(rotation.z) + ")");
    h.world_from_index =
        affine_from_axes({spacing.x, 0, 0}, {0, spacing.y, 0}, {0, 0, spacing.z}, origin);
    check_world_from_index(h.world_from_index, file_, "the geometry (VX/VY/VZ, TX/TY/TZ)");
    return h;
}

} // namespace

InrimageHeader parse_inrimage_header(std::string_view text, const std::string& where) {
    return HeaderParser(text, where).interpret();
}

Volume read_inrimage(const std::filesystem::path& path, const Progress& progress) {
    const std::string where = path.string();
    // Compression is detected from the bytes, not the name, as for NIfTI.
    auto head = read_file_range(path, 0, kMaxHeaderBytes);
    const bool gzipped = looks_gzipped(head);
    if (gzipped) {
        std::vector<std::uint8_t> inflated(kMaxHeaderBytes);
        InflateStream stream(head, where);
        inflated.resize(stream.read(inflated));
        head = std::move(inflated);
    }
    std::string_view text(reinterpret_cast<const char*>(head.data()), head.size());
    const InrimageHeader h = parse_inrimage_header(text, where);

    Payload payload;
    payload.file = path;
    if (gzipped) {
        payload.encoding = PayloadEncoding::Compressed;
        payload.inflated_skip = h.data_offset;
    } else {
        payload.offset = h.data_offset;
    }
    return read_payload_volume(payload, h.dims, h.type, h.endian, h.world_from_index, path, where,
                               progress);
}

} // namespace volfuse::io
