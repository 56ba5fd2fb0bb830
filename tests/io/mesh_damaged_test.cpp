// Damaged mesh files: truncated data, indices out of range, counts far beyond the file's size,
// bad tokens and malformed headers, each refused with an InputError that names the file, the
// line (text) or byte offset (binary) and what was expected; then valid files of every format
// with bytes overwritten at random (fixed seed), which must load a mesh that keeps the
// TriangleMesh contract or throw InputError, nothing else.
#include <cstdio>
#include <gtest/gtest.h>
#include <random>

#include <volfuse/error.hpp>
#include <volfuse/mesh.hpp>

#include "io_test_files.hpp"

namespace volfuse {
namespace {

using testing::Bytes;
using testing::put;
using testing::throws_input_error;

const std::string kPlyVertexHeader = "element vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\n";
const std::string kPlyFaceHeader = "element face 1\nproperty list uchar int vertex_indices\n";

// Writes `text` to DIR/NAME and expects load_mesh to refuse it with a message that starts with
// the file's path and holds `expected`.
::testing::AssertionResult refuses(const testing::TempDir& dir, const std::string& name,
                                   const Bytes& bytes, const std::string& expected) {
    const auto path = dir / name;
    testing::write_bytes(path, bytes);
    auto result = throws_input_error([&] { load_mesh(path); }, expected);
    if (!result)
        return result;
    return throws_input_error([&] { load_mesh(path); }, path.string());
}
::testing::AssertionResult refuses(const testing::TempDir& dir, const std::string& name,
                                   const std::string& text, const std::string& expected) {
    return refuses(dir, name, testing::to_bytes(text), expected);
}

Bytes binary_ply(std::uint32_t face_count_in_header, int index) {
    Bytes bytes = testing::to_bytes("ply\nformat binary_little_endian 1.0\n" + kPlyVertexHeader +
                                    "element face " + std::to_string(face_count_in_header) +
                                    "\nproperty list uchar int vertex_indices\nend_header\n");
    for (int i = 0; i < 9; ++i)
        put(bytes, float(i), io::Endian::Little);
    bytes.push_back(3);
    for (int i : {0, 1, index})
        put(bytes, std::int32_t(i), io::Endian::Little);
    return bytes;
}

// Issue 14 item 4: a PLY claiming 2^40 vertices is refused from its header, before anything is
// allocated, in every format (the count against the bytes left in the file).
TEST(ResourceLimits, APlyClaiming2To40VerticesIsRefusedAtOnce) {
    testing::TempDir dir;
    const std::string header = "element vertex 1099511627776\nproperty float x\nproperty float y\n"
                               "property float z\n" +
                               kPlyFaceHeader + "end_header\n";
    for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        const auto path = dir / (format + ".ply");
        testing::write_text(path, "ply\nformat " + format + " 1.0\n" + header + "0 0 0\n");
        EXPECT_TRUE(testing::refused_quickly(
            [&] { load_mesh(path); }, format + ".ply:3: 1099511627776 vertex items need at least " +
                                          (format == "ascii" ? "6" : "12") + " bytes each"))
            << format;
    }
}

TEST(MeshDamaged, Ply) {
    testing::TempDir dir;
    const std::string ascii = "ply\nformat ascii 1.0\n";
    const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    // 10^12 faces in a file of a few hundred bytes: refused before anything is allocated.
    EXPECT_TRUE(refuses(dir, "huge.ply",
                        ascii + kPlyVertexHeader +
                            "element face 1000000000000\nproperty list uchar int vertex_indices\n"
                            "end_header\n" +
                            body,
                        "huge.ply:7: 1000000000000 face items need at least 2 bytes each"));
    Bytes huge = binary_ply(4000000000u, 2);
    EXPECT_TRUE(refuses(dir, "huge_binary.ply", huge,
                        "huge_binary.ply:7: 4000000000 face items need at least 1 bytes each"));
    // Binary data cut inside the face: the byte offset of the read that failed.
    Bytes cut = binary_ply(1, 2);
    cut.resize(cut.size() - 2);
    EXPECT_TRUE(refuses(dir, "cut.ply", cut, "list of 3 int values, but only 10 bytes are left"));
    Bytes out_of_range = binary_ply(1, 3);
    EXPECT_TRUE(refuses(dir, "range.ply", out_of_range,
                        "range.ply, byte offset " + std::to_string(out_of_range.size()) +
                            ": vertex index 3 out of range: expected 0 to 2 (3 vertices)"));
    // A list longer than the bytes left.
    Bytes long_list = binary_ply(1, 2);
    long_list[long_list.size() - 13] = 200;
    EXPECT_TRUE(refuses(dir, "list.ply", long_list, "list of 200 int values, but only 12 bytes"));

    const std::string header = ascii + kPlyVertexHeader + kPlyFaceHeader + "end_header\n";
    EXPECT_TRUE(refuses(dir, "index.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
                        "index.ply:13: vertex index 7 out of range"));
    EXPECT_TRUE(refuses(dir, "token.ply", header + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
                        "token.ply:11: float value: expected a number, got 'zero'"));
    EXPECT_TRUE(refuses(dir, "short.ply", header + "0 0 0\n1 0 0\n",
                        "short.ply:3: 3 vertex items need at least 6 bytes each"));
    EXPECT_TRUE(refuses(dir, "lines.ply", header + "0.0000000 0.0000000 0.0000000\n1 0 0\n",
                        "lines.ply: truncated: the data ends inside element vertex (3 items "
                        "declared on line 3)"));
    EXPECT_TRUE(refuses(dir, "extra.ply", header + "0 0 0 5\n1 0 0\n0 1 0\n3 0 1 2\n",
                        "extra.ply:10: expected 3 values for one vertex, found 4"));
    EXPECT_TRUE(refuses(dir, "two.ply", header + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
                        "two.ply:13: face with 2 vertices: expected at least 3"));
    EXPECT_TRUE(refuses(dir, "uchar.ply", header + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",
                        "uchar.ply:13: uchar value 300: expected 0 to 255"));
    EXPECT_TRUE(refuses(dir, "nan.ply", header + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
                        "nan.ply:11: vertex position"));
    EXPECT_TRUE(refuses(dir, "tail.ply", header + body + "0 0 0\n",
                        "tail.ply:14: expected the end of the file after the last element"));

    EXPECT_TRUE(refuses(dir, "magic.ply", "plx\n", "magic.ply:1: expected 'ply'"));
    EXPECT_TRUE(refuses(dir, "format.ply", "ply\nformat binary 1.0\n", "format.ply:2: format"));
    EXPECT_TRUE(refuses(dir, "noend.ply", ascii + kPlyVertexHeader, "no end_header line"));
    EXPECT_TRUE(refuses(dir, "type.ply", ascii + "element vertex 1\nproperty real x\n",
                        "type.ply:4: property type 'real'"));
    EXPECT_TRUE(refuses(dir, "countf.ply",
                        ascii + "element face 1\nproperty list float int vertex_indices\n",
                        "countf.ply:4: list count type float: expected an integer type"));
    EXPECT_TRUE(refuses(dir, "noxyz.ply",
                        ascii + "element vertex 1\nproperty float x\nproperty float y\n"
                                "end_header\n0 0\n",
                        "noxyz.ply:3: element vertex: expected the properties x, y and z"));
    EXPECT_TRUE(refuses(dir, "noindices.ply",
                        ascii + kPlyVertexHeader +
                            "element face 1\nproperty list uchar int v\n"
                            "end_header\n" +
                            body,
                        "noindices.ply:7: element face: expected a list property vertex_indices"));
    EXPECT_TRUE(refuses(dir, "empty.ply", ascii + "element thing 5\nend_header\n",
                        "empty.ply:3: element thing has 5 items but no properties"));
    EXPECT_TRUE(refuses(dir, "colour.ply",
                        ascii + kPlyVertexHeader +
                            "property int red\nproperty int green\nproperty int blue\n"
                            "end_header\n0 0 0 1 1 1\n0 0 0 1 1 1\n0 0 0 1 1 1\n",
                        "colour.ply:3: colour property red of type int"));
}

TEST(MeshDamaged, Obj) {
    testing::TempDir dir;
    const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_TRUE(refuses(dir, "zero.obj", v + "f 0 1 2\n",
                        "zero.obj:4: face vertex index 0: expected 1 to 3 or -1 to -3"));
    EXPECT_TRUE(refuses(dir, "range.obj", v + "f 1 2 4\n", "range.obj:4: face vertex index 4"));
    EXPECT_TRUE(
        refuses(dir, "negative.obj", v + "f -1 -2 -4\n", "negative.obj:4: face vertex index -4"));
    EXPECT_TRUE(refuses(dir, "normal.obj", v + "vn 0 0 1\nf 1//1 2//2 3//1\n",
                        "normal.obj:5: face normal index 2: expected 1 to 1"));
    EXPECT_TRUE(refuses(dir, "texcoord.obj", v + "f 1/1 2/1 3/1\n",
                        "texcoord.obj:4: face texture coordinate index 1"));
    EXPECT_TRUE(
        refuses(dir, "token.obj", "v 0 0 O\n", "token.obj:1: v: expected a number, got 'O'"));
    EXPECT_TRUE(refuses(dir, "count.obj", "v 0 0\n", "count.obj:1: v with 2 numbers"));
    EXPECT_TRUE(refuses(dir, "two.obj", v + "f 1 2\n", "two.obj:4: face with 2 vertices"));
    EXPECT_TRUE(
        refuses(dir, "slashes.obj", v + "f 1/1/1/1 2 3\n", "slashes.obj:4: face corner '1/1/1/1'"));
    EXPECT_TRUE(refuses(dir, "unknown.obj", v + "vertex 1 2 3\n",
                        "unknown.obj:4: unknown statement 'vertex'"));
    EXPECT_TRUE(refuses(dir, "curve.obj", v + "curv 0 1 1 2\n", "curve.obj:4: free-form"));
    EXPECT_TRUE(refuses(dir, "inf.obj", "vn inf 0 0\n", "inf.obj:1: normal"));
    EXPECT_TRUE(refuses(dir, "colour.obj", "v 0 0 0 1 0 0\nv 1 0 0\n",
                        "colour.obj:2: v has no colour, but the vertices before it have"));
    EXPECT_TRUE(refuses(dir, "bright.obj", "v 0 0 0 2 0 0\n", "bright.obj:1: colour"));
}

TEST(MeshDamaged, Stl) {
    testing::TempDir dir;
    // A binary file one byte short, with and without a header starting "solid".
    for (const std::string start : {"solid but binary", "binary"}) {
        Bytes bytes(80, ' ');
        std::copy(start.begin(), start.end(), bytes.begin());
        put(bytes, std::uint32_t(2), io::Endian::Little);
        bytes.resize(84 + 100 - 1, 0);
        EXPECT_TRUE(refuses(dir, "cut.stl", bytes,
                            "binary STL of 2 triangles: expected 184 bytes (84 + 50 per "
                            "triangle), found 183"))
            << start;
    }
    EXPECT_TRUE(refuses(dir, "tiny.stl", "abc", "tiny.stl: file is 3 bytes"));
    const std::string facet = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                              "vertex 1 0 0\n";
    EXPECT_TRUE(refuses(dir, "open.stl", facet,
                        "open.stl:5: expected 'vertex' or 'endloop', "
                        "found the end of the file"));
    EXPECT_TRUE(refuses(dir, "token.stl", facet + "vertex 0 one 0\nendloop\nendfacet\nendsolid\n",
                        "token.stl:6: vertex y: expected a number, got 'one'"));
    EXPECT_TRUE(refuses(dir, "two.stl", facet + "endloop\nendfacet\nendsolid\n",
                        "two.stl:3: face with 2 vertices"));
    EXPECT_TRUE(refuses(dir, "keyword.stl", "solid s\nfacet normal 0 0 1\nouter lop\n",
                        "keyword.stl:3: expected 'loop', found 'lop'"));
}

TEST(MeshDamaged, Off) {
    testing::TempDir dir;
    EXPECT_TRUE(refuses(dir, "huge.off", "OFF\n3 1000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                        "huge.off:2: 1000000000000 faces need at least 8 bytes each"));
    EXPECT_TRUE(refuses(dir, "hugev.off", "OFF\n100000000 1 0\n0 0 0\n",
                        "hugev.off:2: 100000000 vertices need at least 6 bytes each"));
    EXPECT_TRUE(refuses(dir, "range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                        "range.off:6: vertex index 3 out of range"));
    EXPECT_TRUE(refuses(dir, "short.off", "OFF\n3 1 0\n0.0 0.0 0.0\n1 0 0\n0 1 0\n3 0 1\n",
                        "short.off:6: face of 3 vertices: expected that many indices"));
    EXPECT_TRUE(refuses(dir, "cut.off",
                        "OFF\n3 1 0\n0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n",
                        "cut.off: truncated: the file ends where vertex 2 of 3 was expected"));
    EXPECT_TRUE(refuses(dir, "token.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
                        "token.off:4: vertex: expected a number, got 'x'"));
    EXPECT_TRUE(refuses(dir, "values.off", "OFF\n1 0 0\n0 0 0 1\n",
                        "values.off:3: vertex with 4 values: expected 3"));
    EXPECT_TRUE(refuses(dir, "keyword.off", "MESH\n1 0 0\n0 0 0\n", "keyword.off:1: expected OFF"));
    EXPECT_TRUE(refuses(dir, "four.off", "4OFF\n1 0 0\n0 0 0 1\n", "four.off:1: '4OFF'"));
    EXPECT_TRUE(refuses(dir, "binary.off", "OFF BINARY\n", "binary.off:1: binary OFF"));
    EXPECT_TRUE(refuses(dir, "counts.off", "OFF\n3\n", "counts.off:2: expected the counts"));
    EXPECT_TRUE(refuses(dir, "tail.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
                        "tail.off:7: expected the end of the file after 1 faces"));
}

// Small valid files of every format and variant, to damage.
std::vector<std::pair<std::string, Bytes>> valid_files() {
    std::vector<std::pair<std::string, Bytes>> files;
    const std::string ply_header = kPlyVertexHeader +
                                   "property uchar red\nproperty uchar green\n"
                                   "property uchar blue\n" +
                                   kPlyFaceHeader + "end_header\n";
    files.emplace_back("a.ply", testing::to_bytes("ply\nformat ascii 1.0\n" + ply_header +
                                                  "0 0 0 1 2 3\n1 0 0 4 5 6\n0 1 0 7 8 9\n"
                                                  "3 0 1 2\n"));
    for (io::Endian order : {io::Endian::Little, io::Endian::Big}) {
        Bytes b = testing::to_bytes(
            std::string("ply\nformat ") +
            (order == io::Endian::Little ? "binary_little_endian" : "binary_big_endian") +
            " 1.0\n" + ply_header);
        for (int i = 0; i < 3; ++i) {
            for (int a = 0; a < 3; ++a)
                put(b, float(i == a), order);
            for (int c = 0; c < 3; ++c)
                b.push_back(std::uint8_t(40 * i + c));
        }
        b.push_back(3);
        for (int i = 0; i < 3; ++i)
            put(b, std::int32_t(i), order);
        files.emplace_back(order == io::Endian::Little ? "l.ply" : "b.ply", b);
    }
    files.emplace_back("a.obj",
                       testing::to_bytes("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
                                         "vt 0 0\nf 1/1/1 2/1/1 4/1/1 3/1/1\nf -4 -3 -2\n"));
    files.emplace_back("a.off", testing::to_bytes("COFF\n4 2 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n"
                                                  "0 1 0 0 0 1 1\n1 1 0 1 1 1 1\n3 0 1 2\n"
                                                  "4 0 1 3 2\n"));
    files.emplace_back("a.stl", testing::to_bytes("solid s\nfacet normal 0 0 1\nouter loop\n"
                                                  "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                                                  "endloop\nendfacet\nendsolid s\n"));
    Bytes stl(80, 0);
    put(stl, std::uint32_t(2), io::Endian::Little);
    for (int t = 0; t < 2; ++t) {
        for (int k = 0; k < 12; ++k)
            put(stl, float(k % 4 == t), io::Endian::Little);
        put(stl, std::uint16_t(0), io::Endian::Little);
    }
    files.emplace_back("b.stl", stl);
    return files;
}

TEST(MeshDamaged, RandomBytesLoadOrAreRefused) {
    testing::TempDir dir;
    std::mt19937 random(2024);
    for (const auto& [name, original] : valid_files()) {
        SCOPED_TRACE(name);
        const auto path = dir / name;
        testing::write_bytes(path, original);
        ASSERT_FALSE(load_mesh(path).triangles.empty());
        int loaded = 0, refused = 0;
        for (int t = 0; t < 200; ++t) {
            Bytes damaged = original;
            const int edits = 1 + int(random() % 3);
            for (int e = 0; e < edits; ++e) // half printable, so text stays half-readable
                damaged[random() % damaged.size()] =
                    std::uint8_t(t % 2 ? ' ' + random() % 90 : random() % 256);
            if (t % 5 == 0)
                damaged.resize(random() % damaged.size()); // also cut some short
            testing::write_bytes(path, damaged);
            try {
                const TriangleMesh mesh = load_mesh(path);
                for (const glm::uvec3& tri : mesh.triangles)
                    ASSERT_TRUE(tri.x < mesh.positions.size() && tri.y < mesh.positions.size() &&
                                tri.z < mesh.positions.size())
                        << "trial " << t;
                ASSERT_TRUE(mesh.normals.empty() || mesh.normals.size() == mesh.positions.size());
                ASSERT_TRUE(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size());
                ++loaded;
            } catch (const InputError& e) {
                ASSERT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
                ++refused;
            }
        }
        // Both outcomes happen: the damage is not always fatal, and never crashes.
        EXPECT_GT(refused, 0) << loaded << " loaded";
        EXPECT_GT(loaded, 0) << refused << " refused";
        std::printf("%s: %d of 200 damaged copies loaded, %d refused\n", name.c_str(), loaded,
                    refused);
    }
}

} // namespace
} // namespace volfuse
