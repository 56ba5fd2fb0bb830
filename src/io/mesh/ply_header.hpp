// The header of a PLY file (http://paulbourke.net/dataformats/ply/): its format, and its
// elements with their counts and properties, parsed and checked before any data is read.
// ply.cpp reads the data the header describes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace volfuse::io {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

// The eight scalar types of PLY; the header accepts both their old names (char, uchar, short,
// ushort, int, uint, float, double) and the sized ones (int8 ... float64).
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
std::size_t ply_type_size(PlyType type);
bool ply_type_is_integer(PlyType type);
const char* ply_type_name(PlyType type);

struct PlyProperty {
    std::string name;
    bool is_list = false;
    PlyType count_type = PlyType::UInt8; // lists only: the type of the item count
    PlyType type = PlyType::Float32;     // the value type (of each item, for a list)
};

struct PlyElement {
    std::string name;
    std::int64_t count = 0; // >= 0
    std::vector<PlyProperty> properties;
    int line = 0; // of its "element" line, for messages
};

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    std::size_t data_offset = 0; // the byte just past the end_header line
    int end_line = 0;            // the number of the end_header line
};

// Parses the header at the start of `text` (the whole file). Throws InputError("FILE:LINE", ...)
// for a missing "ply" line, an unknown format, type or keyword, a property outside an element,
// a repeated property name, an element with a count but no properties, or no end_header.
PlyHeader parse_ply_header(std::string_view text, const std::string& file);

// Where the index of `name` is in `element.properties`, or -1.
int find_property(const PlyElement& element, std::string_view name);

} // namespace volfuse::io
