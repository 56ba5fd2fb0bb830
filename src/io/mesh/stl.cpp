// The STL reader (see stl.hpp): format detection by size, the binary and ascii grammars, and
// the merging of equal positions.
#include "io/mesh/stl.hpp"

#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_map>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

constexpr std::size_t kHeaderBytes = 84;   // 80-byte header + uint32 triangle count
constexpr std::size_t kTriangleBytes = 50; // normal, 3 vertices (float32 x 12), uint16 attribute

// Gives each distinct position one index. -0 and +0 are the same position (they compare equal).
class PositionMerger {
public:
    explicit PositionMerger(TriangleMesh& mesh) : mesh_(mesh) {}
    template <class Where> std::uint32_t index(glm::dvec3 p, Where&& where) {
        p += glm::dvec3(0.0); // -0 + 0 = +0, so the bit patterns of equal positions are equal
        Key key;
        std::memcpy(key.bits, &p, sizeof key.bits);
        auto [it, inserted] = indices_.try_emplace(key, std::uint32_t(mesh_.positions.size()));
        if (inserted) {
            if (mesh_.positions.size() == std::numeric_limits<std::uint32_t>::max())
                checked_vertex_count(std::uint64_t(mesh_.positions.size()) + 1, where());
            mesh_.positions.push_back(p);
        }
        return it->second;
    }

private:
    struct Key {
        std::uint64_t bits[3];
        bool operator==(const Key& o) const {
            return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
        }
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = k.bits[0] * 0x9E3779B97F4A7C15ull;
            h = (h ^ (h >> 29) ^ k.bits[1]) * 0xBF58476D1CE4E5B9ull;
            h = (h ^ (h >> 32) ^ k.bits[2]) * 0x94D049BB133111EBull;
            return std::size_t(h ^ (h >> 31));
        }
    };
    TriangleMesh& mesh_;
    std::unordered_map<Key, std::uint32_t, Hash> indices_;
};

TriangleMesh read_binary(const std::vector<std::uint8_t>& bytes, std::size_t count,
                         const std::string& file, const Progress& progress) {
    TriangleMesh mesh;
    mesh.triangles.reserve(count); // count matches the file's size
    PositionMerger merger(mesh);
    ByteReader reader(bytes, file, Endian::Little);
    reader.seek(kHeaderBytes);
    ProgressTicker ticker(progress, count);
    for (std::size_t t = 0; t < count; ++t) {
        const std::size_t start = reader.offset();
        auto where = [&] { return at_byte(file, start); };
        reader.skip(12); // the facet normal
        glm::uvec3 triangle;
        for (int c = 0; c < 3; ++c) {
            glm::dvec3 p;
            p.x = reader.f32();
            p.y = reader.f32();
            p.z = reader.f32();
            triangle[c] = merger.index(checked_position(p, where), where);
        }
        reader.skip(2); // the attribute byte count
        mesh.triangles.push_back(triangle);
        ticker.tick();
    }
    ticker.finish();
    return mesh;
}

// The words of an ascii STL with their line numbers.
class Words {
public:
    Words(std::string_view text, std::string file) : cursor_(text), file_(std::move(file)) {}
    // The next word, or an empty view at the end of the file.
    std::string_view next() {
        while (next_ >= words_.size()) {
            if (!cursor_.next(line_))
                return {};
            words_ = split_words(trim(line_.text));
            next_ = 0;
        }
        return words_[next_++];
    }
    // Throws unless the next word is `keyword` (compared without case).
    void expect(const char* keyword) {
        const std::string_view word = next();
        if (lowercase(word) != keyword)
            throw InputError(where(), "expected '" + std::string(keyword) + "', found " +
                                          (word.empty() ? std::string("the end of the file")
                                                        : "'" + std::string(word) + "'"));
    }
    double number(const char* what) { return parse_double(next(), where(), what); }
    // Skips the rest of the current line (a solid's name).
    void skip_line() { next_ = words_.size(); }
    std::string where() const { return at_line(file_, line_.number); }
    int line() const { return line_.number; }

private:
    LineCursor cursor_;
    std::string file_;
    TextLine line_;
    std::vector<std::string_view> words_;
    std::size_t next_ = 0;
};

