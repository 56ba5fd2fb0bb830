// The bounded XML tokenizer of xml_tokenizer.hpp. Every read goes through pos_ < text_.size()
// checks; limits on names, attributes and nesting keep hostile input from growing memory.
#include "xml_tokenizer.hpp"

#include <cstdint>

#include <volfuse/error.hpp>

namespace volfuse::io {
namespace {

constexpr std::size_t kMaxNameLength = 256;
constexpr std::size_t kMaxAttributes = 256;
constexpr std::size_t kMaxDepth = 256;

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool is_name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == ':' || (static_cast<unsigned char>(c) >= 0x80);
}

void append_utf8(std::string& out, std::uint32_t code) {
    if (code < 0x80) {
        out += char(code);
    } else if (code < 0x800) {
        out += char(0xC0 | (code >> 6));
        out += char(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
        out += char(0xE0 | (code >> 12));
        out += char(0x80 | ((code >> 6) & 0x3F));
        out += char(0x80 | (code & 0x3F));
    } else {
        out += char(0xF0 | (code >> 18));
        out += char(0x80 | ((code >> 12) & 0x3F));
        out += char(0x80 | ((code >> 6) & 0x3F));
        out += char(0x80 | (code & 0x3F));
    }
}

// Decodes one entity body (between '&' and ';'); false when it is not one XML knows.
bool decode_entity(std::string_view body, std::string& out) {
    if (body == "lt")
        out += '<';
    else if (body == "gt")
        out += '>';
    else if (body == "amp")
        out += '&';
    else if (body == "quot")
        out += '"';
    else if (body == "apos")
        out += '\'';
    else if (body.size() >= 2 && body[0] == '#') {
        const bool hex = body[1] == 'x' || body[1] == 'X';
        std::string_view digits = body.substr(hex ? 2 : 1);
        if (digits.empty() || digits.size() > 8)
            return false;
        std::uint32_t code = 0;
        for (char c : digits) {
            int digit = -1;
            if (c >= '0' && c <= '9')
                digit = c - '0';
            else if (hex && c >= 'a' && c <= 'f')
                digit = c - 'a' + 10;
            else if (hex && c >= 'A' && c <= 'F')
                digit = c - 'A' + 10;
            if (digit < 0)
                return false;
            code = code * (hex ? 16u : 10u) + std::uint32_t(digit);
        }
        if (code == 0 || code > 0x10FFFF)
            return false;
        append_utf8(out, code);
    } else {
        return false;
    }
    return true;
}

} // namespace

const std::string* XmlToken::attribute(std::string_view attribute_name) const {
    for (const XmlAttribute& a : attributes)
        if (a.name == attribute_name)
            return &a.value;
    return nullptr;
}

XmlTokenizer::XmlTokenizer(std::string_view text, std::string where)
    : text_(text), where_(std::move(where)) {}

std::string XmlTokenizer::where(int line) const {
    return where_ + ":" + std::to_string(line);
}

void XmlTokenizer::fail(int line, const std::string& what) const {
    throw InputError(where(line), what);
}

void XmlTokenizer::advance(std::size_t n) {
    for (std::size_t i = 0; i < n && pos_ < text_.size(); ++i, ++pos_)
        if (text_[pos_] == '\n')
            ++line_;
}

void XmlTokenizer::skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_]))
        advance(1);
}

XmlToken XmlTokenizer::next() {
    while (true) {
        if (pos_ >= text_.size()) {
            if (!open_.empty())
                fail(line_, "file ends inside <" + open_.back().name + "> opened at line " +
                                std::to_string(open_.back().line));
            XmlToken end;
            end.begin = end.end = pos_;
            end.line = line_;
            return end;
        }
        if (text_[pos_] == '<') {
            std::string_view rest = text_.substr(pos_);
            if (rest.starts_with("<?") || rest.starts_with("<!")) {
                skip_comment_or_declaration();
                continue;
            }
            return read_tag();
        }
        // Text up to the next '<' (or the end); blank text is not reported.
        XmlToken token;
        token.kind = XmlToken::Kind::Text;
        token.begin = pos_;
        token.line = line_;
        std::size_t stop = text_.find('<', pos_);
        if (stop == std::string_view::npos)
            stop = text_.size();
        token.text = text_.substr(pos_, stop - pos_);
        advance(stop - pos_);
        token.end = pos_;
        bool blank = true;
        for (char c : token.text)
            blank = blank && is_space(c);
        if (!blank) {
            if (open_.empty())
                fail(token.line, "expected a tag, found text outside any element");
            return token;
        }
    }
}

