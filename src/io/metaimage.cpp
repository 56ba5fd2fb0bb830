// MetaImage reader. Keys are matched as MetaIO spells them (case-sensitive); keys MetaIO does
// not use for images (Comment, Name, ElementMin, ...) and user-defined ones are ignored, as
// MetaIO keeps them as free-form user fields.
#include "io/metaimage.hpp"

#include <cmath>
#include <map>
#include <optional>

#include <volfuse/error.hpp>

#include "io/orientation.hpp"
#include "io/readers.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

constexpr std::uint64_t kMaxHeaderBytes = 1 << 20;

struct Field {
    std::string value;
    int line = 0;
};

VoxelType parse_element_type(const std::string& value, const std::string& where) {
    static const std::map<std::string, VoxelType> types = {
        {"MET_UCHAR", VoxelType::U8},   {"MET_CHAR", VoxelType::I8},
        {"MET_USHORT", VoxelType::U16}, {"MET_SHORT", VoxelType::I16},
        {"MET_UINT", VoxelType::U32},   {"MET_INT", VoxelType::I32},
        {"MET_FLOAT", VoxelType::F32},  {"MET_DOUBLE", VoxelType::F64},
    };
    auto it = types.find(value);
    if (it == types.end())
        throw InputError(where, "ElementType: '" + value +
                                    "' is not supported; expected MET_UCHAR, MET_CHAR, "
                                    "MET_USHORT, MET_SHORT, MET_UINT, MET_INT, MET_FLOAT or "
                                    "MET_DOUBLE");
    return it->second;
}

// MetaIO reads a boolean from its first letter (True/true/1, False/false/0).
bool parse_bool(const std::string& value, const std::string& where, const std::string& key) {
    if (!value.empty() && (value[0] == 'T' || value[0] == 't' || value[0] == '1'))
        return true;
    if (!value.empty() && (value[0] == 'F' || value[0] == 'f' || value[0] == '0'))
        return false;
    throw InputError(where, key + ": expected True or False, got '" + value + "'");
}

class HeaderParser {
public:
    HeaderParser(std::string_view text, const std::filesystem::path& path)
        : path_(path), file_(path.string()) {
        gather(text);
    }
    MetaImageHeader interpret();

private:
    // "FILE:LINE" of `key`, or just FILE when it is absent.
    std::string at(const std::string& key) const {
        auto it = fields_.find(key);
        return it == fields_.end() ? file_ : file_ + ":" + std::to_string(it->second.line);
    }
    bool has(const std::string& key) const { return fields_.count(key) != 0; }
    const std::string& value(const std::string& key) const { return fields_.at(key).value; }
    // The first of `keys` present (MetaIO's synonyms), or nullopt.
    std::optional<std::string> first_of(std::initializer_list<const char*> keys) const {
        for (const char* k : keys)
            if (has(k))
                return std::string(k);
        return std::nullopt;
    }
    void gather(std::string_view text);

    std::filesystem::path path_;
    std::string file_;
    std::map<std::string, Field> fields_;
    std::uint64_t data_offset_ = 0;
};

void HeaderParser::gather(std::string_view text) {
    LineCursor lines(text);
    TextLine line;
    while (lines.next(line)) {
        std::string_view t = trim(line.text);
        if (t.empty())
            continue;
        std::size_t eq = t.find('=');
        if (eq == std::string_view::npos)
            throw InputError(file_ + ":" + std::to_string(line.number),
                             "expected 'Key = Value', got '" +
                                 std::string(t.substr(0, std::min<std::size_t>(t.size(), 60))) +
                                 "'");
        std::string key(trim(t.substr(0, eq)));
        if (has(key))
            throw InputError(file_ + ":" + std::to_string(line.number),
                             "key '" + key + "' given twice");
        fields_[key] = {std::string(trim(t.substr(eq + 1))), line.number};
        if (key == "ElementDataFile") {
            // MetaIO's last header line: anything after it is the data of a LOCAL file.
            data_offset_ = line.end;
            return;
        }
    }
    throw InputError(file_, "no ElementDataFile line: not a MetaImage header, or truncated");
}

