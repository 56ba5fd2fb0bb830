// Tests of the NRRD reader: ITK's detached samples (2-D slices with and without a rotation),
// and synthetic files for each encoding, skip rule, named space and error.
#include <chrono>
#include <gtest/gtest.h>

#include <volfuse/error.hpp>

#include "io/nrrd.hpp"
#include "io/readers.hpp"
#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;
using testing::data_path;

using testing::input_error;

double sum(const Volume& v) {
    double s = 0.0;
    for (float x : v.values.to_floats())
        s += x;
    return s;
}

TEST(NrrdReal, DetachedSlice) {
    const auto path = data_path("itk/BrainProtonDensitySliceBorder20.nhdr");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nrrd(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(221, 257, 1));
    EXPECT_EQ(v.source_type, VoxelType::U8);
    EXPECT_EQ(v.source, path.string());
    // `space dimension: 2`, directions (1,0) (0,1), origin (0,0): no named space, no flip.
    EXPECT_EQ(v.world_from_index, glm::dmat4(1.0));
    // Values from the .raw bytes (221 x 257 uint8, i fastest).
    EXPECT_EQ(v.at(110, 128, 0), 203.0f);
    EXPECT_EQ(v.at(60, 70, 0), 187.0f);
    EXPECT_EQ(v.at(0, 0, 0), 1.0f);
    EXPECT_EQ(v.min_value, 1.0f);
    EXPECT_EQ(v.max_value, 249.0f);
    EXPECT_EQ(sum(v), 4861905.0);
}

TEST(NrrdReal, RotatedDetachedSlice) {
    const auto path = data_path("itk/BrainProtonDensitySliceShifted13x17yDirectionPlus30.nhdr");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nrrd(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(221, 257, 1));
    // space directions: (0.866025,0.5) (-0.5,0.866025); the third axis completes them.
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0.866025, 0.5, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(-0.5, 0.866025, 0, 0));
    EXPECT_NEAR(v.world_from_index[2].z, 1.0, 1e-12);
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(0, 0, 0, 1));
    EXPECT_EQ(v.at(110, 128, 0), 179.0f);
    EXPECT_EQ(v.at(60, 70, 0), 10.0f);
}

// 3 x 2 x 2 int16 values n * 100 - 500 in `order`.
Bytes int16_block(Endian order) {
    Bytes b;
    for (int n = 0; n < 12; ++n)
        testing::put(b, std::int16_t(n * 100 - 500), order);
    return b;
}

void expect_int16_block(const Volume& v) {
    EXPECT_EQ(v.dims, glm::ivec3(3, 2, 2));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    EXPECT_EQ(v.at(0, 0, 0), -500.0f);
    EXPECT_EQ(v.at(2, 0, 0), -300.0f);
    EXPECT_EQ(v.at(0, 1, 0), -200.0f);
    EXPECT_EQ(v.at(2, 1, 1), 600.0f);
    EXPECT_EQ(v.min_value, -500.0f);
    EXPECT_EQ(v.max_value, 600.0f);
}

const char* kLpsHeader = "NRRD0004\n"
                         "# a comment\n"
                         "type: short\n"
                         "dimension: 3\n"
                         "space: left-posterior-superior\n"
                         "sizes: 3 2 2\n"
                         "space directions: (0,2,0) (-1.5,0,0) (0,0,3)\n"
                         "kinds: domain domain domain\n"
                         "endian: big\n"
                         "space origin: (10,20,30)\n"
                         "Segment0_Name:=ignored key/value\n";