void XmlTokenizer::skip_comment_or_declaration() {
    const int start_line = line_;
    std::string_view rest = text_.substr(pos_);
    std::string_view close;
    if (rest.starts_with("<!--"))
        close = "-->";
    else if (rest.starts_with("<?"))
        close = "?>";
    else if (rest.starts_with("<![CDATA["))
        fail(line_, "CDATA sections are not supported");
    else
        close = ">"; // <!DOCTYPE ...> without an internal subset
    const std::size_t stop = text_.find(close, pos_ + 2);
    if (stop == std::string_view::npos)
        fail(start_line, "unterminated markup: expected '" + std::string(close) + "'");
    advance(stop + close.size() - pos_);
}

std::string XmlTokenizer::read_name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && is_name_char(text_[pos_])) {
        if (pos_ - start >= kMaxNameLength)
            fail(line_, "name longer than " + std::to_string(kMaxNameLength) + " characters");
        advance(1);
    }
    if (pos_ == start) {
        const std::string found = pos_ < text_.size() ? std::string(1, text_[pos_]) : "end of file";
        fail(line_, "expected a name, found '" + found + "'");
    }
    return std::string(text_.substr(start, pos_ - start));
}

std::string XmlTokenizer::read_attribute_value(int tag_line) {
    if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\''))
        fail(line_, "expected a quoted attribute value");
    const char quote = text_[pos_];
    advance(1);
    const std::size_t stop = text_.find(quote, pos_);
    if (stop == std::string_view::npos)
        fail(tag_line, "unterminated attribute value (missing closing quote)");
    std::string value;
    value.reserve(stop - pos_);
    while (pos_ < stop) {
        const char c = text_[pos_];
        if (c == '<')
            fail(line_, "'<' inside an attribute value");
        if (c == '&') {
            const std::size_t semi = text_.find(';', pos_);
            if (semi == std::string_view::npos || semi > stop || semi - pos_ > 12)
                fail(line_, "malformed entity reference in an attribute value");
            std::string_view body = text_.substr(pos_ + 1, semi - pos_ - 1);
            if (!decode_entity(body, value))
                fail(line_, "unknown entity '&" + std::string(body) + ";'");
            advance(semi + 1 - pos_);
            continue;
        }
        value += c;
        advance(1);
    }
    advance(1); // the closing quote
    return value;
}

XmlToken XmlTokenizer::read_tag() {
    XmlToken token;
    token.begin = pos_;
    token.line = line_;
    advance(1); // '<'
    const bool closing = pos_ < text_.size() && text_[pos_] == '/';
    if (closing)
        advance(1);
    token.name = read_name();
    if (closing) {
        token.kind = XmlToken::Kind::EndTag;
        skip_space();
        if (pos_ >= text_.size() || text_[pos_] != '>')
            fail(token.line, "expected '>' to end </" + token.name + ">");
        advance(1);
        if (open_.empty())
            fail(token.line, "</" + token.name + "> closes nothing");
        if (open_.back().name != token.name)
            fail(token.line, "expected </" + open_.back().name + "> (opened at line " +
                                 std::to_string(open_.back().line) + "), found </" + token.name +
                                 ">");
        open_.pop_back();
        token.end = pos_;
        return token;
    }
    token.kind = XmlToken::Kind::StartTag;
    while (true) {
        const std::size_t before = pos_;
        skip_space();
        if (pos_ >= text_.size())
            fail(token.line, "file ends inside <" + token.name + ">");
        const char c = text_[pos_];
        if (c == '>') {
            advance(1);
            break;
        }
        if (c == '/') {
            advance(1);
            if (pos_ >= text_.size() || text_[pos_] != '>')
                fail(line_, "expected '>' after '/' in <" + token.name + ">");
            advance(1);
            token.self_closing = true;
            break;
        }
        if (pos_ == before)
            fail(line_, "expected whitespace before an attribute of <" + token.name + ">");
        if (token.attributes.size() >= kMaxAttributes)
            fail(token.line, "more than " + std::to_string(kMaxAttributes) + " attributes");
        XmlAttribute attribute;
        attribute.name = read_name();
        skip_space();
        if (pos_ >= text_.size() || text_[pos_] != '=')
            fail(line_, "expected '=' after attribute " + attribute.name);
        advance(1);
        skip_space();
        attribute.value = read_attribute_value(token.line);
        if (token.attribute(attribute.name))
            fail(token.line, "attribute " + attribute.name + " given twice");
        token.attributes.push_back(std::move(attribute));
    }
    if (!token.self_closing) {
        if (open_.size() >= kMaxDepth)
            fail(token.line, "elements nested deeper than " + std::to_string(kMaxDepth));
        open_.push_back({token.name, token.line});
    }
    token.end = pos_;
    return token;
}

} // namespace volfuse::io
