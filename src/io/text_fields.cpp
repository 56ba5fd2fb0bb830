// Text header helpers (see text_fields.hpp).
#include "io/text_fields.hpp"

#include <cctype>
#include <charconv>

#include <volfuse/error.hpp>

namespace volfuse::io {

std::string_view trim(std::string_view text) {
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!text.empty() && space(text.front()))
        text.remove_prefix(1);
    while (!text.empty() && space(text.back()))
        text.remove_suffix(1);
    return text;
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::vector<std::string_view> split_words(std::string_view text) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && (text[i] == ' ' || text[i] == '\t'))
            ++i;
        std::size_t start = i;
        while (i < text.size() && text[i] != ' ' && text[i] != '\t')
            ++i;
        if (i > start)
            words.push_back(text.substr(start, i - start));
    }
    return words;
}

bool LineCursor::next(TextLine& line) {
    if (offset_ >= text_.size())
        return false;
    std::size_t newline = text_.find('\n', offset_);
    std::size_t stop = newline == std::string_view::npos ? text_.size() : newline;
    std::string_view content = text_.substr(offset_, stop - offset_);
    if (!content.empty() && content.back() == '\r')
        content.remove_suffix(1);
    line.text = content;
    line.number = ++number_;
    line.end = newline == std::string_view::npos ? text_.size() : newline + 1;
    offset_ = line.end;
    return true;
}

double parse_double(std::string_view word, const std::string& where, const std::string& key) {
    std::string_view digits = word;
    if (!digits.empty() && digits.front() == '+')
        digits.remove_prefix(1);
    double value = 0.0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        throw InputError(where, key + ": expected a number, got '" + std::string(word) + "'");
    return value;
}

std::int64_t parse_int(std::string_view word, const std::string& where, const std::string& key) {
    std::string_view digits = word;
    if (!digits.empty() && digits.front() == '+')
        digits.remove_prefix(1);
    std::int64_t value = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        throw InputError(where, key + ": expected an integer, got '" + std::string(word) + "'");
    return value;
}

namespace {

template <class T, class Parse>
std::vector<T> parse_list(std::string_view text, std::size_t count, const std::string& where,
                          const std::string& key, const char* noun, Parse parse) {
    auto words = split_words(trim(text));
    if ((count > 0 && words.size() != count) || words.empty())
        throw InputError(where, key + ": expected " +
                                    (count > 0 ? std::to_string(count) : std::string("some")) +
                                    " " + noun + ", got " + std::to_string(words.size()) + " ('" +
                                    std::string(trim(text)) + "')");
    std::vector<T> out;
    out.reserve(words.size());
    for (auto word : words)
        out.push_back(parse(word, where, key));
    return out;
}

} // namespace

std::vector<double> parse_doubles(std::string_view text, std::size_t count,
                                  const std::string& where, const std::string& key) {
    return parse_list<double>(text, count, where, key, "numbers", parse_double);
}

std::vector<std::int64_t> parse_ints(std::string_view text, std::size_t count,
                                     const std::string& where, const std::string& key) {
    return parse_list<std::int64_t>(text, count, where, key, "integers", parse_int);
}

} // namespace volfuse::io