TEST(NrrdSynthetic, AttachedGzipInLps) {
    testing::TempDir dir;
    const Bytes file =
        testing::concat(testing::to_bytes(std::string(kLpsHeader) + "encoding: gzip\n\n"),
                        testing::gzip_bytes(int16_block(Endian::Big)));
    testing::write_bytes(dir / "a.nrrd", file);
    const Volume v = read_nrrd(dir / "a.nrrd", {});
    expect_int16_block(v);
    // LPS -> RAS negates x and y of every axis and of the origin (DESIGN.md §1).
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0, -2, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(1.5, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[2], glm::dvec4(0, 0, 3, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(-10, -20, 30, 1));
}

TEST(NrrdSynthetic, DetachedRawWithRelativeDataFileAndSkips) {
    testing::TempDir dir;
    std::filesystem::create_directories(dir / "sub");
    // Two text lines and 5 bytes precede the voxels in the data file.
    testing::write_bytes(dir / "sub/v.raw",
                         testing::concat(testing::to_bytes("junk line\nsecond\nABCDE"),
                                         int16_block(Endian::Little)));
    testing::write_text(dir / "v.nhdr", "NRRD0005\n"
                                        "type: int16\n"
                                        "dimension: 3\n"
                                        "sizes: 3 2 2\n"
                                        "spacings: 0.5 0.25 2\n"
                                        "endian: little\n"
                                        "encoding: raw\n"
                                        "line skip: 2\n"
                                        "byte skip: 5\n"
                                        "data file: sub/v.raw\n");
    const Volume v = read_nrrd(dir / "v.nhdr", {});
    expect_int16_block(v);
    EXPECT_EQ(v.spacing(), glm::dvec3(0.5, 0.25, 2));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(0, 0, 0, 1));
}

TEST(NrrdSynthetic, ByteSkipMinusOneReadsTheLastBytes) {
    testing::TempDir dir;
    testing::write_bytes(dir / "t.raw", testing::concat(Bytes(37, 0xee), int16_block(Endian::Big)));
    testing::write_text(dir / "t.nhdr", "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\n"
                                        "endian: big\nencoding: raw\nbyte skip: -1\n"
                                        "data file: t.raw\n");
    expect_int16_block(read_nrrd(dir / "t.nhdr", {}));
}

TEST(NrrdSynthetic, AsciiEncodingAndFourthAxisTakesTheFirstVolume) {
    testing::TempDir dir;
    std::string text = "NRRD0004\ntype: float\ndimension: 4\nsizes: 2 2 1 2\n"
                       "kinds: domain domain domain list\nencoding: ascii\n\n";
    text += "1.5 -2\n3e2, 4\n  99 99 99 99\n";
    testing::write_text(dir / "a.nrrd", text);
    const Volume v = read_nrrd(dir / "a.nrrd", {});
    EXPECT_EQ(v.dims, glm::ivec3(2, 2, 1));
    EXPECT_EQ(v.values.to_floats(), (std::vector<float>{1.5f, -2.0f, 300.0f, 4.0f}));
}

TEST(NrrdSynthetic, CrlfHeaderAndNamedSpaces) {
    testing::TempDir dir;
    const std::string header = "NRRD0004\r\ntype: uchar\r\ndimension: 3\r\nsizes: 1 1 1\r\n"
                               "space: RAS\r\nspace directions: (1,0,0) (0,1,0) (0,0,1)\r\n"
                               "space origin: (1,2,3)\r\nencoding: raw\r\n\r\n";
    testing::write_bytes(dir / "r.nrrd", testing::concat(testing::to_bytes(header), {42}));
    const Volume v = read_nrrd(dir / "r.nrrd", {});
    EXPECT_EQ(v.at(0, 0, 0), 42.0f);
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(1, 2, 3, 1)); // RAS: as given

    auto las = parse_nrrd_header("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\n"
                                 "space: left-anterior-superior\nencoding: raw\n"
                                 "space directions: (1,0,0) (0,1,0) (0,0,1)\n"
                                 "space origin: (1,2,3)\n",
                                 "las.nhdr");
    EXPECT_EQ(las.world_from_index[3], glm::dvec4(-1, 2, 3, 1)); // LAS: x negated
    EXPECT_EQ(las.world_from_index[0], glm::dvec4(-1, 0, 0, 0));
}

// A valid header to damage one field at a time.
std::string header_with(const std::string& replace_from, const std::string& replace_to) {
    std::string h = "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\nendian: little\n"
                    "encoding: raw\nspace: LPS\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n";
    auto at = h.find(replace_from);
    if (at == std::string::npos)
        throw std::logic_error("header_with(): no " + replace_from);
    return h.replace(at, replace_from.size(), replace_to);
}

