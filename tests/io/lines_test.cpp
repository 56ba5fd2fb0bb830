// load_lines() on real files (scripts/fetch-data): nibabel's TrackVis and MRtrix samples and
// dipy's fibre bundles, with counts and positions cross-checked against nibabel 5.0 itself
// (Debian's /usr/bin/python3 importing the nibabel of data/.pkg/python3-nibabel:
// nib.streamlines.load(f).streamlines); then synthetic files written here in every variant
// (both byte orders, voxel orders, recorded and missing vox_to_ras, scalars and properties,
// Float32 and Float64 tck) and damaged files, refused with messages naming the file.
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <random>

#include <volfuse/error.hpp>
#include <volfuse/lines.hpp>

#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse {
namespace {

using testing::Bytes;
using testing::data_path;
using testing::throws_input_error;
using Lines = std::vector<std::vector<glm::dvec3>>;

std::size_t point_count(const LineSet& set) {
    std::size_t n = 0;
    for (const auto& line : set.lines)
        n += line.size();
    return n;
}

// nibabel computes in float32: 1e-5 mm is far below its rounding of these magnitudes.
void expect_near(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-5) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// ---------------------------------------------------------------- real files

// nibabel's gen_standard.py: a 3D 'X' of 4 streamlines of 3 points in each of the 30 voxels a
// random mask marks, voxel size (1, 3, 2); the same tractogram as .trk (RAS and LPS voxel
// order) and .tck.
TEST(LinesRealFiles, NibabelStandard) {
    for (const char* name :
         {"nibabel/standard.trk", "nibabel/standard.LPS.trk", "nibabel/standard.tck"}) {
        SCOPED_TRACE(name);
        const auto path = data_path(name);
        VOLFUSE_REQUIRE_DATA(path);
        const LineSet set = load_lines(path);
        ASSERT_EQ(set.lines.size(), 120u);
        EXPECT_EQ(point_count(set), 360u);
        for (const auto& line : set.lines)
            ASSERT_EQ(line.size(), 3u);
        expect_near(set.lines.front().front(), {-0.5, -1.5, 1.0});
        expect_near(set.lines.front().back(), {0.5, 1.5, 3.0}); // nibabel: streamlines[0][-1]
        expect_near(set.lines.back().back(), {3.5, 13.5, 11.0});
    }
}

// simple.* hold 3 streamlines of 1, 2 and 5 points, (0, 1, 2) to (12, 13, 14); complex.trk adds
// 4 scalars per point and 5 properties per streamline, which are skipped.
TEST(LinesRealFiles, NibabelSimpleAndComplex) {
    for (const char* name :
         {"nibabel/simple.trk", "nibabel/complex.trk", "nibabel/complex_big_endian.trk",
          "nibabel/simple.tck", "nibabel/simple_big_endian.tck"}) {
        SCOPED_TRACE(name);
        const auto path = data_path(name);
        VOLFUSE_REQUIRE_DATA(path);
        const LineSet set = load_lines(path);
        ASSERT_EQ(set.lines.size(), 3u);
        EXPECT_EQ(set.lines[0].size(), 1u);
        EXPECT_EQ(set.lines[1].size(), 2u);
        EXPECT_EQ(set.lines[2].size(), 5u);
        expect_near(set.lines[0][0], {0, 1, 2});
        expect_near(set.lines[1][1], {3, 4, 5}); // nibabel: streamlines[1][1]
        expect_near(set.lines[2][4], {12, 13, 14});
    }
    for (const char* name : {"nibabel/empty.trk", "nibabel/empty.tck"}) {
        const auto path = data_path(name);
        VOLFUSE_REQUIRE_DATA(path);
        EXPECT_TRUE(load_lines(path).lines.empty()) << name;
    }
}

// matlab_nan.tck: negative NaN and -Inf markers and a wrong count (615000) in the header;
// multiline_header_field.tck: a key repeated and a value continued on lines without ':'.
TEST(LinesRealFiles, NibabelTckEdgeCases) {
    const auto matlab = data_path("nibabel/matlab_nan.tck");
    VOLFUSE_REQUIRE_DATA(matlab);
    const LineSet a = load_lines(matlab);
    ASSERT_EQ(a.lines.size(), 1u);
    EXPECT_EQ(a.lines[0].size(), 108u);
    expect_near(a.lines[0].front(), {-0.130132, -0.452251, 7.4381108});
    expect_near(a.lines[0].back(), {-0.9685187, -19.0761337, 14.5565615});

    const LineSet b = load_lines(data_path("nibabel/multiline_header_field.tck"));
    ASSERT_EQ(b.lines.size(), 1u);
    EXPECT_EQ(b.lines[0].size(), 253u);

    // nibabel refuses these too ("Missing END in the header", "Invalid magic number").
    for (const char* name : {"nibabel/no_header_end.tck", "nibabel/no_header_end_eof.tck"})
        EXPECT_TRUE(throws_input_error([&] { load_lines(data_path(name)); }, "no END line"));
    const auto no_magic = data_path("nibabel/no_magic_number.tck");
    EXPECT_TRUE(throws_input_error([&] { load_lines(no_magic); },
                                   no_magic.string() + ":1: expected 'mrtrix tracks'"));
}

// dipy's minimal_bundles.zip (unzipped by fetch-data): 5 subjects x 3 bundles, each 50
// streamlines of 20 points; first points from nibabel.
TEST(LinesRealFiles, DipyBundles) {
    struct Bundle {
        const char* name;
        glm::dvec3 first, last;
    };
    const Bundle bundles[] = {
        {"dipy_bundles/sub_1/AF_L.trk",
         {-41.4389725, -14.8710327, -40.8160057},
         {-50.7211838, 6.1007919, 15.9009476}},
        {"dipy_bundles/sub_1/CC_ForcepsMajor.trk",
         {16.7989197, -56.5619392, -51.2025948},
         {12.0182266, -66.9766693, -17.1554337}},
        {"dipy_bundles/sub_1/CST_R.trk",
         {8.4195023, 14.8599472, -81.1866608},
         {7.0663986, 16.4501953, -81.3565826}},
        {"dipy_bundles/sub_5/CST_R.trk",
         {35.4468689, 9.754425, 66.8749313},
         {34.4083176, 13.0110016, 68.3289719}},
    };
    for (const Bundle& bundle : bundles) {
        SCOPED_TRACE(bundle.name);
        const auto path = data_path(bundle.name);
        VOLFUSE_REQUIRE_DATA(path);
        const LineSet set = load_lines(path);
        ASSERT_EQ(set.lines.size(), 50u);
        EXPECT_EQ(point_count(set), 1000u);
        expect_near(set.lines.front().front(), bundle.first);
        expect_near(set.lines.back().back(), bundle.last);
    }
    for (int subject = 1; subject <= 5; ++subject)
        for (const char* bundle : {"AF_L", "CC_ForcepsMajor", "CST_R"}) {
            const auto path =
                data_path("dipy_bundles/sub_" + std::to_string(subject) + "/" + bundle + ".trk");
            VOLFUSE_REQUIRE_DATA(path);
            EXPECT_EQ(point_count(load_lines(path)), 1000u) << path;
        }
}

// ---------------------------------------------------------------- synthetic TrackVis

struct TrkSpec {
    io::Endian order = io::Endian::Little;
    std::int32_t version = 2;
    std::int16_t dim[3] = {5, 6, 7};
    float voxel_size[3] = {2, 3, 4};
    std::int16_t n_scalars = 0, n_properties = 0;
    float vox_to_ras[4][4] = {{2, 0, 0, 10}, {0, 3, 0, 20}, {0, 0, 4, 30}, {0, 0, 0, 1}};
    std::string voxel_order = "RAS";
    std::int32_t count = -1; // -1: the number of streamlines written
    std::int32_t hdr_size = 1000;
    std::string magic = "TRACK";
};

template <class T> void put_at(Bytes& bytes, std::size_t offset, T value, io::Endian order) {
    Bytes raw;
    testing::put(raw, value, order);
    std::memcpy(bytes.data() + offset, raw.data(), raw.size());
}

// A .trk file: the header of `spec`, then `lines` (points in voxel mm), each point followed by
// n_scalars values and each streamline by n_properties values.
Bytes trk_file(const TrkSpec& spec, const std::vector<std::vector<glm::vec3>>& lines) {
    Bytes bytes(1000, 0);
    std::memcpy(bytes.data(), spec.magic.data(), std::min<std::size_t>(spec.magic.size(), 6));
    for (int i = 0; i < 3; ++i) {
        put_at(bytes, 6 + 2 * i, spec.dim[i], spec.order);
        put_at(bytes, 12 + 4 * i, spec.voxel_size[i], spec.order);
    }
    put_at(bytes, 36, spec.n_scalars, spec.order);
    put_at(bytes, 238, spec.n_properties, spec.order);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            put_at(bytes, 440 + 4 * (4 * r + c), spec.vox_to_ras[r][c], spec.order);
    std::memcpy(bytes.data() + 948, spec.voxel_order.data(),
                std::min<std::size_t>(spec.voxel_order.size(), 4));
    put_at(bytes, 988, spec.count < 0 ? std::int32_t(lines.size()) : spec.count, spec.order);
    put_at(bytes, 992, spec.version, spec.order);
    put_at(bytes, 996, spec.hdr_size, spec.order);
    for (const auto& line : lines) {
        testing::put(bytes, std::int32_t(line.size()), spec.order);
        for (const glm::vec3& p : line) {
            for (int c = 0; c < 3; ++c)
                testing::put(bytes, p[c], spec.order);
            for (int s = 0; s < spec.n_scalars; ++s)
                testing::put(bytes, float(100 + s), spec.order);
        }
        for (int s = 0; s < spec.n_properties; ++s)
            testing::put(bytes, float(200 + s), spec.order);
    }
    return bytes;
}

LineSet load_bytes(const testing::TempDir& dir, const std::string& name, const Bytes& bytes) {
    testing::write_bytes(dir / name, bytes);
    return load_lines(dir / name);
}

// Voxel mm (1, 1.5, 2) is the centre of voxel (0, 0, 0) for voxel size (2, 3, 4).
const std::vector<std::vector<glm::vec3>> kTrkLines = {
    {{1, 1.5, 2}, {3, 1.5, 2}, {1, 4.5, 10}},
    {{5, 7.5, 6}},
};

TEST(LinesTrk, BothByteOrdersWithScalarsAndProperties) {
    testing::TempDir dir;
    for (io::Endian order : {io::Endian::Little, io::Endian::Big}) {
        TrkSpec spec;
        spec.order = order;
        spec.n_scalars = 2;
        spec.n_properties = 3;
        const LineSet set = load_bytes(dir, "a.trk", trk_file(spec, kTrkLines));
        ASSERT_EQ(set.lines.size(), 2u);
        ASSERT_EQ(set.lines[0].size(), 3u);
        ASSERT_EQ(set.lines[1].size(), 1u);
        // world = vox_to_ras (p / voxel_size - 0.5): voxel (0,0,0) -> (10, 20, 30), one voxel
        // along x -> +2 mm, voxel (0, 1, 2) -> (10, 23, 38).
        EXPECT_EQ(set.lines[0][0], glm::dvec3(10, 20, 30));
        EXPECT_EQ(set.lines[0][1], glm::dvec3(12, 20, 30));
        EXPECT_EQ(set.lines[0][2], glm::dvec3(10, 23, 38));
        EXPECT_EQ(set.lines[1][0], glm::dvec3(14, 26, 34));
    }
}

// The voxel_order flips the axes that point the other way than vox_to_ras's: voxel index i of
// an L or P axis is dim - 1 - i of vox_to_ras's R or A axis (dims 5 and 6 here).
TEST(LinesTrk, VoxelOrderFlips) {
    testing::TempDir dir;
    TrkSpec spec;
    spec.voxel_order = "LPS";
    const LineSet set = load_bytes(dir, "lps.trk", trk_file(spec, kTrkLines));
    EXPECT_EQ(set.lines[0][0], glm::dvec3(10 + 2 * 4, 20 + 3 * 5, 30));
    EXPECT_EQ(set.lines[0][1], glm::dvec3(10 + 2 * 3, 20 + 3 * 5, 30));
    EXPECT_EQ(set.lines[0][2], glm::dvec3(10 + 2 * 4, 20 + 3 * 4, 38));
    // A vox_to_ras that itself points x to the left: LPS points against an LAS matrix only
    // flip y.
    spec.vox_to_ras[0][0] = -2;
    const LineSet las = load_bytes(dir, "las.trk", trk_file(spec, kTrkLines));
    EXPECT_EQ(las.lines[0][0], glm::dvec3(10, 20 + 3 * 5, 30));
    // Lower-case letters are accepted.
    spec.voxel_order = "lps";
    EXPECT_EQ(load_bytes(dir, "lower.trk", trk_file(spec, kTrkLines)).lines[0][0], las.lines[0][0]);
}

// A voxel order that permutes the axes: "ASR" points step anterior along their first axis.
// (nibabel 5.0 would put that axis on S: its inv_ornt_aff composes the inverse permutation;
// for orders that only flip axes, as in every real file here, the two agree.)
TEST(LinesTrk, VoxelOrderPermutes) {
    testing::TempDir dir;
    TrkSpec spec;
    spec.voxel_order = "ASR";
    spec.voxel_size[0] = spec.voxel_size[1] = spec.voxel_size[2] = 1;
    float identity[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    std::memcpy(spec.vox_to_ras, identity, sizeof identity);
    const LineSet set = load_bytes(dir, "asr.trk", trk_file(spec, {{{10.5f, 2.5f, 3.5f}}}));
    EXPECT_EQ(set.lines[0][0], glm::dvec3(3, 10, 2));
}

// vox_to_ras not recorded ([3][3] == 0, or version 1): the voxel size alone (voxel centre
// (0, 0, 0) at the origin), still with the voxel order flips.
TEST(LinesTrk, MissingVoxToRas) {
    testing::TempDir dir;
    for (int version : {1, 2}) {
        TrkSpec spec;
        spec.version = version;
        if (version == 2)
            spec.vox_to_ras[3][3] = 0;
        const LineSet set = load_bytes(dir, "v.trk", trk_file(spec, kTrkLines));
        EXPECT_EQ(set.lines[0][0], glm::dvec3(0, 0, 0)) << version;
        EXPECT_EQ(set.lines[0][2], glm::dvec3(0, 3, 8)) << version;
        spec.voxel_order = "LAS";
        EXPECT_EQ(load_bytes(dir, "v.trk", trk_file(spec, kTrkLines)).lines[0][0],
                  glm::dvec3(8, 0, 0));
    }
    // An empty voxel order is LPS, TrackVis's default.
    TrkSpec spec;
    spec.voxel_order = "";
    EXPECT_EQ(load_bytes(dir, "empty_order.trk", trk_file(spec, kTrkLines)).lines[0][0],
              glm::dvec3(18, 35, 30));
}

// n_count 0: streamlines to the end of the file; streamlines of 0 points are dropped.
TEST(LinesTrk, UnknownCountAndEmptyStreamlines) {
    testing::TempDir dir;
    TrkSpec spec;
    spec.count = 0;
    spec.n_properties = 1;
    auto lines = kTrkLines;
    lines.insert(lines.begin() + 1, std::vector<glm::vec3>{});
    const LineSet set = load_bytes(dir, "zero.trk", trk_file(spec, lines));
    ASSERT_EQ(set.lines.size(), 2u);
    EXPECT_EQ(set.lines[1][0], glm::dvec3(14, 26, 34));
}

TEST(LinesTrk, ProgressEndsAtOne) {
    testing::TempDir dir;
    testing::write_bytes(dir / "p.trk", trk_file(TrkSpec{}, kTrkLines));
    std::vector<double> fractions;
    load_lines(dir / "p.trk", [&](double f) { fractions.push_back(f); });
    ASSERT_FALSE(fractions.empty());
    EXPECT_EQ(fractions.back(), 1.0);
}

// ---------------------------------------------------------------- synthetic MRtrix

// A .tck file: the header ("file: . OFFSET" unless `file_key` is false; `extra` lines before
// END), then the lines' triplets, a NaN triplet after each and an Inf triplet at the end.
Bytes tck_file(const std::string& datatype, const Lines& lines, const std::string& extra = "",
               bool file_key = true) {
    std::string header = "mrtrix tracks\ncount: " + std::to_string(lines.size()) +
                         "\ndatatype: " + datatype + "\n" + extra;
    if (file_key) {
        const std::size_t offset = header.size() + std::string("file: . 00000\nEND\n").size();
        char key[32];
        std::snprintf(key, sizeof key, "file: . %05zu\n", offset + 3); // 3 bytes of padding
        header += std::string(key) + "END\nxyz";
    } else {
        header += "END\n";
    }
    Bytes bytes = testing::to_bytes(header);
    const bool f64 = datatype.substr(0, 7) == "Float64";
    const io::Endian order = datatype.substr(7) == "BE" ? io::Endian::Big : io::Endian::Little;
    auto triplet = [&](glm::dvec3 p) {
        for (int c = 0; c < 3; ++c)
            f64 ? testing::put(bytes, p[c], order) : testing::put(bytes, float(p[c]), order);
    };
    for (const auto& line : lines) {
        for (const glm::dvec3& p : line)
            triplet(p);
        triplet(glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
    }
    triplet(glm::dvec3(std::numeric_limits<double>::infinity()));
    return bytes;
}

const Lines kTckLines = {{{1.5, -2.25, 3}, {4, 5, 6}}, {{-7, 8, 9.125}}};

TEST(LinesTck, EveryDatatype) {
    testing::TempDir dir;
    for (const char* type : {"Float32LE", "Float32BE", "Float64LE", "Float64BE"}) {
        SCOPED_TRACE(type);
        const LineSet set = load_bytes(dir, "a.tck", tck_file(type, kTckLines));
        EXPECT_EQ(set.lines, kTckLines);
    }
    // Float64 keeps what float32 cannot hold.
    const Lines fine = {{{0.1, 1.0 / 3.0, 1e-9}}};
    EXPECT_EQ(load_bytes(dir, "f64.tck", tck_file("Float64LE", fine)).lines, fine);
}

TEST(LinesTck, HeaderVariants) {
    testing::TempDir dir;
    // No file key: the data follow END; continuation lines and repeated keys; empty values.
    const std::string extra = "command_history: tckgen a b\n  tckedit c d\nroi: \n"
                              "command_history: again\n";
    EXPECT_EQ(load_bytes(dir, "nofile.tck", tck_file("Float32LE", kTckLines, extra, false)).lines,
              kTckLines);
    // Empty streamlines (two NaN triplets in a row) are dropped, as nibabel does.
    Lines with_empty = kTckLines;
    with_empty.insert(with_empty.begin() + 1, std::vector<glm::dvec3>{});
    EXPECT_EQ(load_bytes(dir, "empty_line.tck", tck_file("Float32LE", with_empty)).lines,
              kTckLines);
    // Upper-case extension.
    EXPECT_EQ(load_bytes(dir, "UPPER.TCK", tck_file("Float32LE", kTckLines)).lines, kTckLines);
}

// ---------------------------------------------------------------- damaged files

// Writes `bytes` to DIR/NAME and expects load_lines to refuse it with a message holding the
// file's path and `expected`.
::testing::AssertionResult refuses(const testing::TempDir& dir, const std::string& name,
                                   const Bytes& bytes, const std::string& expected) {
    const auto path = dir / name;
    testing::write_bytes(path, bytes);
    auto result = throws_input_error([&] { load_lines(path); }, expected);
    if (!result)
        return result;
    return throws_input_error([&] { load_lines(path); }, path.string());
}

TEST(LinesDamaged, TrkHeader) {
    testing::TempDir dir;
    const Bytes good = trk_file(TrkSpec{}, kTrkLines);
    EXPECT_TRUE(refuses(dir, "short.trk", Bytes(good.begin(), good.begin() + 999),
                        "file is 999 bytes: expected a TrackVis header of 1000 bytes"));
    TrkSpec spec;
    spec.magic = "TRICK";
    EXPECT_TRUE(refuses(dir, "magic.trk", trk_file(spec, kTrkLines),
                        "byte offset 0 (id_string): expected 'TRACK'"));
    spec = {};
    spec.hdr_size = 1001;
    EXPECT_TRUE(refuses(dir, "hdr.trk", trk_file(spec, kTrkLines),
                        "byte offset 996 (hdr_size): 1001 (little-endian) or "));
    spec = {};
    spec.version = 4;
    EXPECT_TRUE(
        refuses(dir, "version.trk", trk_file(spec, kTrkLines), "(version): 4: expected 1, 2 or 3"));
    spec = {};
    spec.voxel_size[1] = 0;
    EXPECT_TRUE(refuses(dir, "size.trk", trk_file(spec, kTrkLines),
                        "byte offset 16 (voxel_size): 0.000000: expected a finite size > 0 mm"));
    spec = {};
    spec.voxel_order = "LPR";
    EXPECT_TRUE(refuses(dir, "order.trk", trk_file(spec, kTrkLines),
                        "byte offset 948 (voxel_order): 'LPR': expected three letters"));
    spec = {};
    spec.n_scalars = -1;
    EXPECT_TRUE(refuses(dir, "scalars.trk", trk_file(spec, {}), "(n_scalars): -1"));
    spec = {};
    spec.vox_to_ras[0][1] = spec.vox_to_ras[1][1] = spec.vox_to_ras[2][1] = 0;
    EXPECT_TRUE(refuses(dir, "singular.trk", trk_file(spec, kTrkLines),
                        "vox_to_ras column 1 has no direction"));
    spec = {};
    spec.vox_to_ras[3][0] = 1;
    EXPECT_TRUE(refuses(dir, "bottom.trk", trk_file(spec, kTrkLines),
                        "(vox_to_ras): bottom row (1.000000, 0.000000, 0.000000, 1.000000)"));
    spec = {};
    spec.voxel_order = "LAS";
    spec.dim[0] = 0;
    EXPECT_TRUE(refuses(dir, "dim.trk", trk_file(spec, kTrkLines),
                        "byte offset 6 (dim): 0: expected a size >= 1"));
}

TEST(LinesDamaged, TrkData) {
    testing::TempDir dir;
    TrkSpec spec;
    // 10^9 streamlines in a file of a few dozen data bytes: refused before allocating.
    spec.count = 1000000000;
    EXPECT_TRUE(refuses(dir, "count.trk", trk_file(spec, kTrkLines),
                        "byte offset 988 (n_count): 1000000000 streamlines need at least 4 bytes "
                        "each, but only 56 bytes are left"));
    // A point count far beyond the file.
    Bytes huge = trk_file(TrkSpec{}, kTrkLines);
    put_at(huge, 1000, std::int32_t(2000000000), io::Endian::Little);
    EXPECT_TRUE(refuses(dir, "points.trk", huge,
                        "byte offset 1000: 2000000000 points in streamline 0 need at least 12 "
                        "bytes each"));
    Bytes negative = trk_file(TrkSpec{}, kTrkLines);
    put_at(negative, 1000, std::int32_t(-3), io::Endian::Little);
    EXPECT_TRUE(refuses(dir, "negative.trk", negative, "-3 points in streamline 0"));
    // Properties cut off at the end.
    spec = {};
    spec.n_properties = 2;
    Bytes cut = trk_file(spec, kTrkLines);
    cut.resize(cut.size() - 4);
    EXPECT_TRUE(refuses(dir, "cut.trk", cut,
                        "1 points in streamline 1 and 2 properties need 20 bytes, but only 16"));
    // More data than n_count says.
    spec = {};
    spec.count = 1;
    EXPECT_TRUE(refuses(dir, "extra.trk", trk_file(spec, kTrkLines),
                        "byte offset 1040: expected the end of the file after the 1 streamlines "
                        "of n_count, found 16 more bytes"));
    // A NaN coordinate.
    auto nan_lines = kTrkLines;
    nan_lines[0][1].y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(refuses(dir, "nan.trk", trk_file(TrkSpec{}, nan_lines),
                        "byte offset 1016: streamline point (3.000000, nan, 2.000000): expected "
                        "finite numbers"));
    // Too short for its first count (n_count 0: to the end of the file).
    spec = {};
    spec.count = 0;
    Bytes stub = trk_file(spec, {});
    stub.push_back(1);
    EXPECT_TRUE(refuses(dir, "stub.trk", stub, "truncated"));
}

// Issue 14 item 4: a TRK claiming 2^31 - 1 streamlines, or as many points in one, is refused
// before anything is allocated for them (each count against the bytes left in the file).
TEST(ResourceLimits, ATrkClaimingHugeTrackCountsIsRefusedAtOnce) {
    testing::TempDir dir;
    TrkSpec spec;
    spec.count = 2147483647;
    const auto path = dir / "count.trk";
    testing::write_bytes(path, trk_file(spec, kTrkLines));
    EXPECT_TRUE(testing::refused_quickly(
        [&] { load_lines(path); }, "count.trk, byte offset 988 (n_count): 2147483647 streamlines "
                                   "need at least 4 bytes each, but only 56 bytes are left"));
    Bytes points = trk_file(TrkSpec{}, kTrkLines);
    put_at(points, 1000, std::int32_t(2147483647), io::Endian::Little);
    testing::write_bytes(path, points);
    EXPECT_TRUE(testing::refused_quickly([&] { load_lines(path); },
                                         "2147483647 points in streamline 0 need at least 12 "
                                         "bytes each"));
}

TEST(LinesDamaged, TckHeader) {
    testing::TempDir dir;
    EXPECT_TRUE(refuses(dir, "magic.tck", testing::to_bytes("mrtrix track\nEND\n"),
                        "magic.tck:1: expected 'mrtrix tracks'"));
    EXPECT_TRUE(refuses(dir, "noend.tck", testing::to_bytes("mrtrix tracks\ndatatype: Float32LE\n"),
                        "the header has no END line"));
    EXPECT_TRUE(refuses(dir, "nokey.tck", testing::to_bytes("mrtrix tracks\njunk\nEND\n"),
                        "nokey.tck:2: expected 'key: value', found 'junk'"));
    EXPECT_TRUE(refuses(dir, "type.tck", tck_file("Int32LE", kTckLines),
                        "type.tck:3: datatype 'Int32LE': expected Float32LE"));
    Bytes no_type = testing::to_bytes("mrtrix tracks\nfile: . 30\nEND\n");
    EXPECT_TRUE(refuses(dir, "notype.tck", no_type, "no 'datatype' in the header"));
    EXPECT_TRUE(refuses(dir, "other.tck",
                        testing::to_bytes("mrtrix tracks\ndatatype: Float32LE\nfile: data.bin 0\n"
                                          "END\n"),
                        "other.tck:3: file 'data.bin 0': expected '. OFFSET'"));
    EXPECT_TRUE(refuses(dir, "inside.tck",
                        testing::to_bytes("mrtrix tracks\ndatatype: Float32LE\nfile: . 10\nEND\n"),
                        "inside.tck:3: data offset 10: expected one past the header (49)"));
    EXPECT_TRUE(refuses(dir, "beyond.tck",
                        testing::to_bytes("mrtrix tracks\ndatatype: Float32LE\nfile: . 99\nEND\n"),
                        "data offset 99: expected one past the header (49) and within the file "
                        "(49 bytes)"));
    EXPECT_TRUE(refuses(dir, "offset.tck",
                        testing::to_bytes("mrtrix tracks\ndatatype: Float32LE\nfile: . x\nEND\n"),
                        "offset.tck:3: file offset: expected an integer, got 'x'"));
}

TEST(LinesDamaged, TckData) {
    testing::TempDir dir;
    const Bytes good = tck_file("Float32LE", kTckLines);
    // Without the end marker, or cut inside a triplet.
    EXPECT_TRUE(refuses(dir, "noinf.tck", Bytes(good.begin(), good.end() - 12),
                        "the data end without the end marker"));
    EXPECT_TRUE(refuses(dir, "cut.tck", Bytes(good.begin(), good.end() - 5),
                        "byte offset " + std::to_string(good.size() - 12) +
                            ": the data end without the end marker"));
    // Bytes after the end marker.
    Bytes extra = good;
    extra.push_back(0);
    EXPECT_TRUE(refuses(dir, "extra.tck", extra,
                        "expected the end of the file after the end marker, found 1 more bytes"));
    // The end marker inside a streamline (no NaN before it).
    Bytes open_end = good;
    open_end.erase(open_end.end() - 24, open_end.end() - 12);
    EXPECT_TRUE(refuses(dir, "open.tck", open_end,
                        "end marker inside a streamline of 1 points: expected a NaN triplet"));
    // A triplet with one NaN.
    Lines half = kTckLines;
    half[1][0].y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(refuses(dir, "half.tck", tck_file("Float64BE", half),
                        "streamline point (-7.000000, nan, 9.125000): expected finite numbers, "
                        "three NaNs"));
}

// Every prefix of valid files, and valid files with bytes overwritten at random (fixed seed):
// each must load a LineSet that keeps its contract or throw InputError, nothing else.
TEST(LinesDamaged, TruncatedAndOverwritten) {
    testing::TempDir dir;
    TrkSpec spec;
    spec.n_scalars = 1;
    spec.n_properties = 1;
    const std::pair<std::string, Bytes> files[] = {
        {"t.trk", trk_file(spec, kTrkLines)},
        {"t.tck", tck_file("Float32BE", kTckLines)},
        {"u.tck", tck_file("Float64LE", kTckLines)},
    };
    auto check = [&](const std::string& name, const Bytes& bytes) {
        testing::write_bytes(dir / name, bytes);
        try {
            const LineSet set = load_lines(dir / name);
            for (const auto& line : set.lines) {
                ASSERT_FALSE(line.empty());
                for (const glm::dvec3& p : line)
                    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
            }
        } catch (const InputError& e) {
            ASSERT_NE(std::string(e.what()).find((dir / name).string()), std::string::npos)
                << e.what();
        }
    };
    std::mt19937 random(7);
    for (const auto& [name, bytes] : files) {
        // Inside the TrackVis header every prefix is refused by the same size check.
        for (std::size_t n = name == "t.trk" ? 990 : 0; n < bytes.size(); ++n)
            check(name, Bytes(bytes.begin(), bytes.begin() + std::ptrdiff_t(n)));
        for (int trial = 0; trial < 100; ++trial) {
            Bytes damaged = bytes;
            for (int k = 0; k < 3; ++k)
                damaged[random() % damaged.size()] = std::uint8_t(random());
            check(name, damaged);
        }
    }
}

TEST(LinesDamaged, NamesAndExtensions) {
    testing::TempDir dir;
    EXPECT_TRUE(throws_input_error([&] { load_lines(dir / "missing.trk"); },
                                   (dir / "missing.trk").string() + ": no such file"));
    testing::write_text(dir / "a.vtk", "x");
    EXPECT_TRUE(throws_input_error([&] { load_lines(dir / "a.vtk"); },
                                   "unknown streamline format '.vtk': expected .trk or .tck"));
}

} // namespace
} // namespace volfuse
