// The OBJ reader (see obj.hpp): one pass over the lines collecting vertices, normals and
// fanned face corners, then one pass building the indexed mesh from the corners.
#include "io/mesh/obj.hpp"

#include <array>
#include <string_view>
#include <unordered_map>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"
#include "io/raw_data.hpp"
#include "io/text_fields.hpp"

namespace volfuse::io {

namespace {

// One face corner: 0-based indices into the file's v and vn lists; normal < 0 when none.
struct Corner {
    std::uint32_t vertex = 0;
    std::int64_t normal = -1;
};
using CornerTriangle = std::array<Corner, 3>;

bool is_skipped(std::string_view keyword) {
    static constexpr std::string_view kSkipped[] = {
        "vt",   "vp",         "g",         "o",     "s",     "usemtl", "mtllib",   "l",
        "p",    "cstype",     "deg",       "bmat",  "step",  "parm",   "trim",     "hole",
        "scrv", "sp",         "end",       "con",   "mg",    "bevel",  "c_interp", "d_interp",
        "lod",  "shadow_obj", "trace_obj", "ctech", "stech", "maplib", "usemap",
    };
    for (std::string_view s : kSkipped)
        if (keyword == s)
            return true;
    return false;
}

// A 1-based or negative (relative) OBJ index of one of the `count` items of `what` defined
// so far, as a 0-based index.
std::uint32_t resolve(std::string_view word, std::size_t count, const char* what,
                      const std::string& where) {
    const std::int64_t index = parse_int(word, where, std::string("face ") + what + " index");
    const std::int64_t n = std::int64_t(count);
    if (index > 0 && index <= n)
        return std::uint32_t(index - 1);
    if (index < 0 && -index <= n)
        return std::uint32_t(n + index);
    throw InputError(where, std::string("face ") + what + " index " + std::to_string(index) +
                                ": expected 1 to " + std::to_string(n) + " or -1 to -" +
                                std::to_string(n) + " (" + std::to_string(n) + " " + what +
                                "s defined so far)");
}

struct ObjData {
    std::vector<glm::dvec3> positions;
    std::vector<glm::vec3> colors;
    std::vector<glm::dvec3> normals;
    std::size_t texcoord_count = 0;
    std::vector<CornerTriangle> triangles;
    std::size_t corners_with_normal = 0;
    std::size_t corner_count = 0;
};

glm::dvec3 parse_vec3(const std::vector<std::string_view>& words, std::size_t first,
                      const std::string& where, const char* key) {
    return {parse_double(words[first], where, key), parse_double(words[first + 1], where, key),
            parse_double(words[first + 2], where, key)};
}

void read_vertex(const std::vector<std::string_view>& words, const std::string& where,
                 ObjData& data) {
    const std::size_t n = words.size() - 1;
    if (n != 3 && n != 4 && n != 6)
        throw InputError(where, "v with " + std::to_string(n) +
                                    " numbers: expected x y z, x y z w or x y z r g b");
    auto at = [&] { return where; };
    const bool has_color = n == 6;
    if (!data.positions.empty() && has_color != !data.colors.empty())
        throw InputError(where, has_color ? "v has a colour, but the vertices before it have none"
                                          : "v has no colour, but the vertices before it have");
    checked_vertex_count(data.positions.size() + 1, where);
    data.positions.push_back(checked_position(parse_vec3(words, 1, where, "v"), at));
    if (has_color)
        data.colors.push_back(checked_color(parse_vec3(words, 4, where, "v colour"), at));
}

void read_face(const std::vector<std::string_view>& words, const std::string& where, ObjData& data,
               std::vector<Corner>& corners) {
    corners.clear();
    for (std::size_t w = 1; w < words.size(); ++w) {
        const std::string_view word = words[w];
        const std::size_t slash1 = word.find('/');
        const std::size_t slash2 =
            slash1 == std::string_view::npos ? slash1 : word.find('/', slash1 + 1);
        if (slash2 != std::string_view::npos &&
            word.find('/', slash2 + 1) != std::string_view::npos)
            throw InputError(where, "face corner '" + std::string(word) +
                                        "': expected v, v/vt, v//vn or v/vt/vn");
        Corner corner;
        corner.vertex = resolve(word.substr(0, slash1), data.positions.size(), "vertex", where);
        if (slash1 != std::string_view::npos) {
            const std::string_view texcoord = word.substr(slash1 + 1, slash2 - slash1 - 1);
            if (!texcoord.empty())
                resolve(texcoord, data.texcoord_count, "texture coordinate", where);
            if (slash2 != std::string_view::npos)
                corner.normal =
                    resolve(word.substr(slash2 + 1), data.normals.size(), "normal", where);
        }
        corners.push_back(corner);
    }
    if (corners.size() < 3)
        throw_bad_polygon(corners.size(), where);
    for (const Corner& c : corners)
        data.corners_with_normal += c.normal >= 0 ? 1 : 0;
    data.corner_count += corners.size();
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
        data.triangles.push_back({corners[0], corners[i], corners[i + 1]});
}

ObjData read_statements(std::string_view text, const std::string& file, const Progress& progress) {
    ObjData data;
    LineCursor cursor(text);
    TextLine line;
    std::vector<Corner> corners;
    ProgressTicker ticker(progress, text.size() / 30); // about 30 bytes a line
    while (cursor.next(line)) {
        ticker.tick();
        std::string_view content = line.text;
        content = content.substr(0, content.find('#'));
        const std::vector<std::string_view> words = split_words(trim(content));
        if (words.empty())
            continue;
        const std::string_view keyword = words[0];
        const std::string where = at_line(file, line.number);
        if (keyword == "v") {
            read_vertex(words, where, data);
        } else if (keyword == "vn") {
            if (words.size() != 4)
                throw InputError(where, "vn: expected 3 numbers");
            data.normals.push_back(
                unit_normal(parse_vec3(words, 1, where, "vn"), [&] { return where; }));
        } else if (keyword == "f") {
            read_face(words, where, data, corners);
        } else if (keyword == "vt") {
            ++data.texcoord_count;
        } else if (keyword == "curv" || keyword == "curv2" || keyword == "surf") {
            throw InputError(where, "free-form statement '" + std::string(keyword) +
                                        "': not supported, expected polygonal faces (f)");
        } else if (!is_skipped(keyword)) {
            throw InputError(where, "unknown statement '" + std::string(keyword.substr(0, 40)) +
                                        "': expected v, vn, f or another OBJ statement");
        }
    }
    ticker.finish();
    return data;
}

} // namespace

TriangleMesh read_obj(const std::filesystem::path& path, const Progress& progress) {
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = read_file(path);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    ObjData data = read_statements(text, file, progress);

    TriangleMesh mesh;
    mesh.triangles.reserve(data.triangles.size());
    if (data.corner_count == 0 || data.corners_with_normal < data.corner_count) {
        // No per-vertex normals: the file's vertices as they are.
        mesh.positions = std::move(data.positions);
        mesh.colors = std::move(data.colors);
        for (const CornerTriangle& t : data.triangles)
            mesh.triangles.emplace_back(t[0].vertex, t[1].vertex, t[2].vertex);
        return mesh;
    }
    // One vertex per distinct (v, vn) pair, in first-use order.
    std::unordered_map<std::uint64_t, std::uint32_t> vertex_of_pair;
    for (const CornerTriangle& t : data.triangles) {
        glm::uvec3 triangle;
        for (int c = 0; c < 3; ++c) {
            const std::uint64_t key =
                (std::uint64_t(t[c].vertex) << 32) | std::uint64_t(t[c].normal);
            auto [it, inserted] =
                vertex_of_pair.try_emplace(key, std::uint32_t(mesh.positions.size()));
            if (inserted) {
                checked_vertex_count(mesh.positions.size() + 1, file);
                mesh.positions.push_back(data.positions[t[c].vertex]);
                mesh.normals.push_back(data.normals[std::size_t(t[c].normal)]);
                if (!data.colors.empty())
                    mesh.colors.push_back(data.colors[t[c].vertex]);
            }
            triangle[c] = it->second;
        }
        mesh.triangles.push_back(triangle);
    }
    return mesh;
}

} // namespace volfuse::io
