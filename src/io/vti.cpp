// The .vti reader of vti.hpp: walks the XML with XmlTokenizer, collects the ImageData geometry
// and each Piece's scalars DataArray, stops at <AppendedData> (its raw part is not XML), then
// validates every extent and decodes each piece into its place in the whole extent.
#include "vti.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <optional>
#include <string_view>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "raw_data.hpp"
#include "vtk_xml_array.hpp"
#include "xml_tokenizer.hpp"

namespace volfuse::io {
namespace {

using Extent = std::array<int, 6>; // x0 x1 y0 y1 z0 z1, inclusive

enum class Format { Ascii, Binary, Appended };

struct ArrayRef {
    std::string name;
    VoxelType type = VoxelType::F32;
    Format format = Format::Ascii;
    std::optional<std::string_view> text; // inline content (ascii, binary)
    std::uint64_t offset = 0;             // appended: into the data after the '_' marker
    int line = 0;
};

struct PieceRef {
    Extent extent{};
    int line = 0;
    std::optional<std::string> scalars_name; // PointData's Scalars attribute
    std::optional<ArrayRef> scalars;
};

struct Document {
    VtkBinaryLayout layout;
    bool has_image = false;
    Extent whole{};
    glm::dvec3 origin{0.0};
    glm::dvec3 spacing{1.0};
    glm::dmat3 direction{1.0}; // columns are the world directions of the index axes
    std::vector<PieceRef> pieces;
    bool has_appended = false;
    bool appended_base64 = false;
    std::size_t appended_begin = 0; // byte after the '_' marker
};

std::string in_quotes(std::string_view s) {
    return "\"" + std::string(s.substr(0, 64)) + "\"";
}

std::vector<double> numbers(const XmlTokenizer& xml, const XmlToken& tag, const char* name,
                            std::size_t count) {
    const std::string* value = tag.attribute(name);
    const std::string where = xml.where(tag.line);
    if (!value)
        throw InputError(where, "<" + tag.name + "> needs the attribute " + name);
    std::vector<double> out;
    const char* p = value->data();
    const char* end = value->data() + value->size();
    while (true) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r'))
            ++p;
        if (p >= end)
            break;
        double v = 0.0;
        const auto [next, error] = std::from_chars(p, end, v);
        if (error != std::errc() || !std::isfinite(v) || out.size() == count)
            throw InputError(where, std::string(name) + "=" + in_quotes(*value) + ": expected " +
                                        std::to_string(count) + " finite numbers");
        out.push_back(v);
        p = next;
    }
    if (out.size() != count)
        throw InputError(where, std::string(name) + "=" + in_quotes(*value) + ": expected " +
                                    std::to_string(count) + " numbers, found " +
                                    std::to_string(out.size()));
    return out;
}

Extent extent_of(const XmlTokenizer& xml, const XmlToken& tag, const char* name) {
    const std::vector<double> v = numbers(xml, tag, name, 6);
    Extent e{};
    for (int i = 0; i < 6; ++i) {
        if (v[i] != std::floor(v[i]) || std::abs(v[i]) > double(INT_MAX / 2))
            throw InputError(xml.where(tag.line),
                             std::string(name) + ": expected integers of magnitude below 2^30");
        e[i] = int(v[i]);
    }
    for (int a = 0; a < 3; ++a)
        if (e[2 * a + 1] < e[2 * a])
            throw InputError(xml.where(tag.line),
                             std::string(name) + ": axis " + std::to_string(a) +
                                 " ends before it starts (" + std::to_string(e[2 * a]) + " > " +
                                 std::to_string(e[2 * a + 1]) + ")");
    return e;
}

glm::i64vec3 extent_dims(const Extent& e) {
    return {std::int64_t(e[1]) - e[0] + 1, std::int64_t(e[3]) - e[2] + 1,
            std::int64_t(e[5]) - e[4] + 1};
}

void read_vtkfile_attributes(const XmlTokenizer& xml, const XmlToken& tag, Document& doc) {
    const std::string where = xml.where(tag.line);
    const std::string* type = tag.attribute("type");
    if (!type || *type != "ImageData")
        throw InputError(where, "expected <VTKFile type=\"ImageData\">, found type=" +
                                    in_quotes(type ? *type : ""));
    const std::string* order = tag.attribute("byte_order");
    if (!order || *order == "LittleEndian")
        doc.layout.byte_order = Endian::Little;
    else if (*order == "BigEndian")
        doc.layout.byte_order = Endian::Big;
    else
        throw InputError(where, "byte_order=" + in_quotes(*order) +
                                    ": expected LittleEndian or BigEndian");
    const std::string* header = tag.attribute("header_type");
    if (!header || *header == "UInt32")
        doc.layout.header_uint64 = false;
    else if (*header == "UInt64")
        doc.layout.header_uint64 = true;
    else
        throw InputError(where,
                         "header_type=" + in_quotes(*header) + ": expected UInt32 or UInt64");
    const std::string* compressor = tag.attribute("compressor");
    if (!compressor || compressor->empty())
        doc.layout.zlib = false;
    else if (*compressor == "vtkZLibDataCompressor")
        doc.layout.zlib = true;
    else
        throw InputError(where, "compressor=" + in_quotes(*compressor) +
                                    ": only vtkZLibDataCompressor is supported");
}

void read_image_attributes(const XmlTokenizer& xml, const XmlToken& tag, Document& doc) {
    if (doc.has_image)
        throw InputError(xml.where(tag.line), "more than one <ImageData>");
    doc.has_image = true;
    doc.whole = extent_of(xml, tag, "WholeExtent");
    if (tag.attribute("Origin")) {
        const auto o = numbers(xml, tag, "Origin", 3);
        doc.origin = {o[0], o[1], o[2]};
    }
    if (tag.attribute("Spacing")) {
        const auto s = numbers(xml, tag, "Spacing", 3);
        doc.spacing = {s[0], s[1], s[2]};
        if (s[0] == 0.0 || s[1] == 0.0 || s[2] == 0.0)
            throw InputError(xml.where(tag.line), "Spacing: expected nonzero numbers");
    }
    if (tag.attribute("Direction")) {
        const auto d = numbers(xml, tag, "Direction", 9); // row-major 3x3
        for (int c = 0; c < 3; ++c)
            doc.direction[c] = {d[c], d[3 + c], d[6 + c]};
        if (std::abs(glm::determinant(doc.direction)) < 1e-12)
            throw InputError(xml.where(tag.line), "Direction: the matrix is singular");
    }
}

ArrayRef read_array_attributes(const XmlTokenizer& xml, const XmlToken& tag) {
    const std::string where = xml.where(tag.line);
    ArrayRef array;
    array.line = tag.line;
    const std::string* name = tag.attribute("Name");
    array.name = name ? *name : "";
    const std::string* type = tag.attribute("type");
    if (!type)
        throw InputError(where, "<DataArray> needs the attribute type");
    const std::optional<VoxelType> voxel_type = vtk_xml_type(*type);
    if (!voxel_type)
        throw InputError(where, "DataArray type=" + in_quotes(*type) +
                                    ": expected Int8, UInt8, Int16, UInt16, Int32, UInt32, "
                                    "Float32 or Float64");
    array.type = *voxel_type;
    if (const std::string* components = tag.attribute("NumberOfComponents");
        components && *components != "1")
        throw InputError(where, "DataArray " + in_quotes(array.name) +
                                    " has NumberOfComponents=" + in_quotes(*components) +
                                    ": volfuse reads one-component scalars");
    const std::string* format = tag.attribute("format");
    if (!format)
        throw InputError(where, "<DataArray> needs the attribute format");
    if (*format == "ascii")
        array.format = Format::Ascii;
    else if (*format == "binary")
        array.format = Format::Binary;
    else if (*format == "appended") {
        array.format = Format::Appended;
        const auto offset = numbers(xml, tag, "offset", 1)[0];
        if (offset < 0 || offset != std::floor(offset) || offset > 9.0e15)
            throw InputError(where, "offset: expected a non-negative integer");
        array.offset = std::uint64_t(offset);
    } else {
        throw InputError(where,
                         "format=" + in_quotes(*format) + ": expected ascii, binary or appended");
    }
    return array;
}

// Walks the XML up to <AppendedData> (or the end) and fills the document.
Document parse_document(std::string_view text, const std::string& where) {
    Document doc;
    XmlTokenizer xml(text, where);
    XmlToken root = xml.next();
    if (root.kind != XmlToken::Kind::StartTag || root.name != "VTKFile")
        throw InputError(xml.where(root.line), "expected <VTKFile> as the first element");
    read_vtkfile_attributes(xml, root, doc);

    std::vector<std::string> path{"VTKFile"}; // open elements, innermost last
    std::size_t capture_depth = 0;            // depth of the chosen DataArray while inside it
    while (true) {
        XmlToken token = xml.next();
        if (token.kind == XmlToken::Kind::End)
            break;
        if (token.kind == XmlToken::Kind::EndTag) {
            path.pop_back();
            if (xml.depth() < capture_depth)
                capture_depth = 0;
            if (path.empty())
                break; // </VTKFile>
            continue;
        }
        if (token.kind == XmlToken::Kind::Text) {
            if (capture_depth != 0 && xml.depth() == capture_depth) {
                ArrayRef& array = *doc.pieces.back().scalars;
                if (array.text)
                    throw InputError(xml.where(token.line), "DataArray " + in_quotes(array.name) +
                                                                ": data split by an element");
                array.text = token.text;
            }
            continue;
        }
        // Where the tag sits: only the elements on the path VTKFile/ImageData/Piece/PointData
        // count (a Piece elsewhere is not a piece of the image).
        const auto inside = [&](std::initializer_list<std::string_view> expected) {
            return std::equal(path.begin(), path.end(), expected.begin(), expected.end());
        };
        if (token.name == "ImageData" && inside({"VTKFile"})) {
            read_image_attributes(xml, token, doc);
        } else if (token.name == "Piece" && inside({"VTKFile", "ImageData"})) {
            PieceRef piece;
            piece.extent = extent_of(xml, token, "Extent");
            piece.line = token.line;
            doc.pieces.push_back(piece);
        } else if (token.name == "PointData" && inside({"VTKFile", "ImageData", "Piece"})) {
            PieceRef& piece = doc.pieces.back();
            if (const std::string* scalars = token.attribute("Scalars"))
                piece.scalars_name = *scalars;
        } else if (token.name == "DataArray" &&
                   inside({"VTKFile", "ImageData", "Piece", "PointData"})) {
            PieceRef& piece = doc.pieces.back();
            const std::string* name = token.attribute("Name");
            const bool wanted =
                !piece.scalars && (!piece.scalars_name || (name && *name == *piece.scalars_name));
            if (wanted) {
                piece.scalars = read_array_attributes(xml, token);
                if (!token.self_closing)
                    capture_depth = xml.depth();
            }
        } else if (token.name == "AppendedData" && inside({"VTKFile"})) {
            const std::string* encoding = token.attribute("encoding");
            if (!encoding || *encoding == "raw")
                doc.appended_base64 = false;
            else if (*encoding == "base64")
                doc.appended_base64 = true;
            else
                throw InputError(xml.where(token.line),
                                 "AppendedData encoding=" + in_quotes(*encoding) +
                                     ": expected raw or base64");
            std::size_t marker = xml.offset();
            while (marker < text.size() && (text[marker] == ' ' || text[marker] == '\t' ||
                                            text[marker] == '\n' || text[marker] == '\r'))
                ++marker;
            if (marker >= text.size() || text[marker] != '_')
                throw InputError(xml.where(token.line),
                                 "AppendedData: expected the '_' marker before the data");
            doc.has_appended = true;
            doc.appended_begin = marker + 1;
            break; // what follows is not XML
        }
        if (!token.self_closing)
            path.push_back(token.name);
    }
    if (!doc.has_image)
        throw InputError(where, "no <ImageData> element");
    if (doc.pieces.empty())
        throw InputError(where, "<ImageData> has no <Piece>");
    return doc;
}

// The voxels of one piece, `count` of them.
std::vector<float> decode_piece(const Document& doc, const PieceRef& piece, std::size_t count,
                                std::span<const std::uint8_t> bytes, const std::string& where,
                                const Progress& progress) {
    const std::string piece_where = where + ":" + std::to_string(piece.line);
    if (!piece.scalars) {
        if (piece.scalars_name)
            throw InputError(piece_where,
                             "PointData names Scalars=" + in_quotes(*piece.scalars_name) +
                                 " but holds no DataArray of that Name");
        throw InputError(piece_where, "Piece has no PointData DataArray (volfuse reads point "
                                      "scalars)");
    }
    const ArrayRef& array = *piece.scalars;
    const std::string array_where =
        where + ":" + std::to_string(array.line) + ": DataArray " + in_quotes(array.name);
    switch (array.format) {
    case Format::Ascii:
        return decode_vtk_ascii(array.text.value_or(std::string_view()), count, array_where,
                                progress);
    case Format::Binary: {
        const std::string_view text = array.text.value_or(std::string_view());
        const std::vector<std::uint8_t> payload = decode_base64(text, text.size(), array_where);
        return decode_vtk_binary(payload, array.type, count, doc.layout, array_where, progress);
    }
    case Format::Appended: {
        if (!doc.has_appended)
            throw InputError(array_where, "format=\"appended\" but the file has no <AppendedData>");
        const std::span<const std::uint8_t> appended = bytes.subspan(doc.appended_begin);
        if (array.offset >= appended.size())
            throw InputError(array_where, "offset " + std::to_string(array.offset) +
                                              " lies past the end of AppendedData (" +
                                              std::to_string(appended.size()) + " bytes)");
        const std::span<const std::uint8_t> start = appended.subspan(std::size_t(array.offset));
        if (!doc.appended_base64)
            return decode_vtk_binary(start, array.type, count, doc.layout, array_where, progress);
        const std::string_view text(reinterpret_cast<const char*>(start.data()), start.size());
        const std::vector<std::uint8_t> payload = decode_base64(text, text.size(), array_where);
        return decode_vtk_binary(payload, array.type, count, doc.layout, array_where, progress);
    }
    }
    return {};
}

glm::dmat4 world_from_index(const Document& doc) {
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c)
        m[c] = glm::dvec4(doc.direction[c] * doc.spacing[c], 0.0);
    const glm::dvec3 start(doc.whole[0], doc.whole[2], doc.whole[4]);
    m[3] = glm::dvec4(doc.origin + doc.direction * (start * doc.spacing), 1.0);
    return m;
}

} // namespace