TriangleMesh read_ascii(const std::vector<std::uint8_t>& bytes, const std::string& file,
                        const Progress& progress) {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    TriangleMesh mesh;
    PositionMerger merger(mesh);
    Words words(text, file);
    std::vector<std::uint32_t> corners;
    ProgressTicker ticker(progress, text.size() / 200); // about 200 bytes a facet
    std::string_view word = words.next();
    if (lowercase(word) != "solid")
        throw InputError(words.where(), "expected 'solid'");
    int solids = 0;
    while (!word.empty()) { // one solid per turn; `word` is its "solid"
        if (lowercase(word) != "solid")
            throw InputError(words.where(), "expected 'solid' or the end of the file, found '" +
                                                std::string(word) + "'");
        ++solids;
        words.skip_line();
        while (true) {
            word = words.next();
            const std::string keyword = lowercase(word);
            if (keyword == "endsolid")
                break;
            if (keyword != "facet")
                throw InputError(words.where(),
                                 "expected 'facet' or 'endsolid', found " +
                                     (word.empty() ? std::string("the end of the file")
                                                   : "'" + std::string(word) + "'"));
            words.expect("normal");
            for (int c = 0; c < 3; ++c)
                words.number("facet normal");
            words.expect("outer");
            words.expect("loop");
            corners.clear();
            const int first_line = words.line();
            while (true) {
                word = words.next();
                const std::string vertex_keyword = lowercase(word);
                if (vertex_keyword == "endloop")
                    break;
                if (vertex_keyword != "vertex")
                    throw InputError(words.where(),
                                     "expected 'vertex' or 'endloop', found " +
                                         (word.empty() ? std::string("the end of the file")
                                                       : "'" + std::string(word) + "'"));
                glm::dvec3 p;
                p.x = words.number("vertex x");
                p.y = words.number("vertex y");
                p.z = words.number("vertex z");
                auto where = [&] { return words.where(); };
                corners.push_back(merger.index(checked_position(p, where), where));
            }
            add_polygon(mesh.triangles, corners, [&] { return at_line(file, first_line); });
            words.expect("endfacet");
            ticker.tick();
        }
        words.skip_line(); // the solid's name after endsolid
        word = words.next();
    }
    ticker.finish();
    return mesh;
}

} // namespace

TriangleMesh read_stl(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    if (bytes.size() >= kHeaderBytes) {
        ByteReader reader(bytes, file, Endian::Little);
        reader.seek(80);
        const std::uint64_t count = reader.u32();
        if (kHeaderBytes + kTriangleBytes * count == bytes.size())
            return read_binary(bytes, std::size_t(count), file, progress);
    }
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const std::string_view start = trim(text.substr(0, 80));
    // Text never holds a NUL byte, binary STL nearly always does (attribute bytes are zero):
    // a binary file of the wrong size that starts with "solid" gets the size message below.
    if (start.size() >= 5 && lowercase(start.substr(0, 5)) == "solid" &&
        (bytes.size() < kHeaderBytes || text.find('\0') == std::string_view::npos))
        return read_ascii(bytes, file, progress);
    if (bytes.size() < kHeaderBytes)
        throw InputError(file, "file is " + std::to_string(bytes.size()) +
                                   " bytes: expected a binary STL of at least 84 bytes or an "
                                   "ascii STL starting with 'solid'");
    ByteReader reader(bytes, file, Endian::Little);
    reader.seek(80);
    const std::uint64_t count = reader.u32();
    throw InputError(file, "binary STL of " + std::to_string(count) + " triangles: expected " +
                               std::to_string(kHeaderBytes + kTriangleBytes * count) +
                               " bytes (84 + 50 per triangle), found " +
                               std::to_string(bytes.size()));
}

} // namespace volfuse::io
