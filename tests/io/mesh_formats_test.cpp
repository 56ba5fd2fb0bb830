// load_mesh() on small files written here in every variant each reader supports: PLY in ascii
// and both binary byte orders with every scalar type, normals, colours and properties and
// elements to skip; OBJ with every corner form, negative indices, quads and normals; STL ascii
// and binary (also with a header starting "solid"); OFF, COFF and NOFF; and the dispatch by
// extension. Every test states the mesh it expects exactly.
#include <cstring>
#include <gtest/gtest.h>
#include <sstream>

#include <volfuse/error.hpp>
#include <volfuse/mesh.hpp>

#include "io_test_files.hpp"

namespace volfuse {
namespace {

using testing::Bytes;
using testing::put;
using testing::throws_input_error;

// A quad (0 1 2 3) and a triangle (0 1 4) on five vertices with small integer coordinates
// (they fit every PLY type); fanned, the quad is (0 1 2) (0 2 3).
const std::vector<glm::dvec3> kPositions = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}, {1, 0, 4}};
const std::vector<std::vector<int>> kFaces = {{0, 1, 2, 3}, {0, 1, 4}};
const std::vector<glm::uvec3> kTriangles = {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}};

enum class Format { Ascii, Little, Big };
const char* format_name(Format f) {
    return f == Format::Ascii    ? "ascii"
           : f == Format::Little ? "binary_little_endian"
                                 : "binary_big_endian";
}

// Appends `value` as the PLY type `type` in `format` (ascii values end with a space).
void put_value(Bytes& out, const std::string& type, double value, Format format) {
    if (format == Format::Ascii) {
        std::ostringstream text;
        text << value << ' ';
        const std::string s = text.str();
        out.insert(out.end(), s.begin(), s.end());
        return;
    }
    const io::Endian order = format == Format::Little ? io::Endian::Little : io::Endian::Big;
    if (type == "char" || type == "int8")
        put(out, std::int8_t(value), order);
    else if (type == "uchar" || type == "uint8")
        put(out, std::uint8_t(value), order);
    else if (type == "short" || type == "int16")
        put(out, std::int16_t(value), order);
    else if (type == "ushort" || type == "uint16")
        put(out, std::uint16_t(value), order);
    else if (type == "int" || type == "int32")
        put(out, std::int32_t(value), order);
    else if (type == "uint" || type == "uint32")
        put(out, std::uint32_t(value), order);
    else if (type == "float" || type == "float32")
        put(out, float(value), order);
    else if (type == "double" || type == "float64")
        put(out, value, order);
    else
        ADD_FAILURE() << "put_value(): unknown type " << type;
}

void end_item(Bytes& out, Format format) {
    if (format == Format::Ascii)
        out.push_back('\n');
}

Bytes header(Format format, const std::string& elements) {
    return testing::to_bytes(std::string("ply\nformat ") + format_name(format) +
                             " 1.0\ncomment written by mesh_formats_test\n" + elements +
                             "end_header\n");
}

const char* kScalarTypes[] = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                              "float", "double", "int8",    "uint8",  "int16", "uint16",
                              "int32", "uint32", "float32", "float64"};
const char* kIntegerTypes[] = {"char", "uchar", "short", "ushort", "int", "uint", "int8", "uint32"};

