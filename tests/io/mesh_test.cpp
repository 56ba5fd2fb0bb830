// load_mesh() on real files (scripts/fetch-data): CGAL's demo meshes (the Stanford bunny as OFF,
// PLY and STL samples) and assimp's test models (binary and ascii STL, OBJ with normals, PLY).
// Counts come from the files' own headers (PLY, OFF, binary STL) or, where the format has no
// header, from counting the file's lines and distinct values independently of the reader.
#include <gtest/gtest.h>

#include <volfuse/error.hpp>
#include <volfuse/mesh.hpp>

#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse {
namespace {

using testing::data_path;
using testing::throws_input_error;

// Every index in range and the optional arrays the size of positions.
void expect_contract(const TriangleMesh& mesh) {
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            ASSERT_LT(t[k], mesh.positions.size());
    if (!mesh.normals.empty()) {
        ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
        for (const glm::dvec3& n : mesh.normals)
            ASSERT_NEAR(glm::length(n), 1.0, 1e-9);
    }
    if (!mesh.colors.empty()) {
        ASSERT_EQ(mesh.colors.size(), mesh.positions.size());
    }
}

// `t` rotated (keeping its winding) so that its smallest index comes first.
glm::uvec3 smallest_first(const glm::uvec3& t) {
    if (t.y < t.x && t.y < t.z)
        return {t.y, t.z, t.x};
    if (t.z < t.x && t.z < t.y)
        return {t.z, t.x, t.y};
    return t;
}

TEST(MeshRealFiles, StanfordBunnyOff) {
    const auto path = data_path("cgal/data/meshes/bunny00.off");
    VOLFUSE_REQUIRE_DATA(path);
    const TriangleMesh mesh = load_mesh(path);
    // The header line "37706 75408 0"; every face is a triangle.
    EXPECT_EQ(mesh.positions.size(), 37706u);
    EXPECT_EQ(mesh.triangles.size(), 75408u);
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.colors.empty());
    expect_contract(mesh);
    // The first vertex line.
    EXPECT_EQ(mesh.positions[0], glm::dvec3(-0.167662, -0.411917, -0.0732205));
}

TEST(MeshRealFiles, CgalPlyFiles) {
    const auto b9 = data_path("cgal/data/meshes/b9.ply");
    const auto sphere = data_path("cgal/data/meshes/sphere.ply");
    const auto tetra = data_path("cgal/data/meshes/colored_tetra.ply");
    VOLFUSE_REQUIRE_DATA(b9);
    VOLFUSE_REQUIRE_DATA(sphere);
    VOLFUSE_REQUIRE_DATA(tetra);

    // "element vertex 22300", "element face 0": a point set.
    const TriangleMesh points = load_mesh(b9);
    EXPECT_EQ(points.positions.size(), 22300u);
    EXPECT_TRUE(points.triangles.empty());
    EXPECT_EQ(points.positions[0], glm::dvec3(45.375, 52.1094, -10.6268));

    // "element vertex 162", "element face 320", double x y z.
    const TriangleMesh ball = load_mesh(sphere);
    EXPECT_EQ(ball.positions.size(), 162u);
    EXPECT_EQ(ball.triangles.size(), 320u);
    expect_contract(ball);
    for (const glm::dvec3& p : ball.positions) // an icosphere of radius 0.5
        EXPECT_NEAR(glm::length(p), 0.5, 1e-3);

    // Normals, uchar colours, an int property to skip, a face element with colours and a
    // label, and an edge element after it.
    const TriangleMesh colored = load_mesh(tetra);
    EXPECT_EQ(colored.positions.size(), 4u);
    EXPECT_EQ(colored.triangles.size(), 4u);
    expect_contract(colored);
    ASSERT_EQ(colored.colors.size(), 4u);
    EXPECT_EQ(colored.colors[0], glm::vec3(1, 1, 0));              // 255 255 0
    EXPECT_EQ(colored.colors[1], glm::vec3(0, 1, 1));              // 0 255 255
    EXPECT_NEAR(colored.normals[0].x, -1 / std::sqrt(3.0), 1e-12); // (-0.5, -0.5, -0.5)
    EXPECT_EQ(colored.positions[1], glm::dvec3(0, 0, 1));
}

TEST(MeshRealFiles, CgalSphereIsTheSameInPlyOffAndStl) {
    const auto ply = data_path("cgal/data/meshes/sphere.ply");
    const auto off = data_path("cgal/data/meshes/sphere.off");
    const auto stl = data_path("cgal/data/meshes/sphere.stl");
    VOLFUSE_REQUIRE_DATA(ply);
    VOLFUSE_REQUIRE_DATA(off);
    VOLFUSE_REQUIRE_DATA(stl);
    const TriangleMesh a = load_mesh(ply), b = load_mesh(off), c = load_mesh(stl);
    // The same triangles with the same winding; the PLY file starts some at another corner.
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t t = 0; t < a.triangles.size(); ++t)
        EXPECT_EQ(smallest_first(a.triangles[t]), smallest_first(b.triangles[t])) << t;
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (std::size_t i = 0; i < a.positions.size(); ++i) // OFF has fewer digits than PLY
        EXPECT_NEAR(glm::distance(a.positions[i], b.positions[i]), 0.0, 1e-5) << i;
    // Binary STL: 320 triangles at byte 80 (16084 = 84 + 50 x 320); merging equal float
    // positions gives back the 162 vertices.
    EXPECT_EQ(c.triangles.size(), 320u);
    EXPECT_EQ(c.positions.size(), 162u);
    expect_contract(c);
    // Each STL triangle has the same corners as some PLY triangle (float32 precision).
    for (std::size_t t = 0; t < 3; ++t) {
        const glm::dvec3 corner = c.positions[c.triangles[t][0]];
        bool found = false;
        for (const glm::dvec3& p : a.positions)
            found = found || glm::distance(p, corner) < 1e-6;
        EXPECT_TRUE(found) << "STL corner of triangle " << t;
    }
}

