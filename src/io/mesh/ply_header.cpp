// Parsing and checking of the PLY header (see ply_header.hpp).
#include "io/mesh/ply_header.hpp"

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

struct TypeName {
    const char* old_name;
    const char* sized_name;
    PlyType type;
    std::size_t size;
};

constexpr TypeName kTypes[] = {
    {"char", "int8", PlyType::Int8, 1},        {"uchar", "uint8", PlyType::UInt8, 1},
    {"short", "int16", PlyType::Int16, 2},     {"ushort", "uint16", PlyType::UInt16, 2},
    {"int", "int32", PlyType::Int32, 4},       {"uint", "uint32", PlyType::UInt32, 4},
    {"float", "float32", PlyType::Float32, 4}, {"double", "float64", PlyType::Float64, 8},
};

PlyType parse_type(std::string_view word, const std::string& where) {
    for (const TypeName& t : kTypes)
        if (word == t.old_name || word == t.sized_name)
            return t.type;
    throw InputError(where, "property type '" + std::string(word) +
                                "': expected char, uchar, short, ushort, int, uint, float, "
                                "double or int8 ... float64");
}

PlyProperty parse_property(const std::vector<std::string_view>& words, const std::string& where) {
    PlyProperty property;
    if (words.size() >= 2 && words[1] == "list") {
        if (words.size() != 5)
            throw InputError(where, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        property.is_list = true;
        property.count_type = parse_type(words[2], where);
        property.type = parse_type(words[3], where);
        property.name = std::string(words[4]);
        if (!ply_type_is_integer(property.count_type))
            throw InputError(where, "list count type " +
                                        std::string(ply_type_name(property.count_type)) +
                                        ": expected an integer type");
        return property;
    }
    if (words.size() != 3)
        throw InputError(where, "expected 'property TYPE NAME' or 'property list ...'");
    property.type = parse_type(words[1], where);
    property.name = std::string(words[2]);
    return property;
}

} // namespace

std::size_t ply_type_size(PlyType type) {
    for (const TypeName& t : kTypes)
        if (t.type == type)
            return t.size;
    return 0;
}

bool ply_type_is_integer(PlyType type) {
    return type != PlyType::Float32 && type != PlyType::Float64;
}

const char* ply_type_name(PlyType type) {
    for (const TypeName& t : kTypes)
        if (t.type == type)
            return t.old_name;
    return "?";
}

int find_property(const PlyElement& element, std::string_view name) {
    for (std::size_t i = 0; i < element.properties.size(); ++i)
        if (element.properties[i].name == name)
            return int(i);
    return -1;
}

PlyHeader parse_ply_header(std::string_view text, const std::string& file) {
    PlyHeader header;
    LineCursor cursor(text);
    TextLine line;
    if (!cursor.next(line) || trim(line.text) != "ply")
        throw InputError(at_line(file, 1), "expected 'ply' on the first line");
    bool have_format = false;
    while (cursor.next(line)) {
        const std::string where = at_line(file, line.number);
        const auto words = split_words(trim(line.text));
        if (words.empty())
            continue;
        const std::string_view keyword = words[0];
        if (keyword == "comment" || keyword == "obj_info")
            continue;
        if (keyword == "format") {
            if (have_format || words.size() != 3 || words[2] != "1.0")
                throw InputError(where, "expected one 'format ascii|binary_little_endian|"
                                        "binary_big_endian 1.0' line");
            if (words[1] == "ascii")
                header.format = PlyFormat::Ascii;
            else if (words[1] == "binary_little_endian")
                header.format = PlyFormat::BinaryLittleEndian;
            else if (words[1] == "binary_big_endian")
                header.format = PlyFormat::BinaryBigEndian;
            else
                throw InputError(where, "format '" + std::string(words[1]) +
                                            "': expected ascii, binary_little_endian or "
                                            "binary_big_endian");
            have_format = true;
        } else if (keyword == "element") {
            if (!have_format)
                throw InputError(where, "expected the 'format' line before the first element");
            if (words.size() != 3)
                throw InputError(where, "expected 'element NAME COUNT'");
            PlyElement element;
            element.name = std::string(words[1]);
            element.count = parse_int(words[2], where, "element " + element.name);
            element.line = line.number;
            if (element.count < 0)
                throw InputError(where, "element " + element.name + " count " +
                                            std::to_string(element.count) +
                                            ": expected zero or more");
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty())
                throw InputError(where, "expected an 'element' line before the first property");
            PlyElement& element = header.elements.back();
            PlyProperty property = parse_property(words, where);
            if (find_property(element, property.name) >= 0)
                throw InputError(where, "property '" + property.name +
                                            "' appears twice in element " + element.name);
            element.properties.push_back(std::move(property));
        } else if (keyword == "end_header") {
            if (!have_format)
                throw InputError(where, "expected a 'format' line before end_header");
            for (const PlyElement& element : header.elements)
                if (element.properties.empty() && element.count > 0)
                    throw InputError(at_line(file, element.line),
                                     "element " + element.name + " has " +
                                         std::to_string(element.count) +
                                         " items but no properties");
            header.data_offset = line.end;
            header.end_line = line.number;
            return header;
        } else {
            throw InputError(where, "header line '" + std::string(trim(line.text).substr(0, 60)) +
                                        "': expected format, element, property, comment, "
                                        "obj_info or end_header");
        }
    }
    throw InputError(file, "PLY header has no end_header line");
}

} // namespace volfuse::io