TEST(MeshPly, EveryScalarTypeInEveryFormat) {
    testing::TempDir dir;
    for (Format format : {Format::Ascii, Format::Little, Format::Big}) {
        for (const char* type : kScalarTypes) {
            // Count and index types cycle through the integer types.
            const std::string index_type = kIntegerTypes[std::strlen(type) % 8];
            const std::string count_type = kIntegerTypes[(std::strlen(type) + 3) % 8];
            Bytes bytes = header(format, std::string("element vertex 5\nproperty ") + type +
                                             " x\nproperty " + type + " y\nproperty " + type +
                                             " z\nelement face 2\nproperty list " + count_type +
                                             " " + index_type + " vertex_indices\n");
            for (const glm::dvec3& p : kPositions) {
                for (int a = 0; a < 3; ++a)
                    put_value(bytes, type, p[a], format);
                end_item(bytes, format);
            }
            for (const auto& face : kFaces) {
                put_value(bytes, count_type, double(face.size()), format);
                for (int i : face)
                    put_value(bytes, index_type, i, format);
                end_item(bytes, format);
            }
            const auto path = dir / "mesh.ply";
            testing::write_bytes(path, bytes);
            SCOPED_TRACE(std::string(format_name(format)) + " " + type + " " + count_type + " " +
                         index_type);
            const TriangleMesh mesh = load_mesh(path);
            EXPECT_EQ(mesh.positions, kPositions);
            EXPECT_EQ(mesh.triangles, kTriangles);
            EXPECT_TRUE(mesh.normals.empty());
            EXPECT_TRUE(mesh.colors.empty());
        }
    }
}

TEST(MeshPly, NormalsColoursAndSkippedPropertiesAndElements) {
    testing::TempDir dir;
    const std::string elements =
        "element material 2\nproperty list uchar int ids\nproperty float shine\n"
        "element vertex 5\nproperty float nx\nproperty float ny\nproperty float nz\n"
        "property list ushort float weights\nproperty double x\nproperty float y\n"
        "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "property uchar alpha\n"
        "element face 2\nproperty uchar flags\nproperty list uchar uint vertex_index\n"
        "property list int short texnumbers\nproperty float quality\n"
        "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
    for (Format format : {Format::Ascii, Format::Little, Format::Big}) {
        SCOPED_TRACE(format_name(format));
        Bytes bytes = header(format, elements);
        for (int m = 0; m < 2; ++m) { // material: a list of m + 1 ints and a float
            put_value(bytes, "uchar", m + 1, format);
            for (int k = 0; k <= m; ++k)
                put_value(bytes, "int", 7, format);
            put_value(bytes, "float", 0.5, format);
            end_item(bytes, format);
        }
        for (std::size_t i = 0; i < kPositions.size(); ++i) {
            put_value(bytes, "float", 0, format); // normal (0, 0, 2 + i): unit after scaling
            put_value(bytes, "float", 0, format);
            put_value(bytes, "float", 2.0 + double(i), format);
            put_value(bytes, "ushort", double(i % 3), format); // a list of i % 3 weights
            for (std::size_t k = 0; k < i % 3; ++k)
                put_value(bytes, "float", 9, format);
            for (int a = 0; a < 3; ++a)
                put_value(bytes, a == 0 ? "double" : "float", kPositions[i][a], format);
            put_value(bytes, "uchar", 255, format); // colour (255, 51 i, 0), alpha 128
            put_value(bytes, "uchar", 51.0 * double(i), format);
            put_value(bytes, "uchar", 0, format);
            put_value(bytes, "uchar", 128, format);
            end_item(bytes, format);
        }
        for (const auto& face : kFaces) {
            put_value(bytes, "uchar", 3, format);
            put_value(bytes, "uchar", double(face.size()), format);
            for (int i : face)
                put_value(bytes, "uint", i, format);
            put_value(bytes, "int", 2, format);
            put_value(bytes, "short", 1, format);
            put_value(bytes, "short", 1, format);
            put_value(bytes, "float", 0.25, format);
            end_item(bytes, format);
        }
        put_value(bytes, "int", 0, format);
        put_value(bytes, "int", 1, format);
        end_item(bytes, format);
        const auto path = dir / "attributes.ply";
        testing::write_bytes(path, bytes);
        const TriangleMesh mesh = load_mesh(path);
        EXPECT_EQ(mesh.positions, kPositions);
        EXPECT_EQ(mesh.triangles, kTriangles);
        ASSERT_EQ(mesh.normals.size(), 5u);
        ASSERT_EQ(mesh.colors.size(), 5u);
        for (std::size_t i = 0; i < 5; ++i) {
            EXPECT_EQ(mesh.normals[i], glm::dvec3(0, 0, 1));
            EXPECT_EQ(mesh.colors[i], glm::vec3(1.0f, float(51.0 * double(i) / 255.0), 0.0f));
        }
    }
}

