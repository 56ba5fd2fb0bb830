// The CIF tokenizer and table reader (see cif_tokens.hpp). Quoting follows CIF 1.1: a quoted
// value ends at its quote character followed by white space or the end of the line, so
// 'O5'' is not closed by its inner quote and "C1'" holds one; a text field runs from a ';' at
// the start of a line to the next line that starts with ';'.
#include "io/molecule/cif_tokens.hpp"

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

enum class Kind { Value, Tag, Loop, Data, Save, Global, Stop, End };

struct Token {
    Kind kind = Kind::End;
    CifValue value;
};

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

class Tokenizer {
public:
    Tokenizer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    Token next() {
        while (true) {
            while (pos_ < text_.size() && is_space(text_[pos_]))
                if (text_[pos_++] == '\n')
                    ++line_;
            if (pos_ >= text_.size())
                return {Kind::End, {{}, false, line_}};
            const char c = text_[pos_];
            if (c == '#') {
                while (pos_ < text_.size() && text_[pos_] != '\n')
                    ++pos_;
                continue;
            }
            if (c == ';' && (pos_ == 0 || text_[pos_ - 1] == '\n'))
                return text_field();
            if (c == '\'' || c == '"')
                return quoted(c);
            return bare();
        }
    }

private:
    Token text_field() {
        const int start_line = line_;
        const std::size_t close = text_.find("\n;", pos_);
        if (close == std::string_view::npos)
            throw InputError(at_line(file_, start_line),
                             "text field not closed: expected a line starting with ';'");
        const std::string_view body = text_.substr(pos_ + 1, close - pos_ - 1);
        for (char ch : body)
            if (ch == '\n')
                ++line_;
        ++line_; // the "\n" before the closing ';'
        pos_ = close + 2;
        return {Kind::Value, {body, true, start_line}};
    }

    Token quoted(char quote) {
        for (std::size_t j = pos_ + 1; j < text_.size() && text_[j] != '\n'; ++j)
            if (text_[j] == quote && (j + 1 == text_.size() || is_space(text_[j + 1]))) {
                const std::string_view body = text_.substr(pos_ + 1, j - pos_ - 1);
                pos_ = j + 1;
                return {Kind::Value, {body, true, line_}};
            }
        throw InputError(at_line(file_, line_), std::string("unclosed quote: expected ") + quote +
                                                    " followed by a space or the end of the "
                                                    "line");
    }

    Token bare() {
        std::size_t j = pos_;
        while (j < text_.size() && !is_space(text_[j]))
            ++j;
        const std::string_view word = text_.substr(pos_, j - pos_);
        pos_ = j;
        Token token{Kind::Value, {word, false, line_}};
        if (word.front() == '_') {
            token.kind = Kind::Tag;
        } else if (word.size() >= 5 && word[4] == '_') {
            const std::string head = lowercase(word.substr(0, 5));
            if (head == "data_")
                token.kind = Kind::Data;
            else if (head == "loop_" && word.size() == 5)
                token.kind = Kind::Loop;
            else if (head == "save_")
                token.kind = Kind::Save;
            else if (head == "stop_" && word.size() == 5)
                token.kind = Kind::Stop;
        }
        if (word.size() == 7 && lowercase(word) == "global_")
            token.kind = Kind::Global;
        return token;
    }

    std::string_view text_;
    const std::string& file_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

// "_atom_site.Cartn_x" -> ("atom_site", "cartn_x"); a tag without '.' is a category of its own.
std::pair<std::string, std::string> split_tag(std::string_view tag) {
    tag.remove_prefix(1);
    const std::size_t dot = tag.find('.');
    if (dot == std::string_view::npos)
        return {lowercase(tag), std::string()};
    return {lowercase(tag.substr(0, dot)), lowercase(tag.substr(dot + 1))};
}

const char* describe(Kind kind) {
    switch (kind) {
    case Kind::Value:
        return "a value";
    case Kind::Tag:
        return "a tag";
    case Kind::Loop:
        return "loop_";
    case Kind::Data:
        return "a data block";
    case Kind::Save:
        return "a save frame";
    case Kind::Global:
        return "global_";
    case Kind::Stop:
        return "stop_";
    case Kind::End:
        break;
    }
    return "the end of the file";
}

} // namespace

int CifTable::column(std::string_view item) const {
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i] == item)
            return int(i);
    return -1;
}

void read_cif_tables(
    std::string_view text, const std::string& file,
    const std::function<bool(const std::string& category)>& wanted,
    const std::function<void(const CifTable&, const std::vector<CifValue>&)>& row) {
    Tokenizer tokens(text, file);
    Token token = tokens.next();
    if (token.kind != Kind::Data)
        throw InputError(at_line(file, token.value.line),
                         std::string("expected a data block (data_NAME), found ") +
                             describe(token.kind));
    token = tokens.next();

    CifTable pairs; // the tag-value pairs of the current category
    std::vector<CifValue> pair_values;
    bool pairs_wanted = false;
    auto flush_pairs = [&] {
        if (!pairs.items.empty() && pairs_wanted)
            row(pairs, pair_values);
        pairs = {};
        pair_values.clear();
    };

    std::vector<CifValue> values;
    while (token.kind != Kind::End && token.kind != Kind::Data) {
        const int line = token.value.line;
        if (token.kind == Kind::Tag) {
            auto [category, item] = split_tag(token.value.text);
            if (category != pairs.category || pairs.items.empty()) {
                flush_pairs();
                pairs.category = category;
                pairs.line = line;
                pairs_wanted = wanted(category);
            }
            const Token value = tokens.next();
            if (value.kind != Kind::Value)
                throw InputError(at_line(file, line), "tag " + std::string(token.value.text) +
                                                          ": expected a value, found " +
                                                          describe(value.kind));
            pairs.items.push_back(std::move(item));
            pair_values.push_back(value.value);
            token = tokens.next();
        } else if (token.kind == Kind::Loop) {
            flush_pairs();
            CifTable table;
            table.line = line;
            token = tokens.next();
            while (token.kind == Kind::Tag) {
                auto [category, item] = split_tag(token.value.text);
                if (table.items.empty())
                    table.category = category;
                else if (category != table.category)
                    throw InputError(at_line(file, token.value.line),
                                     "tag " + std::string(token.value.text) + " in a loop of _" +
                                         table.category + ": expected one category per loop");
                table.items.push_back(std::move(item));
                token = tokens.next();
            }
            if (table.items.empty())
                throw InputError(at_line(file, line), "loop_ without tags");
            const bool keep = wanted(table.category);
            std::size_t count = 0;
            values.clear();
            for (; token.kind == Kind::Value; token = tokens.next(), ++count) {
                if (!keep)
                    continue;
                values.push_back(token.value);
                if (values.size() == table.items.size()) {
                    row(table, values);
                    values.clear();
                }
            }
            if (count == 0 || count % table.items.size() != 0)
                throw InputError(at_line(file, line),
                                 "loop of _" + table.category + " has " + std::to_string(count) +
                                     " values for " + std::to_string(table.items.size()) +
                                     " items: expected whole rows (a multiple of " +
                                     std::to_string(table.items.size()) + ", at least one row)");
        } else {
            throw InputError(
                at_line(file, line),
                std::string("expected a tag or loop_, found ") + describe(token.kind) +
                    (token.kind == Kind::Value
                         ? " '" + std::string(token.value.text.substr(0, 40)) + "'"
                         : std::string()) +
                    (token.kind == Kind::Save ? " (save frames are not supported)" : ""));
        }
    }
    flush_pairs();
}

} // namespace volfuse::io
