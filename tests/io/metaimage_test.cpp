// Tests of the MetaImage reader: ITK's BrainProtonDensity3Slices.mha (detached raw data) and
// the rotated, zlib-compressed slice whose NRRD twin fixes the TransformMatrix convention;
// synthetic LOCAL files for byte order, compression, HeaderSize and errors.
#include <gtest/gtest.h>

#include <volfuse/error.hpp>

#include "io/metaimage.hpp"
#include "io/orientation.hpp"
#include "io/readers.hpp"
#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;
using testing::data_path;

using testing::input_error;

TEST(MetaImageReal, BrainProtonDensity3Slices) {
    const auto path = data_path("itk/BrainProtonDensity3Slices.mha");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_metaimage(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(181, 217, 3));
    EXPECT_EQ(v.source_type, VoxelType::U8);
    EXPECT_EQ(v.source, path.string());
    // No TransformMatrix or Offset: identity in LPS, so x and y flip into RAS.
    EXPECT_EQ(v.world_from_index, lps_to_ras(glm::dmat4(1.0)));
    // Values from BrainProtonDensity3Slices.raw (181 x 217 x 3 uint8, i fastest).
    EXPECT_EQ(v.at(0, 0, 0), 7.0f);
    EXPECT_EQ(v.at(90, 108, 1), 228.0f);
    EXPECT_EQ(v.at(180, 216, 2), 1.0f);
    EXPECT_EQ(v.at(60, 54, 0), 159.0f);
    EXPECT_EQ(v.min_value, 0.0f);
    EXPECT_EQ(v.max_value, 250.0f);
    double sum = 0.0;
    for (float x : v.values.to_floats())
        sum += x;
    EXPECT_EQ(sum, 14725708.0);
}

TEST(MetaImageReal, TransformMatrixIsAxisByAxisAsItsNrrdTwin) {
    // ITK wrote the same rotated slice as .mhd (TransformMatrix = 0.8660254 0.5 -0.5 0.8660254,
    // zlib data) and .nhdr (space directions (0.866025,0.5) (-0.5,0.866025)). NRRD directions are
    // per axis without ambiguity, so axis i of the MetaImage must be numbers 2i, 2i+1 of its
    // matrix. The NRRD has no named space (used as is); the MetaImage is LPS (x, y negated).
    const auto mhd = data_path("itk/BrainProtonDensitySliceShifted13x17yDirectionPlus30.mhd");
    const auto nhdr = data_path("itk/BrainProtonDensitySliceShifted13x17yDirectionPlus30.nhdr");
    VOLFUSE_REQUIRE_DATA(mhd);
    VOLFUSE_REQUIRE_DATA(nhdr);
    const Volume m = read_metaimage(mhd, {});
    const Volume n = read_nrrd(nhdr, {});
    EXPECT_EQ(m.dims, glm::ivec3(221, 257, 1));
    EXPECT_EQ(m.values.to_floats(), n.values.to_floats());
    const glm::dmat4 expected = lps_to_ras(n.world_from_index);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(m.world_from_index[c][r], expected[c][r], 1e-6) << c << "," << r;
    EXPECT_EQ(m.at(110, 128, 0), 179.0f);
}