TEST(MeshPly, FloatAndUshortColours) {
    testing::TempDir dir;
    testing::write_text(dir / "float.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                           "property float x\nproperty float y\nproperty float z\n"
                                           "property float red\nproperty float green\n"
                                           "property float blue\nend_header\n"
                                           "0 0 0 0.25 0.5 1\n1 0 0 0 0 0\n0 1 0 1 1 1\n");
    const TriangleMesh f = load_mesh(dir / "float.ply");
    ASSERT_EQ(f.colors.size(), 3u);
    EXPECT_EQ(f.colors[0], glm::vec3(0.25f, 0.5f, 1.0f));
    testing::write_text(dir / "ushort.ply",
                        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                        "property float y\nproperty float z\nproperty ushort diffuse_red\n"
                        "property ushort diffuse_green\nproperty ushort diffuse_blue\n"
                        "end_header\n0 0 0 65535 0 13107\n");
    const TriangleMesh u = load_mesh(dir / "ushort.ply");
    ASSERT_EQ(u.colors.size(), 1u);
    EXPECT_EQ(u.colors[0], glm::vec3(1.0f, 0.0f, 0.2f));
}

TEST(MeshObj, CornerFormsNegativeIndicesAndQuads) {
    testing::TempDir dir;
    // The quad with v/vt, the triangle with negative indices; no normals, so the five file
    // vertices (and the unused sixth) are the mesh's vertices.
    testing::write_text(dir / "mesh.obj", "# a comment\nmtllib x.mtl\no thing\ng group\n"
                                          "v 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\nv 1 0 4\n"
                                          "v 9 9 9 1.0\nvt 0 0\nvt 1 1\ns off\nusemtl red\n"
                                          "f 1/1 2/2 3/1 4/2\n\nf -6 -5 -2 # triangle\n"
                                          "l 1 2\np 3\n");
    const TriangleMesh mesh = load_mesh(dir / "mesh.obj");
    std::vector<glm::dvec3> positions = kPositions;
    positions.push_back({9, 9, 9});
    EXPECT_EQ(mesh.positions, positions);
    EXPECT_EQ(mesh.triangles, kTriangles);
    EXPECT_TRUE(mesh.normals.empty());
}

