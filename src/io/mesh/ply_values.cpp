// Reading PLY values in ascii and in binary (see ply_values.hpp).
#include "io/mesh/ply_values.hpp"

#include <limits>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"

namespace volfuse::io {

namespace {

// The range of an integer type, for checking ascii values.
void integer_range(PlyType type, std::int64_t& lo, std::int64_t& hi) {
    switch (type) {
    case PlyType::Int8:
        lo = -128, hi = 127;
        return;
    case PlyType::UInt8:
        lo = 0, hi = 255;
        return;
    case PlyType::Int16:
        lo = -32768, hi = 32767;
        return;
    case PlyType::UInt16:
        lo = 0, hi = 65535;
        return;
    case PlyType::Int32:
        lo = std::numeric_limits<std::int32_t>::min(),
        hi = std::numeric_limits<std::int32_t>::max();
        return;
    default:
        lo = 0, hi = std::numeric_limits<std::uint32_t>::max();
        return;
    }
}

} // namespace

void AsciiPlyValues::begin_item(const PlyElement& element) {
    while (cursor_.next(line_)) {
        words_ = split_words(trim(line_.text));
        next_word_ = 0;
        if (!words_.empty())
            return;
    }
    throw InputError(file_, "truncated: the data ends inside element " + element.name + " (" +
                                std::to_string(element.count) + " items declared on line " +
                                std::to_string(element.line) + ")");
}

void AsciiPlyValues::end_item(const PlyElement& element) {
    if (next_word_ != words_.size())
        throw InputError(where(), "expected " + std::to_string(next_word_) + " values for one " +
                                      element.name + ", found " + std::to_string(words_.size()));
}

std::string_view AsciiPlyValues::word() {
    if (next_word_ >= words_.size())
        throw InputError(where(), "expected more values on this line (found " +
                                      std::to_string(words_.size()) + ")");
    return words_[next_word_++];
}

double AsciiPlyValues::real(PlyType type) {
    if (ply_type_is_integer(type))
        return double(integer(type));
    return parse_double(word(), where(), std::string(ply_type_name(type)) + " value");
}

std::int64_t AsciiPlyValues::integer(PlyType type) {
    const std::string_view w = word();
    const std::int64_t value = parse_int(w, where(), std::string(ply_type_name(type)) + " value");
    std::int64_t lo = 0, hi = 0;
    integer_range(type, lo, hi);
    if (value < lo || value > hi)
        throw InputError(where(), std::string(ply_type_name(type)) + " value " + std::string(w) +
                                      ": expected " + std::to_string(lo) + " to " +
                                      std::to_string(hi));
    return value;
}

std::size_t AsciiPlyValues::list_length(PlyType count_type, PlyType) {
    const std::int64_t count = integer(count_type);
    const std::size_t left = words_.size() - next_word_;
    if (count < 0 || std::uint64_t(count) > left)
        throw InputError(where(), "list of " + std::to_string(count) + " values, but " +
                                      std::to_string(left) + " are left on the line");
    return std::size_t(count);
}

void AsciiPlyValues::finish() {
    TextLine rest;
    while (cursor_.next(rest))
        if (!trim(rest.text).empty())
            throw InputError(at_line(file_, line_offset_ + rest.number),
                             "expected the end of the file after the last element, found '" +
                                 std::string(trim(rest.text).substr(0, 40)) + "'");
}

std::string AsciiPlyValues::where() const {
    return at_line(file_, line_offset_ + line_.number);
}

double BinaryPlyValues::real(PlyType type) {
    switch (type) {
    case PlyType::Float32:
        return double(reader_.f32());
    case PlyType::Float64:
        return reader_.f64();
    default:
        return double(integer(type));
    }
}

std::int64_t BinaryPlyValues::integer(PlyType type) {
    switch (type) {
    case PlyType::Int8:
        return std::int8_t(reader_.u8());
    case PlyType::UInt8:
        return reader_.u8();
    case PlyType::Int16:
        return reader_.i16();
    case PlyType::UInt16:
        return reader_.u16();
    case PlyType::Int32:
        return reader_.i32();
    case PlyType::UInt32:
        return reader_.u32();
    default:
        throw InputError(where(),
                         std::string(ply_type_name(type)) + " value: expected an integer type");
    }
}

std::size_t BinaryPlyValues::list_length(PlyType count_type, PlyType item_type) {
    const std::int64_t count = integer(count_type);
    const std::size_t size = ply_type_size(item_type);
    if (count < 0 || std::uint64_t(count) > reader_.remaining() / size)
        throw InputError(where(), "list of " + std::to_string(count) + " " +
                                      ply_type_name(item_type) + " values, but only " +
                                      std::to_string(reader_.remaining()) +
                                      " bytes are left in the file");
    return std::size_t(count);
}

void BinaryPlyValues::finish() {
    if (reader_.remaining() != 0)
        throw InputError(where(), "expected the end of the file after the last element, found " +
                                      std::to_string(reader_.remaining()) + " more bytes");
}

std::string BinaryPlyValues::where() const {
    return at_byte(file_, reader_.offset());
}

} // namespace volfuse::io
