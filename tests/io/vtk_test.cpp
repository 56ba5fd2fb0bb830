// Legacy VTK STRUCTURED_POINTS reader: the real heart.vtk of mayavi2, the small files VTK itself
// wrote (tests/io/samples/make_vtk_samples.py), and hand-made broken files that must give an
// InputError naming what was expected (never a crash or a read past the buffer).
#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <string>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io/raw_data.hpp"
#include "io/vtk_legacy.hpp"
#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse {
namespace {

using testing::vtk_sample;

std::vector<std::uint8_t> bytes_of(const std::string& s) {
    return {s.begin(), s.end()};
}

Volume parse(const std::string& text) {
    return io::read_vtk_legacy_bytes(bytes_of(text), "test.vtk", {});
}

using testing::throws_input_error;

// v(i, j, k) = i + 10 j + 100 k - 150 on 5 x 4 x 3 voxels, origin (10, 20, 30), spacing
// (0.5, 2, 3): the content of every sample make_vtk_samples.py writes.
void expect_sample_grid(const Volume& v) {
    testing::expect_vtk_sample_values(v);
    testing::expect_vtk_sample_geometry(v);
}

TEST(VtkLegacy, HeartMatchesVtk) {
    const auto path = testing::data_path("mayavi/heart.vtk");
    VOLFUSE_REQUIRE_DATA(path);
    std::vector<double> fractions;
    const Volume v = io::read_vtk_legacy(path, [&](double f) { fractions.push_back(f); });
    testing::expect_vtk_heart(v, path, fractions);
}

TEST(VtkLegacy, LoadVolumeDispatchesVtk) {
    const auto path = testing::data_path("mayavi/heart.vtk");
    VOLFUSE_REQUIRE_DATA(path);
    EXPECT_EQ(load_volume(path).dims, glm::ivec3(32, 32, 12));
}

TEST(VtkLegacy, VtkWrittenBinaryAndAscii) {
    // Written by VTK 9.1's vtkStructuredPointsWriter (file version 5.1).
    const Volume s = io::read_vtk_legacy(vtk_sample("small_short_binary.vtk"), {});
    expect_sample_grid(s);
    EXPECT_EQ(s.source_type, VoxelType::I16);
    const Volume f = io::read_vtk_legacy(vtk_sample("small_float_binary.vtk"), {});
    expect_sample_grid(f);
    EXPECT_EQ(f.source_type, VoxelType::F32);
    const Volume d = io::read_vtk_legacy(vtk_sample("small_double_ascii.vtk"), {});
    expect_sample_grid(d);
    EXPECT_EQ(d.source_type, VoxelType::F64);
}

std::string binary_file(const std::string& type, const std::string& data,
                        const std::string& dims = "2 1 1") {
    return "# vtk DataFile Version 3.0\nmade by hand\nBINARY\nDATASET STRUCTURED_POINTS\n"
           "DIMENSIONS " +
           dims + "\nPOINT_DATA " + std::to_string(dims == "2 1 1" ? 2 : 1) + "\nSCALARS s " +
           type + " 1\nLOOKUP_TABLE default\n" + data;
}

TEST(VtkLegacy, BinaryIsBigEndianForEveryType) {
    using namespace std::string_literals;
    EXPECT_EQ(parse(binary_file("unsigned_char", "\x01\xFF"s)).values.to_floats(),
              (std::vector<float>{1, 255}));
    EXPECT_EQ(parse(binary_file("char", "\x01\xFF"s)).values.to_floats(), (std::vector<float>{1, -1}));
    EXPECT_EQ(parse(binary_file("unsigned_short", "\x01\x02\xFF\xFF"s)).values.to_floats(),
              (std::vector<float>{258, 65535}));
    EXPECT_EQ(parse(binary_file("short", "\x01\x02\xFF\xFE"s)).values.to_floats(),
              (std::vector<float>{258, -2}));
    EXPECT_EQ(parse(binary_file("unsigned_int", "\x00\x01\x00\x00\xFF\xFF\xFF\xFF"s)).values.to_floats(),
              (std::vector<float>{65536, 4294967295.0f}));
    EXPECT_EQ(parse(binary_file("int", "\x00\x00\x01\x00\xFF\xFF\xFF\xFD"s)).values.to_floats(),
              (std::vector<float>{256, -3}));
    // 1.5f = 0x3FC00000, -2.0 = 0xC000000000000000
    EXPECT_EQ(parse(binary_file("float", "\x3F\xC0\x00\x00\x3F\x80\x00\x00"s)).values.to_floats(),
              (std::vector<float>{1.5f, 1.0f}));
    const Volume d = parse(binary_file("double", "\xC0\x00\x00\x00\x00\x00\x00\x00"s
                                                 "\x40\x00\x00\x00\x00\x00\x00\x00"s));
    EXPECT_EQ(d.values.to_floats(), (std::vector<float>{-2.0f, 2.0f}));
    EXPECT_EQ(d.source_type, VoxelType::F64);
}

TEST(VtkLegacy, AsciiVariantsVtkAccepts) {
    // Lower-case keywords, CRLF line ends, ASPECT_RATIO, keywords in another order, no
    // LOOKUP_TABLE line, values wrapped anyhow.
    const Volume v =
        parse("# vtk DataFile Version 2.0\r\ntitle\r\nascii\r\ndataset structured_points\r\n"
              "origin 1 2 3\r\naspect_ratio 2 2 2\r\ndimensions 2 2 1\r\n"
              "point_data 4\r\nscalars v int\r\n-1 2\r\n3\r\n   4e0\r\n");
    EXPECT_EQ(v.dims, glm::ivec3(2, 2, 1));
    EXPECT_EQ(v.values.to_floats(), (std::vector<float>{-1, 2, 3, 4}));
    EXPECT_EQ(v.spacing(), glm::dvec3(2.0));
    EXPECT_EQ(glm::dvec3(v.world_from_index[3]), glm::dvec3(1, 2, 3));
    EXPECT_EQ(v.source_type, VoxelType::I32);
}

const std::string kAsciiHead = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n";

TEST(VtkLegacy, MalformedHeadersNameWhatWasExpected) {
    EXPECT_TRUE(
        throws_input_error([] { parse("hello\n"); }, "test.vtk:1: expected '# vtk DataFile"));
    EXPECT_TRUE(throws_input_error([] { parse("# vtk DataFile Version 3.0\nt\nTEXT\n"); },
                                   "expected ASCII or BINARY"));
    EXPECT_TRUE(throws_input_error(
        [] { parse("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"); },
        "test.vtk:4: expected DATASET STRUCTURED_POINTS"));
    EXPECT_TRUE(
        throws_input_error([] { parse(kAsciiHead + "DIMENSIONS 2 x 1\n"); },
                           "test.vtk:5: expected three positive integers after DIMENSIONS"));
    EXPECT_TRUE(throws_input_error([] { parse(kAsciiHead + "DIMENSIONS 2 0 1\n"); },
                                   "DIMENSIONS: expected positive integers"));
    EXPECT_TRUE(throws_input_error([] { parse(kAsciiHead + "SPACING 1 0 1\n"); },
                                   "SPACING: expected nonzero"));
    EXPECT_TRUE(throws_input_error([] { parse(kAsciiHead + "POINT_DATA 4\n"); },
                                   "POINT_DATA before DIMENSIONS"));
    EXPECT_TRUE(throws_input_error(
        [] { parse(kAsciiHead + "DIMENSIONS 2 2 1\nPOINT_DATA 5\nSCALARS s float\n1 2 3 4 5\n"); },
        "POINT_DATA 5 does not match DIMENSIONS 2 x 2 x 1 = 4"));
    EXPECT_TRUE(throws_input_error(
        [] { parse(kAsciiHead + "DIMENSIONS 1 1 1\nPOINT_DATA 1\nVECTORS v float\n1 2 3\n"); },
        "expected SCALARS after POINT_DATA"));
    EXPECT_TRUE(throws_input_error(
        [] { parse(kAsciiHead + "DIMENSIONS 1 1 1\nPOINT_DATA 1\nSCALARS s float 3\n1 2 3\n"); },
        "volfuse reads one-component scalars"));
    EXPECT_TRUE(throws_input_error(
        [] { parse(kAsciiHead + "DIMENSIONS 1 1 1\nPOINT_DATA 1\nSCALARS s bit\n1\n"); },
        "expected unsigned_char, char"));
    EXPECT_TRUE(throws_input_error([] { parse(kAsciiHead + "DIMENSIONS 1 1 1\nCELL_DATA 1\n"); },
                                   "CELL_DATA"));
}

TEST(VtkLegacy, HugeDimensionsAreRefusedBeforeAllocating) {
    EXPECT_TRUE(throws_input_error(
        [] {
            parse(kAsciiHead +
                  "DIMENSIONS 100000 100000 100000\nPOINT_DATA 1\nSCALARS s float\n1\n");
        },
        "test.vtk: DIMENSIONS"));
}

TEST(VtkLegacy, TruncatedDataSaysHowMuchWasExpected) {
    EXPECT_TRUE(throws_input_error(
        [] {
            parse(kAsciiHead +
                  "DIMENSIONS 2 2 1\nPOINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3\n");
        },
        "file ends after 3 of the 4 values"));
    EXPECT_TRUE(throws_input_error(
        [] { parse(kAsciiHead + "DIMENSIONS 2 1 1\nPOINT_DATA 2\nSCALARS s float\n1 two\n"); },
        "test.vtk:8: value 1: expected a number, found 'two'"));
    EXPECT_TRUE(throws_input_error([] { parse(binary_file("short", "\x01\x02\x03")); },
                                   "binary data after line 8"));
}

TEST(VtkLegacy, EveryTruncationOfARealFileIsAnInputError) {
    const std::vector<std::uint8_t> whole = io::read_file(vtk_sample("small_short_binary.vtk"));
    ASSERT_EQ(whole.back(), '\n'); // VTK ends the file with a newline after the data
    for (std::size_t n = 0; n + 1 < whole.size(); ++n) {
        const std::span<const std::uint8_t> prefix(whole.data(), n);
        EXPECT_THROW(io::read_vtk_legacy_bytes(prefix, "cut.vtk", {}), InputError) << n << " bytes";
    }
    EXPECT_NO_THROW(io::read_vtk_legacy_bytes(whole, "whole.vtk", {}));
}

TEST(VtkLegacy, GarbageIsAnInputError) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<std::uint8_t> junk(std::size_t(random() % 4096));
        for (auto& b : junk)
            b = std::uint8_t(random());
        EXPECT_THROW(io::read_vtk_legacy_bytes(junk, "junk.vtk", {}), InputError);
    }
    // A valid header followed by junk where the ASCII values should be.
    std::string text = kAsciiHead + "DIMENSIONS 4 4 4\nPOINT_DATA 64\nSCALARS s float\n";
    for (int i = 0; i < 200; ++i)
        text += char(random() % 256);
    EXPECT_THROW(parse(text), InputError);
}

} // namespace
} // namespace volfuse