TEST(MeshObj, NormalsSplitVerticesThatShareAPosition) {
    testing::TempDir dir;
    // Two triangles of the quad with their own normals: the shared corners 0 and 2 have a
    // different normal in each, so they become two vertices each (6 vertices in all).
    testing::write_text(dir / "normals.obj", "v 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\n"
                                             "vn 0 0 3\nvn 0 4 0\nvt 0.5 0.5\n"
                                             "f 1//1 2//1 3//1\nf 1/1/2 3/1/2 4/1/2\n");
    const TriangleMesh mesh = load_mesh(dir / "normals.obj");
    ASSERT_EQ(mesh.positions.size(), 6u);
    EXPECT_EQ(mesh.triangles, (std::vector<glm::uvec3>{{0, 1, 2}, {3, 4, 5}}));
    EXPECT_EQ(mesh.positions[3], kPositions[0]);
    EXPECT_EQ(mesh.positions[4], kPositions[2]);
    EXPECT_EQ(mesh.positions[5], kPositions[3]);
    ASSERT_EQ(mesh.normals.size(), 6u);
    EXPECT_EQ(mesh.normals[0], glm::dvec3(0, 0, 1)); // scaled to unit length
    EXPECT_EQ(mesh.normals[3], glm::dvec3(0, 1, 0));

    // Some corners without a normal: no normals at all, the file's vertices.
    testing::write_text(dir / "mixed.obj", "v 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\nvn 0 0 1\n"
                                           "f 1//1 2//1 3//1\nf 1 3 4\n");
    const TriangleMesh mixed = load_mesh(dir / "mixed.obj");
    EXPECT_EQ(mixed.positions.size(), 4u);
    EXPECT_TRUE(mixed.normals.empty());
    EXPECT_EQ(mixed.triangles, (std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(MeshObj, VertexColoursAndZeroNormals) {
    testing::TempDir dir;
    // A zero normal (as real files hold) is replaced by the face normal.
    testing::write_text(dir / "c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.5\n"
                                       "vn 0 0 0\nf 1//1 2//1 3//1\n");
    const TriangleMesh mesh = load_mesh(dir / "c.obj");
    ASSERT_EQ(mesh.colors.size(), 3u);
    EXPECT_EQ(mesh.colors[2], glm::vec3(0, 0, 0.5f));
    ASSERT_EQ(mesh.normals.size(), 3u);
    EXPECT_EQ(mesh.normals[1], glm::dvec3(0, 0, 1));
}

std::string ascii_facet(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    std::ostringstream s;
    s << "  facet normal 0 0 1\n    outer loop\n";
    for (const glm::dvec3& p : {a, b, c})
        s << "      vertex " << p.x << " " << p.y << " " << p.z << "\n";
    s << "    endloop\n  endfacet\n";
    return s.str();
}

TEST(MeshStl, AsciiMergesEqualPositions) {
    testing::TempDir dir;
    const auto& p = kPositions;
    // Two solids; the second repeats corners of the first (one as -0): 4 distinct positions.
    const std::string text = "solid first\n" + ascii_facet(p[0], p[1], p[2]) +
                             "endsolid first\nSOLID second\n" +
                             "FACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX -0 0 0\nVERTEX 2 3 0\n"
                             "VERTEX 0 3 0\nENDLOOP\nENDFACET\nENDSOLID second\n";
    testing::write_text(dir / "a.stl", text);
    const TriangleMesh mesh = load_mesh(dir / "a.stl");
    EXPECT_EQ(mesh.positions, (std::vector<glm::dvec3>{p[0], p[1], p[2], p[3]}));
    EXPECT_EQ(mesh.triangles, (std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}}));
}

Bytes binary_stl(const std::string& header_text, const std::vector<glm::uvec3>& triangles) {
    Bytes bytes(80, ' ');
    std::copy(header_text.begin(), header_text.end(), bytes.begin());
    put(bytes, std::uint32_t(triangles.size()), io::Endian::Little);
    for (const glm::uvec3& t : triangles) {
        for (int k = 0; k < 3; ++k) // facet normal, not kept
            put(bytes, 0.0f, io::Endian::Little);
        for (int c = 0; c < 3; ++c)
            for (int a = 0; a < 3; ++a)
                put(bytes, float(kPositions[t[c]][a]), io::Endian::Little);
        put(bytes, std::uint16_t(0), io::Endian::Little);
    }
    return bytes;
}

TEST(MeshStl, BinaryEvenWhenTheHeaderSaysSolid) {
    testing::TempDir dir;
    for (const std::string start : {"solid looks like ascii", "binary STL"}) {
        SCOPED_TRACE(start);
        testing::write_bytes(dir / "b.stl", binary_stl(start, kTriangles));
        const TriangleMesh mesh = load_mesh(dir / "b.stl");
        EXPECT_EQ(mesh.positions, kPositions);
        EXPECT_EQ(mesh.triangles, kTriangles);
        EXPECT_TRUE(mesh.normals.empty());
    }
}

TEST(MeshOff, OffCoffAndNoff) {
    testing::TempDir dir;
    // Comments, blank lines, counts after a comment, a quad, a face colour (not kept).
    testing::write_text(dir / "plain.off", "# made by hand\nOFF\n\n# counts\n5 2 0\n0 0 0\n"
                                           "2 0 0\n2 3 0 # a comment\n0 3 0\n1 0 4\n"
                                           "4 0 1 2 3 255 0 0\n3 0 1 4\n");
    const TriangleMesh plain = load_mesh(dir / "plain.off");
    EXPECT_EQ(plain.positions, kPositions);
    EXPECT_EQ(plain.triangles, kTriangles);
    EXPECT_TRUE(plain.colors.empty());

    // COFF with integer colours (/ 255, alpha not kept) and with real ones; counts on the
    // keyword line.
    testing::write_text(dir / "ints.off", "COFF 3 1 0\n0 0 0 255 0 51 255\n1 0 0 0 255 0 255\n"
                                          "0 1 0 0 0 255 255\n3 0 1 2\n");
    const TriangleMesh ints = load_mesh(dir / "ints.off");
    ASSERT_EQ(ints.colors.size(), 3u);
    EXPECT_EQ(ints.colors[0], glm::vec3(1.0f, 0.0f, 0.2f));
    testing::write_text(dir / "reals.off", "COFF\n3 1 0\n0 0 0 0.5 0 0\n1 0 0 0 0.25 0\n"
                                           "0 1 0 0 0 1.0\n3 0 1 2\n");
    const TriangleMesh reals = load_mesh(dir / "reals.off");
    ASSERT_EQ(reals.colors.size(), 3u);
    EXPECT_EQ(reals.colors[0], glm::vec3(0.5f, 0.0f, 0.0f));
    EXPECT_EQ(reals.colors[2], glm::vec3(0.0f, 0.0f, 1.0f));

    // NOFF: normals after the position, scaled to unit length; CNOFF: both.
    testing::write_text(dir / "n.off", "NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0 1\n0 1 0 3 0 0\n"
                                       "3 0 1 2\n");
    const TriangleMesh normals = load_mesh(dir / "n.off");
    ASSERT_EQ(normals.normals.size(), 3u);
    EXPECT_EQ(normals.normals[0], glm::dvec3(0, 0, 1));
    EXPECT_EQ(normals.normals[2], glm::dvec3(1, 0, 0));
    testing::write_text(dir / "cn.off", "CNOFF\n1 0 0\n1 2 3 0 1 0 0.5 0.5 0.5 1\n");
    const TriangleMesh both = load_mesh(dir / "cn.off");
    EXPECT_EQ(both.positions[0], glm::dvec3(1, 2, 3));
    EXPECT_EQ(both.normals[0], glm::dvec3(0, 1, 0));
    EXPECT_EQ(both.colors[0], glm::vec3(0.5f));
}

TEST(MeshLoad, DispatchByExtensionWithoutCase) {
    testing::TempDir dir;
    testing::write_text(dir / "upper.OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_EQ(load_mesh(dir / "upper.OFF").triangles.size(), 1u);
    testing::write_text(dir / "upper.Ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                           "property float x\nproperty float y\n"
                                           "property float z\nend_header\n1 2 3\n");
    EXPECT_EQ(load_mesh(dir / "upper.Ply").positions[0], glm::dvec3(1, 2, 3));
    testing::write_text(dir / "mesh.gltf", "{}");
    EXPECT_TRUE(throws_input_error([&] { load_mesh(dir / "mesh.gltf"); },
                                   "mesh.gltf: unknown mesh format '.gltf': expected .ply, "
                                   ".obj, .stl or .off"));
    EXPECT_TRUE(
        throws_input_error([&] { load_mesh(dir / "absent.stl"); }, "absent.stl: no such file"));
}

TEST(MeshLoad, ReportsProgressUpToOne) {
    testing::TempDir dir;
    // 70000 vertices: more than one report of 65536 items.
    std::string text = "OFF\n70000 0 0\n";
    for (int i = 0; i < 70000; ++i)
        text += std::to_string(i) + " 0 0\n";
    testing::write_text(dir / "many.off", text);
    std::vector<double> fractions;
    const TriangleMesh mesh =
        load_mesh(dir / "many.off", [&](double f) { fractions.push_back(f); });
    EXPECT_EQ(mesh.positions.size(), 70000u);
    ASSERT_EQ(fractions.size(), 2u);
    EXPECT_NEAR(fractions[0], 65536.0 / 70000.0, 1e-12);
    EXPECT_EQ(fractions[1], 1.0);
}

} // namespace
} // namespace volfuse
