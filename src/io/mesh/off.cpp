// The OFF reader (see off.hpp): the keyword and counts, the counts checked against the bytes
// left, then the vertex and face lines.
#include "io/mesh/off.hpp"

#include <string_view>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

// The least bytes a vertex line ("0 0 0\n") and a face line ("3 0 1 2\n") take.
constexpr std::size_t kMinVertexBytes = 6;
constexpr std::size_t kMinFaceBytes = 8;

struct OffKind {
    bool texcoords = false; // ST
    bool colors = false;    // C
    bool normals = false;   // N
};

// The non-blank lines of the file with comments removed, split into words.
class OffLines {
public:
    OffLines(std::string_view text, std::string file)
        : text_size_(text.size()), cursor_(text), file_(std::move(file)) {}
    // The next non-blank line's words; false at the end of the file.
    bool next(std::vector<std::string_view>& words) {
        while (cursor_.next(line_)) {
            std::string_view content = line_.text;
            words = split_words(trim(content.substr(0, content.find('#'))));
            if (!words.empty())
                return true;
        }
        return false;
    }
    // Like next(), throwing at the end of the file with `expected` in the message.
    void need(std::vector<std::string_view>& words, const char* expected) {
        if (!next(words))
            truncated(expected);
    }
    // Like next(), for item `index` of `count` (vertices or faces).
    void need(std::vector<std::string_view>& words, const char* item, std::size_t index,
              std::size_t count) {
        if (!next(words))
            truncated(
                (std::string(item) + " " + std::to_string(index) + " of " + std::to_string(count))
                    .c_str());
    }
    [[noreturn]] void truncated(const char* expected) const {
        throw InputError(file_, std::string("truncated: the file ends where ") + expected +
                                    " was expected (after line " + std::to_string(line_.number) +
                                    ")");
    }
    std::string where() const { return at_line(file_, line_.number); }
    std::size_t bytes_left() const { return text_size_ - line_.end; }

private:
    std::size_t text_size_;
    LineCursor cursor_;
    std::string file_;
    TextLine line_;
};

OffKind parse_keyword(std::string_view keyword, const std::string& where) {
    OffKind kind;
    const std::size_t n = keyword.size();
    if (n < 3 || keyword.substr(n - 3) != "OFF")
        throw InputError(where,
                         "expected OFF, COFF, NOFF or another [ST][C][N]OFF keyword, found '" +
                             std::string(keyword.substr(0, 40)) + "'");
    std::string_view prefix = keyword.substr(0, n - 3);
    if (prefix.substr(0, 2) == "ST")
        kind.texcoords = true, prefix.remove_prefix(2);
    if (!prefix.empty() && prefix.front() == 'C')
        kind.colors = true, prefix.remove_prefix(1);
    if (!prefix.empty() && prefix.front() == 'N')
        kind.normals = true, prefix.remove_prefix(1);
    if (!prefix.empty())
        throw InputError(where, "'" + std::string(keyword) +
                                    "': 4OFF, nOFF and other prefixes are not supported, "
                                    "expected [ST][C][N]OFF");
    return kind;
}

bool looks_real(std::string_view word) {
    return word.find_first_of(".eE") != std::string_view::npos;
}

void read_vertex(const std::vector<std::string_view>& words, const OffKind& kind,
                 const std::string& where, TriangleMesh& mesh) {
    const std::size_t fixed = 3 + (kind.normals ? 3 : 0) + (kind.texcoords ? 2 : 0);
    const std::size_t color_values = words.size() >= fixed ? words.size() - fixed : 0;
    const bool size_ok = words.size() >= fixed &&
                         (kind.colors ? color_values == 3 || color_values == 4 : color_values == 0);
    if (!size_ok)
        throw InputError(where, "vertex with " + std::to_string(words.size()) +
                                    " values: expected " + std::to_string(fixed) +
                                    (kind.colors ? " plus 3 or 4 colour values" : ""));
    auto at = [&] { return where; };
    auto vec3 = [&](std::size_t first, const char* key) {
        return glm::dvec3(parse_double(words[first], where, key),
                          parse_double(words[first + 1], where, key),
                          parse_double(words[first + 2], where, key));
    };
    mesh.positions.push_back(checked_position(vec3(0, "vertex"), at));
    if (kind.normals)
        mesh.normals.push_back(unit_normal(vec3(3, "vertex normal"), at));
    if (kind.colors) {
        const std::size_t first = kind.normals ? 6 : 3;
        const bool real = looks_real(words[first]) || looks_real(words[first + 1]) ||
                          looks_real(words[first + 2]);
        mesh.colors.push_back(
            checked_color(vec3(first, "vertex colour") / (real ? 1.0 : 255.0), at));
    }
}

void read_face(const std::vector<std::string_view>& words, std::size_t vertex_count,
               const std::string& where, std::vector<std::uint32_t>& corners, TriangleMesh& mesh) {
    const std::int64_t n = parse_int(words[0], where, "face vertex count");
    if (n < 0 || std::uint64_t(n) > words.size() - 1)
        throw InputError(where, "face of " + std::string(words[0]) +
                                    " vertices: expected that many indices after it, found " +
                                    std::to_string(words.size() - 1) + " values");
    auto at = [&] { return where; };
    corners.resize(std::size_t(n));
    for (std::size_t i = 0; i < corners.size(); ++i)
        corners[i] =
            checked_index(parse_int(words[i + 1], where, "face vertex index"), vertex_count, at);
    add_polygon(mesh.triangles, corners, at);
}

} // namespace

TriangleMesh read_off(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    OffLines lines(text, file);
    std::vector<std::string_view> words;
    lines.need(words, "the OFF keyword");
    const OffKind kind = parse_keyword(words[0], lines.where());
    words.erase(words.begin());
    if (!words.empty() && words[0] == "BINARY")
        throw InputError(lines.where(), "binary OFF is not supported, expected ascii");
    if (words.empty())
        lines.need(words, "the counts 'vertices faces edges'");
    if (words.size() != 2 && words.size() != 3)
        throw InputError(lines.where(), "expected the counts 'vertices faces edges'");
    const std::string where = lines.where();
    const std::size_t vertex_count =
        checked_vertex_count(checked_count(parse_int(words[0], where, "vertex count"),
                                           kMinVertexBytes, lines.bytes_left(), where, "vertices"),
                             where);
    const std::size_t face_count =
        checked_count(parse_int(words[1], where, "face count"), kMinFaceBytes,
                      lines.bytes_left() - vertex_count * kMinVertexBytes, where, "faces");

    TriangleMesh mesh;
    mesh.positions.reserve(vertex_count); // both counts are checked against the file's size
    mesh.triangles.reserve(face_count);
    ProgressTicker ticker(progress, vertex_count + face_count);
    for (std::size_t i = 0; i < vertex_count; ++i) {
        lines.need(words, "vertex", i, vertex_count);
        read_vertex(words, kind, lines.where(), mesh);
        ticker.tick();
    }
    std::vector<std::uint32_t> corners;
    for (std::size_t i = 0; i < face_count; ++i) {
        lines.need(words, "face", i, face_count);
        read_face(words, vertex_count, lines.where(), corners, mesh);
        ticker.tick();
    }
    if (lines.next(words))
        throw InputError(lines.where(), "expected the end of the file after " +
                                            std::to_string(face_count) + " faces, found '" +
                                            std::string(words[0].substr(0, 40)) + "'");
    ticker.finish();
    return mesh;
}

} // namespace volfuse::io
