// Parsing helpers for the text headers of NRRD and MetaImage: lines with their numbers, words,
// and numbers that throw InputError("FILE:LINE", "KEY: expected ..., got '...'") when malformed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace volfuse::io {

std::string_view trim(std::string_view text);
std::string lowercase(std::string_view text);
// Words separated by spaces and tabs.
std::vector<std::string_view> split_words(std::string_view text);

// One header line without its line ending; `end` is the byte offset just past its '\n' (or the
// end of the text), `number` counts from 1.
struct TextLine {
    std::string_view text;
    int number = 0;
    std::size_t end = 0;
};

// Reads lines one at a time from `text` (LF or CRLF endings).
class LineCursor {
public:
    explicit LineCursor(std::string_view text) : text_(text) {}
    // False at the end of the text.
    bool next(TextLine& line);

private:
    std::string_view text_;
    std::size_t offset_ = 0;
    int number_ = 0;
};

// The whole of `word` as a number; "where" is FILE:LINE and `key` the field being read.
double parse_double(std::string_view word, const std::string& where, const std::string& key);
std::int64_t parse_int(std::string_view word, const std::string& where, const std::string& key);
// Exactly `count` numbers separated by white space (count = 0: any number, at least one).
std::vector<double> parse_doubles(std::string_view text, std::size_t count,
                                  const std::string& where, const std::string& key);
std::vector<std::int64_t> parse_ints(std::string_view text, std::size_t count,
                                     const std::string& where, const std::string& key);

} // namespace volfuse::io