TEST(MeshRealFiles, CgalPigStl) {
    const auto path = data_path("cgal/data/meshes/pig.stl");
    VOLFUSE_REQUIRE_DATA(path);
    // Binary (the header is all spaces, no "solid"): 16848 triangles at byte 80, and
    // 842484 = 84 + 50 x 16848. 8642 distinct float positions, counted independently.
    const TriangleMesh mesh = load_mesh(path);
    EXPECT_EQ(mesh.triangles.size(), 16848u);
    EXPECT_EQ(mesh.positions.size(), 8642u);
    expect_contract(mesh);
}

TEST(MeshRealFiles, AssimpSpiderInStlAsciiStlBinaryAndObj) {
    const auto binary = data_path("assimp/STL/Spider_binary.stl");
    const auto ascii = data_path("assimp/STL/Spider_ascii.stl");
    const auto obj = data_path("assimp/OBJ/spider.obj");
    VOLFUSE_REQUIRE_DATA(binary);
    VOLFUSE_REQUIRE_DATA(ascii);
    VOLFUSE_REQUIRE_DATA(obj);
    // 1368 triangles at byte 80 of the binary file (68484 = 84 + 50 x 1368), 4104 vertex
    // lines in the ascii one; 722 distinct positions in each, counted independently.
    const TriangleMesh b = load_mesh(binary), a = load_mesh(ascii);
    EXPECT_EQ(b.triangles.size(), 1368u);
    EXPECT_EQ(b.positions.size(), 722u);
    EXPECT_EQ(a.triangles.size(), 1368u);
    EXPECT_EQ(a.positions.size(), 722u);
    expect_contract(a);
    expect_contract(b);
    // The ascii file prints the binary file's floats with 6 significant digits.
    const glm::dvec3 pa = a.positions[a.triangles[100].y], pb = b.positions[b.triangles[100].y];
    EXPECT_NEAR(glm::distance(pa, pb), 0.0, 1e-3 * glm::length(pb));

    // The OBJ: 1368 "f v/vt/vn" lines of 3 corners; 918 distinct (v, vn) pairs, each a vertex
    // with its normal (one vn is "0 0 0": filled from the faces).
    const TriangleMesh o = load_mesh(obj);
    EXPECT_EQ(o.triangles.size(), 1368u);
    EXPECT_EQ(o.positions.size(), 918u);
    EXPECT_EQ(o.normals.size(), 918u);
    expect_contract(o);
}

TEST(MeshRealFiles, AssimpPlyFiles) {
    const auto cube = data_path("assimp/PLY/cube.ply");
    const auto cube_binary = data_path("assimp/PLY/cube_binary.ply");
    const auto float_color = data_path("assimp/PLY/float-color.ply");
    VOLFUSE_REQUIRE_DATA(cube);
    VOLFUSE_REQUIRE_DATA(cube_binary);
    VOLFUSE_REQUIRE_DATA(float_color);
    // Six quads ("property list uint8 int32 vertex_index", float32 names): 12 triangles.
    const TriangleMesh quads = load_mesh(cube);
    EXPECT_EQ(quads.positions.size(), 8u);
    ASSERT_EQ(quads.triangles.size(), 12u);
    EXPECT_EQ(quads.triangles[0], glm::uvec3(0, 1, 2)); // "4 0 1 2 3" fanned
    EXPECT_EQ(quads.triangles[1], glm::uvec3(0, 2, 3));
    // binary_little_endian: 8 vertices, 12 faces.
    const TriangleMesh binary = load_mesh(cube_binary);
    EXPECT_EQ(binary.positions.size(), 8u);
    EXPECT_EQ(binary.triangles.size(), 12u);
    expect_contract(binary);
    // Float colours "0 0 1" taken as they are.
    const TriangleMesh colored = load_mesh(float_color);
    ASSERT_EQ(colored.colors.size(), 3u);
    EXPECT_EQ(colored.colors[2], glm::vec3(0, 0, 1));
    EXPECT_EQ(colored.positions[2], glm::dvec3(200, 200, 0));
}

TEST(MeshRealFiles, DamagedAssimpPlyFilesAreRefused) {
    const auto pond = data_path("assimp/PLY/pond.0.ply");
    const auto wuson = data_path("assimp/PLY/Wuson.ply");
    const auto issue623 = data_path("assimp/PLY/issue623.ply");
    VOLFUSE_REQUIRE_DATA(pond);
    VOLFUSE_REQUIRE_DATA(wuson);
    VOLFUSE_REQUIRE_DATA(issue623);
    // pond.0.ply's header declares 70051 vertices of 31 bytes, but its binary body lost 69
    // bytes (every CR LF pair became LF; vertex 626 on is misaligned): refused before reading.
    EXPECT_TRUE(throws_input_error([&] { load_mesh(pond); },
                                   "pond.0.ply:3: 70051 vertex items need at least 31 bytes each, "
                                   "but only 2171512 bytes are left"));
    // Wuson.ply's third header line lacks the "comment" keyword.
    EXPECT_TRUE(throws_input_error([&] { load_mesh(wuson); }, "Wuson.ply:3: header line"));
    // issue623.ply declares a vertex_indices list in the vertex element but writes none.
    EXPECT_TRUE(throws_input_error([&] { load_mesh(issue623); },
                                   "issue623.ply:13: expected more values on this line"));
}

} // namespace
} // namespace volfuse
