// A small, bounded tokenizer for the XML that VTK writes (.vti): the <?xml?> declaration,
// comments, start tags with quoted attributes, end tags, self-closing tags and text. It checks
// that tags nest, never reads past its buffer and throws InputError("file:line", ...) on anything
// malformed. No DTDs, CDATA or namespaces: VTK writes none. The caller may stop early (the raw
// AppendedData section of a .vti is not XML) and carry on from offset() itself.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace volfuse::io {

struct XmlAttribute {
    std::string name;
    std::string value; // with the five named entities and &#..; references decoded
};

struct XmlToken {
    enum class Kind { StartTag, EndTag, Text, End };
    Kind kind = Kind::End;
    std::string name;                     // StartTag and EndTag
    std::vector<XmlAttribute> attributes; // StartTag only, in file order
    bool self_closing = false;            // StartTag written as <name ... />
    std::string_view text;                // Text only: raw characters, a view into the buffer
    std::size_t begin = 0;                // byte range of the token in the buffer, [begin, end)
    std::size_t end = 0;
    int line = 1; // line (1-based) where the token starts

    // The attribute's value, or null when the tag has no such attribute.
    const std::string* attribute(std::string_view attribute_name) const;
};

class XmlTokenizer {
public:
    // `text` must outlive the tokenizer and its tokens; `where` names the file in errors.
    XmlTokenizer(std::string_view text, std::string where);

    // The next start tag, end tag or non-blank text (text that is only whitespace is skipped),
    // or Kind::End at the end of the buffer. Throws on malformed markup, on an end tag that does
    // not close the innermost open element, and at the end of the buffer while elements are open.
    XmlToken next();

    std::size_t offset() const { return pos_; } // byte just after the last token returned
    int line() const { return line_; }          // line of offset()
    std::size_t depth() const { return open_.size(); }
    // "file:line" for messages.
    std::string where(int line) const;

private:
    XmlToken read_tag();
    void skip_comment_or_declaration();
    std::string read_name();
    std::string read_attribute_value(int tag_line);
    void skip_space();
    void advance(std::size_t n);
    [[noreturn]] void fail(int line, const std::string& what) const;

    std::string_view text_;
    std::string where_;
    std::size_t pos_ = 0;
    int line_ = 1;
    struct Open {
        std::string name;
        int line;
    };
    std::vector<Open> open_;
};

} // namespace volfuse::io
