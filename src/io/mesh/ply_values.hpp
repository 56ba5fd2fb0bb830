// The two ways PLY data is stored, behind one interface that ply.cpp's element readers are
// written against: AsciiPlyValues (one item a line, values separated by spaces) and
// BinaryPlyValues (packed values in either byte order). Each value is read as the property's
// declared type and checked against it (an ascii "300" for a uchar is refused); every read is
// bounds-checked, and list lengths are checked against what is left before anyone allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh/ply_header.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

class AsciiPlyValues {
public:
    // `body` is the text after the end_header line, whose number is `end_line`.
    AsciiPlyValues(std::string_view body, int end_line, std::string file)
        : cursor_(body), body_size_(body.size()), line_offset_(end_line), file_(std::move(file)) {}

    // Moves to the next non-blank line, which holds one item of `element`.
    void begin_item(const PlyElement& element);
    // Throws unless the item's line has no values left.
    void end_item(const PlyElement& element);
    double real(PlyType type);
    std::int64_t integer(PlyType type);
    void skip(PlyType) { word(); }
    // A list's length read as `count_type`, checked against the values left on the line.
    std::size_t list_length(PlyType count_type, PlyType item_type);
    // Throws unless only blank lines remain.
    void finish();
    std::string where() const;
    // Bytes after the header, for the counts check.
    std::size_t bytes_left() const { return body_size_; }
    // The least bytes one value takes: a digit and a separator.
    static constexpr std::size_t kMinValueBytes = 2;

private:
    std::string_view word();

    LineCursor cursor_;
    std::size_t body_size_;
    int line_offset_;
    std::string file_;
    TextLine line_;
    std::vector<std::string_view> words_;
    std::size_t next_word_ = 0;
};

class BinaryPlyValues {
public:
    // Reads `file_bytes` (the whole file) from `data_offset`, just past the end_header line.
    BinaryPlyValues(std::span<const std::uint8_t> file_bytes, std::size_t data_offset,
                    std::string file, Endian order)
        : reader_(file_bytes, file, order), file_(std::move(file)) {
        reader_.seek(data_offset);
    }

    void begin_item(const PlyElement&) {}
    void end_item(const PlyElement&) {}
    double real(PlyType type);
    std::int64_t integer(PlyType type);
    void skip(PlyType type) { reader_.skip(ply_type_size(type)); }
    std::size_t list_length(PlyType count_type, PlyType item_type);
    void finish();
    std::string where() const;
    std::size_t bytes_left() const { return reader_.remaining(); }

private:
    ByteReader reader_;
    std::string file_;
};

} // namespace volfuse::io