MetaImageHeader HeaderParser::interpret() {
    MetaImageHeader h;
    if (has("ObjectType") && value("ObjectType") != "Image")
        throw InputError(at("ObjectType"),
                         "ObjectType: expected Image, got '" + value("ObjectType") + "'");
    if (!has("NDims"))
        throw InputError(file_, "missing key NDims");
    const std::int64_t ndims = parse_int(value("NDims"), at("NDims"), "NDims");
    if (ndims < 2 || ndims > 4)
        throw InputError(at("NDims"), "NDims: " + std::to_string(ndims) +
                                          " is not supported; expected 2, 3 or 4");
    const auto n = std::size_t(ndims);
    if (!has("DimSize"))
        throw InputError(file_, "missing key DimSize");
    auto sizes = parse_ints(value("DimSize"), n, at("DimSize"), "DimSize");
    for (auto s : sizes)
        if (s < 1)
            throw InputError(at("DimSize"),
                             "DimSize: expected sizes >= 1, got " + std::to_string(s));
    // A 4-D image (time series) is read as its first volume, as for NIfTI.
    const std::size_t spatial = std::min<std::size_t>(n, 3);
    for (std::size_t a = 0; a < spatial; ++a)
        h.dims[int(a)] = sizes[a];

    if (!has("ElementType"))
        throw InputError(file_, "missing key ElementType");
    h.type = parse_element_type(value("ElementType"), at("ElementType"));
    if (has("ElementNumberOfChannels") &&
        parse_int(value("ElementNumberOfChannels"), at("ElementNumberOfChannels"),
                  "ElementNumberOfChannels") != 1)
        throw InputError(at("ElementNumberOfChannels"),
                         "ElementNumberOfChannels: only scalar images (1 channel) are supported");
    if (auto key = first_of({"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}))
        h.endian = parse_bool(value(*key), at(*key), *key) ? Endian::Big : Endian::Little;
    const bool binary =
        !has("BinaryData") || parse_bool(value("BinaryData"), at("BinaryData"), "BinaryData");
    const bool compressed =
        has("CompressedData") &&
        parse_bool(value("CompressedData"), at("CompressedData"), "CompressedData");
    if (!binary && compressed)
        throw InputError(at("CompressedData"), "CompressedData: ASCII data cannot be compressed");
    h.encoding = compressed ? PayloadEncoding::Compressed
                            : (binary ? PayloadEncoding::Raw : PayloadEncoding::Ascii);

    // Geometry: spacing, directions axis by axis, origin; then LPS -> RAS.
    std::vector<double> spacing(n, 1.0);
    if (has("ElementSpacing")) {
        spacing = parse_doubles(value("ElementSpacing"), n, at("ElementSpacing"), "ElementSpacing");
        for (std::size_t a = 0; a < spatial; ++a)
            if (!std::isfinite(spacing[a]) || spacing[a] == 0.0)
                throw InputError(at("ElementSpacing"),
                                 "ElementSpacing: expected finite, non-zero spacings");
    }
    glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (auto key = first_of({"TransformMatrix", "Rotation", "Orientation"})) {
        auto m = parse_doubles(value(*key), n * n, at(*key), *key);
        for (std::size_t a = 0; a < spatial; ++a) {
            axes[a] = glm::dvec3(0.0);
            for (std::size_t c = 0; c < spatial; ++c)
                axes[a][int(c)] = m[a * n + c];
        }
    }
    for (std::size_t a = 0; a < spatial; ++a)
        axes[a] *= spacing[a];
    if (spatial == 2)
        axes[2] = completing_axis(axes[0], axes[1]);
    glm::dvec3 origin(0.0);
    if (auto key = first_of({"Offset", "Origin", "Position"})) {
        auto o = parse_doubles(value(*key), n, at(*key), *key);
        for (std::size_t a = 0; a < spatial; ++a)
            origin[int(a)] = o[a];
    }
    // AnatomicalOrientation (e.g. RAI) only names the axes' directions, which TransformMatrix
    // already gives; ITK ignores it when reading, and so do we.
    h.world_from_index = lps_to_ras(affine_from_axes(axes[0], axes[1], axes[2], origin));
    check_world_from_index(h.world_from_index, file_,
                           "the orientation (TransformMatrix/ElementSpacing/Offset)");

    // Where the data are.
    const std::string& data = value("ElementDataFile");
    if (data.empty())
        throw InputError(at("ElementDataFile"), "ElementDataFile: empty");
    if (data == "LOCAL") {
        h.local_offset = data_offset_;
    } else {
        if (data == "LIST" || data.rfind("LIST ", 0) == 0 || data.find('%') != std::string::npos)
            throw InputError(at("ElementDataFile"),
                             "ElementDataFile: '" + data +
                                 "': data split over several files is not supported");
        std::filesystem::path file(data);
        h.data_file = file.is_absolute() ? file : path_.parent_path() / file;
        if (has("HeaderSize")) {
            h.header_size = parse_int(value("HeaderSize"), at("HeaderSize"), "HeaderSize");
            if (h.header_size < -1)
                throw InputError(at("HeaderSize"), "HeaderSize: expected >= -1");
            if (h.header_size == -1 && h.encoding != PayloadEncoding::Raw)
                throw InputError(at("HeaderSize"),
                                 "HeaderSize: -1 is only meaningful for uncompressed binary data");
        }
    }
    return h;
}

} // namespace

MetaImageHeader parse_metaimage_header(std::string_view text,
                                       const std::filesystem::path& header_path) {
    return HeaderParser(text, header_path).interpret();
}

Volume read_metaimage(const std::filesystem::path& path, const Progress& progress) {
    const std::string where = path.string();
    auto prefix = read_file_range(path, 0, kMaxHeaderBytes);
    std::string_view text(reinterpret_cast<const char*>(prefix.data()), prefix.size());
    const MetaImageHeader h = parse_metaimage_header(text, path);

    Payload payload;
    payload.encoding = h.encoding;
    if (h.data_file.empty()) {
        payload.file = path;
        payload.offset = h.local_offset;
    } else {
        payload.file = h.data_file;
        if (h.header_size == -1)
            payload.at_end = true;
        else
            payload.offset = std::uint64_t(h.header_size);
    }

    return read_payload_volume(payload, h.dims, h.type, h.endian, h.world_from_index, path, where,
                               progress);
}

} // namespace volfuse::io