TEST(MetaImageReal, LocalCompressedFloatSlice) {
    // CorpusCallosumMeanShape.mha: 58 x 31 MET_FLOAT, zlib data after the header (LOCAL),
    // spacing 2 2, Offset -57.5 -30.5. Values from zlib-inflating the bytes after the header.
    const auto path = data_path("itk/CorpusCallosumMeanShape.mha");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_metaimage(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(58, 31, 1));
    EXPECT_EQ(v.source_type, VoxelType::F32);
    EXPECT_EQ(v.at(0, 0, 0), 38.650211334228516f);
    EXPECT_EQ(v.at(29, 15, 0), 3.258277177810669f);
    EXPECT_EQ(v.at(10, 20, 0), 0.9086830019950867f);
    EXPECT_EQ(v.at(57, 30, 0), 26.134265899658203f);
    EXPECT_EQ(v.min_value, -3.8260929584503174f);
    EXPECT_EQ(v.max_value, 38.650211334228516f);
    // LPS (x, y negated into RAS).
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(-2, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(0, -2, 0, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(57.5, 30.5, 0, 1));
}

TEST(MetaImageReal, TwoChannelImageIsRefused) {
    const auto path = data_path("itk/itkBrainSliceComplex.mha");
    VOLFUSE_REQUIRE_DATA(path);
    auto message = input_error([&] { read_metaimage(path, {}); });
    EXPECT_NE(message.find("ElementNumberOfChannels"), std::string::npos) << message;
}

// 2 x 2 x 2 MET_SHORT values n * 1000 - 3000 in `order`.
Bytes short_block(Endian order) {
    Bytes b;
    for (int n = 0; n < 8; ++n)
        testing::put(b, std::int16_t(n * 1000 - 3000), order);
    return b;
}

std::string local_header(const std::string& extra) {
    return "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_SHORT\n"
           "ElementSpacing = 0.5 1 2\nOffset = 10 20 30\n"
           "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nAnatomicalOrientation = RAI\n" +
           extra + "ElementDataFile = LOCAL\n";
}

void expect_short_block(const Volume& v) {
    EXPECT_EQ(v.dims, glm::ivec3(2, 2, 2));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    EXPECT_EQ(v.at(0, 0, 0), -3000.0f);
    EXPECT_EQ(v.at(1, 0, 0), -2000.0f);
    EXPECT_EQ(v.at(1, 1, 1), 4000.0f);
    // LPS axes: i -> (0, 1, 0) * 0.5, j -> (-1, 0, 0) * 1, k -> z * 2, origin (10, 20, 30);
    // in RAS x and y are negated.
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0, -0.5, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(1, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[2], glm::dvec4(0, 0, 2, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(-10, -20, 30, 1));
}

TEST(MetaImageSynthetic, LocalBigEndian) {
    testing::TempDir dir;
    testing::write_bytes(dir / "b.mha",
                         testing::concat(testing::to_bytes(local_header("BinaryData = True\n"
                                                                        "BinaryDataByteOrderMSB = "
                                                                        "True\n")),
                                         short_block(Endian::Big)));
    expect_short_block(read_metaimage(dir / "b.mha", {}));
}

TEST(MetaImageSynthetic, LocalCompressedLittleEndian) {
    testing::TempDir dir;
    const Bytes z = testing::zlib_bytes(short_block(Endian::Little));
    const std::string extra = "ElementByteOrderMSB = False\nCompressedData = True\n"
                              "CompressedDataSize = " +
                              std::to_string(z.size()) + "\n";
    testing::write_bytes(dir / "c.mha", testing::concat(testing::to_bytes(local_header(extra)), z));
    expect_short_block(read_metaimage(dir / "c.mha", {}));
}

TEST(MetaImageSynthetic, DetachedWithHeaderSize) {
    testing::TempDir dir;
    testing::write_bytes(dir / "d.raw", testing::concat(Bytes(7, 0), short_block(Endian::Little)));
    std::string header = local_header("HeaderSize = 7\n");
    header.replace(header.find("LOCAL"), 5, "d.raw");
    testing::write_text(dir / "d.mhd", header);
    expect_short_block(read_metaimage(dir / "d.mhd", {}));
    header.replace(header.find("HeaderSize = 7"), 14, "HeaderSize = -1");
    testing::write_text(dir / "e.mhd", header);
    expect_short_block(read_metaimage(dir / "e.mhd", {}));
}

TEST(MetaImageSynthetic, TwoDimensionalSlice) {
    auto h = parse_metaimage_header("NDims = 2\nDimSize = 4 3\nElementType = MET_FLOAT\n"
                                    "ElementSpacing = 2 3\nPosition = 1 2\n"
                                    "ElementDataFile = x.raw\n",
                                    "dir/s.mhd");
    EXPECT_EQ(h.dims, glm::i64vec3(4, 3, 1));
    EXPECT_EQ(h.type, VoxelType::F32);
    EXPECT_EQ(h.data_file, std::filesystem::path("dir/x.raw"));
    EXPECT_EQ(h.world_from_index[0], glm::dvec4(-2, 0, 0, 0));
    EXPECT_EQ(h.world_from_index[1], glm::dvec4(0, -3, 0, 0));
    EXPECT_EQ(h.world_from_index[2], glm::dvec4(0, 0, 1, 0));
    EXPECT_EQ(h.world_from_index[3], glm::dvec4(-1, -2, 0, 1));
}

TEST(MetaImageErrors, HeaderProblemsNameTheLine) {
    auto error = [](const std::string& text) {
        return input_error([&] { parse_metaimage_header(text, "e.mhd"); });
    };
    EXPECT_NE(
        error("NDims = 3\nDimSize = 2 2 2\nElementType = MET_SHORT\n").find("no ElementDataFile"),
        std::string::npos);
    auto message = error("NDims = 3\nDimSize = 2 2\nElementType = MET_SHORT\n"
                         "ElementDataFile = LOCAL\n");
    EXPECT_NE(message.find("e.mhd:2: DimSize: expected 3 integers, got 2"), std::string::npos)
        << message;
    message = error("NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG_LONG\n"
                    "ElementDataFile = LOCAL\n");
    EXPECT_NE(message.find("e.mhd:3: ElementType"), std::string::npos) << message;
    EXPECT_NE(error("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                    "ElementNumberOfChannels = 3\nElementDataFile = LOCAL\n")
                  .find("1 channel"),
              std::string::npos);
    EXPECT_NE(error("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                    "TransformMatrix = 1 0 0 1 0 0 0 0 1\nElementDataFile = LOCAL\n")
                  .find("singular"),
              std::string::npos);
    EXPECT_NE(error("NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                    "ElementDataFile = slice%03d.raw 1 2 1\n")
                  .find("several files"),
              std::string::npos);
    EXPECT_NE(error("ObjectType = Image\nNDims = 3\nBinaryData = Maybe\nDimSize = 2 2 2\n"
                    "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n")
                  .find("e.mhd:3: BinaryData: expected True or False"),
              std::string::npos);
}

TEST(MetaImageErrors, TruncatedAndHugeData) {
    testing::TempDir dir;
    Bytes short_data = short_block(Endian::Little);
    short_data.resize(15);
    testing::write_bytes(dir / "t.mha",
                         testing::concat(testing::to_bytes(local_header("")), short_data));
    auto message = input_error([&] { read_metaimage(dir / "t.mha", {}); });
    EXPECT_NE(message.find("t.mha: expected 16 bytes of voxel data"), std::string::npos) << message;
    std::string huge = local_header("");
    huge.replace(huge.find("DimSize = 2 2 2"), 15, "DimSize = 100000 100000 100000");
    testing::write_text(dir / "h.mha", huge);
    EXPECT_NE(input_error([&] {
                  read_metaimage(dir / "h.mha", {});
              }).find("more than this machine's memory"),
              std::string::npos);
}

} // namespace
} // namespace volfuse::io