TEST(NrrdErrors, HeaderFieldsNameTheLine) {
    auto error = [](const std::string& header) {
        return input_error([&] { parse_nrrd_header(header, "h.nhdr"); });
    };
    EXPECT_NE(error(header_with("NRRD0004", "NRRD0009")).find("not a NRRD file"),
              std::string::npos);
    EXPECT_NE(error(header_with("endian: little\n", "")).find("missing field 'endian'"),
              std::string::npos);
    auto message = error(header_with("type: short", "type: long long"));
    EXPECT_NE(message.find("h.nhdr:2"), std::string::npos) << message;
    message = error(header_with("sizes: 3 2 2", "sizes: 3 2"));
    EXPECT_NE(message.find("h.nhdr:4: sizes: expected 3 integers, got 2"), std::string::npos)
        << message;
    message = error(header_with("encoding: raw", "encodng: raw"));
    EXPECT_NE(message.find("h.nhdr:6: unknown field 'encodng'"), std::string::npos) << message;
    message = error(header_with("encoding: raw", "encoding: raw\nencoding: gzip"));
    EXPECT_NE(message.find("given twice"), std::string::npos) << message;
    EXPECT_NE(error(header_with("encoding: raw", "encoding: bzip2")).find("bzip2"),
              std::string::npos);
    EXPECT_NE(error(header_with("(0,0,1)", "(0,0)")).find("3 components"), std::string::npos);
    EXPECT_NE(error(header_with("(0,1,0) (0,0,1)", "(0,1,0)")).find("one per axis"),
              std::string::npos);
    EXPECT_NE(error(header_with("(0,0,1)", "(0,2,0)")).find("singular"), std::string::npos);
    EXPECT_NE(error(header_with("space: LPS", "space: LPST")).find("not supported"),
              std::string::npos);
    EXPECT_NE(error(header_with("encoding: raw", "encoding: raw\ndata file: f%03d.raw 1 3 1"))
                  .find("several files"),
              std::string::npos);
    // Per-voxel vectors (a non-spatial first axis of size 3) are refused, not guessed at.
    EXPECT_NE(error("NRRD0004\ntype: float\ndimension: 4\nsizes: 3 4 4 4\nendian: little\n"
                    "encoding: raw\nspace: RAS\n"
                    "space directions: none (1,0,0) (0,1,0) (0,0,1)\n")
                  .find("not spatial"),
              std::string::npos);
}

TEST(NrrdErrors, DataProblemsNameTheDataFile) {
    testing::TempDir dir;
    const std::string header = header_with("encoding: raw", "encoding: raw\ndata file: d.raw");
    testing::write_text(dir / "h.nhdr", header);
    auto message = input_error([&] { read_nrrd(dir / "h.nhdr", {}); });
    EXPECT_NE(message.find("d.raw: no such data file"), std::string::npos) << message;
    testing::write_bytes(dir / "d.raw", Bytes(23, 0)); // 24 needed
    message = input_error([&] { read_nrrd(dir / "h.nhdr", {}); });
    EXPECT_NE(message.find("expected 24 bytes of voxel data (12 int16 voxels) from offset 0, but "
                           "the file is only 23 bytes"),
              std::string::npos)
        << message;
    // A gzip stream that stops early.
    const Bytes gz = testing::gzip_bytes(Bytes(20, 1));
    testing::write_bytes(dir / "g.nrrd",
                         testing::concat(testing::to_bytes(header_with("raw", "gzip") + "\n"), gz));
    message = input_error([&] { read_nrrd(dir / "g.nrrd", {}); });
    EXPECT_NE(message.find("ends after 20 bytes of the 24 bytes expected"), std::string::npos)
        << message;
    // Huge sizes: refused at once.
    const auto start = std::chrono::steady_clock::now();
    testing::write_text(dir / "huge.nrrd",
                        header_with("sizes: 3 2 2", "sizes: 100000 100000 100000") + "\n");
    message = input_error([&] { read_nrrd(dir / "huge.nrrd", {}); });
    EXPECT_NE(message.find("more than this machine's memory"), std::string::npos) << message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    // Binary garbage.
    Bytes garbage(5000);
    for (std::size_t i = 0; i < garbage.size(); ++i)
        garbage[i] = std::uint8_t(i * 131 + 17);
    testing::write_bytes(dir / "garbage.nrrd", garbage);
    EXPECT_NE(input_error([&] { read_nrrd(dir / "garbage.nrrd", {}); }).find("not a NRRD file"),
              std::string::npos);
}

} // namespace
} // namespace volfuse::io