Volume read_vti_bytes(std::span<const std::uint8_t> bytes, const std::string& where,
                      const Progress& progress) {
    if (progress)
        progress(0.0);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const Document doc = parse_document(text, where);

    const glm::i64vec3 dims = extent_dims(doc.whole);
    const std::size_t total = checked_voxel_count(dims, sizeof(float), where + ": WholeExtent");
    for (const PieceRef& piece : doc.pieces)
        for (int a = 0; a < 3; ++a)
            if (piece.extent[2 * a] < doc.whole[2 * a] ||
                piece.extent[2 * a + 1] > doc.whole[2 * a + 1])
                throw InputError(where + ":" + std::to_string(piece.line),
                                 "Piece Extent lies outside the WholeExtent on axis " +
                                     std::to_string(a));

    // The pieces must claim every voxel before the voxels are allocated (each piece's data is
    // then checked against its own claim): a file of a few bytes may claim a WholeExtent of GiBs.
    // Each piece lies inside the WholeExtent, so the sum, capped at `total`, cannot overflow.
    std::size_t claimed = 0;
    for (const PieceRef& piece : doc.pieces) {
        const glm::i64vec3 pd = extent_dims(piece.extent);
        claimed = std::min(total, claimed + std::size_t(pd.x * pd.y * pd.z));
    }
    if (claimed < total)
        throw InputError(where, "the Pieces hold " + std::to_string(claimed) +
                                    " voxels, fewer than the " + std::to_string(total) +
                                    " of the WholeExtent");

    Volume volume;
    volume.dims = glm::ivec3(dims);
    volume.source = where;
    std::vector<float> voxels(total, 0.0f);
    std::vector<bool> covered(doc.pieces.size() > 1 ? total : 0, false);
    std::optional<VoxelType> type;
    for (std::size_t p = 0; p < doc.pieces.size(); ++p) {
        const PieceRef& piece = doc.pieces[p];
        const glm::i64vec3 pd = extent_dims(piece.extent);
        const std::size_t count = std::size_t(pd.x * pd.y * pd.z);
        const auto piece_progress = [&](double f) {
            if (progress)
                progress((double(p) + f) / double(doc.pieces.size()));
        };
        const std::vector<float> values = decode_piece(
            doc, piece, count, bytes, where, progress ? Progress(piece_progress) : Progress());
        if (type && *type != piece.scalars->type)
            throw InputError(where + ":" + std::to_string(piece.line),
                             "pieces store their scalars in different types");
        type = piece.scalars->type;
        const glm::i64vec3 at(piece.extent[0] - doc.whole[0], piece.extent[2] - doc.whole[2],
                              piece.extent[4] - doc.whole[4]);
        for (std::int64_t k = 0; k < pd.z; ++k)
            for (std::int64_t j = 0; j < pd.y; ++j) {
                const std::size_t dst =
                    std::size_t(((at.z + k) * dims.y + (at.y + j)) * dims.x + at.x);
                const std::size_t src = std::size_t((k * pd.y + j) * pd.x);
                std::copy_n(values.begin() + std::ptrdiff_t(src), pd.x,
                            voxels.begin() + std::ptrdiff_t(dst));
                if (!covered.empty())
                    std::fill_n(covered.begin() + std::ptrdiff_t(dst), pd.x, true);
            }
    }
    for (std::size_t i = 0; i < covered.size(); ++i)
        if (!covered[i])
            throw InputError(where, "the Pieces leave voxel " + std::to_string(i) +
                                        " of the WholeExtent without data");
    volume.values = std::move(voxels);
    volume.source_type = *type;
    volume.world_from_index = world_from_index(doc);
    volume.compute_range();
    if (progress)
        progress(1.0);
    return volume;
}

Volume read_vti(const std::filesystem::path& path, const Progress& progress) {
    const std::vector<std::uint8_t> bytes = read_file(path);
    return read_vti_bytes(bytes, path.string(), progress);
}

} // namespace volfuse::io
