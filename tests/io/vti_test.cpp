// VTK XML ImageData reader: the real heart.vti of mayavi2, small files VTK itself wrote in every
// encoding it offers (tests/io/samples/make_vtk_samples.py), and broken files (wrong sizes,
// truncation, garbage, bad XML) that must give an InputError saying what was expected.
#include <gtest/gtest.h>
#include <random>
#include <string>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io/raw_data.hpp"
#include "io/vti.hpp"
#include "io/vtk_xml_array.hpp"
#include "io/xml_tokenizer.hpp"
#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse {
namespace {

using testing::vtk_sample;

std::string sample_text(const std::string& name) {
    const std::vector<std::uint8_t> bytes = io::read_file(vtk_sample(name));
    return {bytes.begin(), bytes.end()};
}

Volume parse(const std::string& text) {
    const std::vector<std::uint8_t> bytes(text.begin(), text.end());
    return io::read_vti_bytes(bytes, "test.vti", {});
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    return text;
}

using testing::throws_input_error;

using testing::expect_vtk_sample_geometry;
using testing::expect_vtk_sample_values;

TEST(Vti, HeartMatchesVtk) {
    const auto path = testing::data_path("mayavi/heart.vti");
    VOLFUSE_REQUIRE_DATA(path);
    std::vector<double> fractions;
    const Volume v = io::read_vti(path, [&](double f) { fractions.push_back(f); });
    testing::expect_vtk_heart(v, path, fractions);
    EXPECT_EQ(load_volume(path).values.to_floats(), v.values.to_floats());
}

TEST(Vti, EveryEncodingVtkWrites) {
    struct Case {
        const char* file;
        VoxelType type;
    };
    // See make_vtk_samples.py for how VTK wrote each.
    const Case cases[] = {
        {"small_binary.vti", VoxelType::I16},            // base64, UInt32 header
        {"small_binary_zlib.vti", VoxelType::F32},       // base64, zlib, UInt64, 64-byte blocks
        {"small_appended_raw_zlib.vti", VoxelType::I32}, // raw appended, zlib, 96-byte blocks
        {"small_appended_raw_bigendian.vti", VoxelType::F64}, // raw appended, BigEndian, UInt64
        {"small_appended_base64.vti", VoxelType::I16},        // base64 appended, zlib
        {"small_pieces.vti", VoxelType::I16}, // 3 overlapping Pieces, Scalars names 2nd array
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        const Volume v = io::read_vti(vtk_sample(c.file), {});
        expect_vtk_sample_values(v);
        expect_vtk_sample_geometry(v);
        EXPECT_EQ(v.source_type, c.type);
    }
}

TEST(Vti, ExtentStartAndDirectionPlaceTheGrid) {
    // WholeExtent="2 6 1 4 0 2", Direction a 90 degree turn about z. VTK's
    // TransformIndexToPhysicalPoint gives (8, 21, 30) for structured index (2, 1, 0), our (0, 0,
    // 0), and (2, 23, 36) for (6, 4, 2), our (4, 3, 2).
    const Volume v = io::read_vti(vtk_sample("small_ascii.vti"), {});
    expect_vtk_sample_values(v);
    const glm::dvec4 first = v.world_from_index * glm::dvec4(0, 0, 0, 1);
    const glm::dvec4 last = v.world_from_index * glm::dvec4(4, 3, 2, 1);
    EXPECT_EQ(glm::dvec3(first), glm::dvec3(8, 21, 30));
    EXPECT_EQ(glm::dvec3(last), glm::dvec3(2, 23, 36));
    EXPECT_EQ(v.spacing(), glm::dvec3(0.5, 2, 3));
}

TEST(Vti, WrongSizesAreInputErrors) {
    const std::string binary = sample_text("small_binary.vti");
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(
                replaced(binary, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 4 0 3 0 3\""),
                "Piece Extent=\"0 4 0 3 0 2\"", "Piece Extent=\"0 4 0 3 0 3\""));
        },
        "test.vti:5: DataArray \"values\": the data header says 120 bytes, the extent needs 80 "
        "voxels of int16 = 160 bytes"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(binary, "Piece Extent=\"0 4 0 3 0 2\"", "Piece Extent=\"0 4 0 3 0 1\""));
        },
        "test.vti: the Pieces hold 40 voxels, fewer than the 60 of the WholeExtent"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(binary, "Piece Extent=\"0 4 0 3 0 2\"", "Piece Extent=\"0 4 0 3 0 7\""));
        },
        "Piece Extent lies outside the WholeExtent on axis 2"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(binary, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 4 0 3 0\""));
        },
        "WholeExtent=\"0 4 0 3 0\": expected 6 numbers, found 5"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(binary, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 4 3 0 0 2\""));
        },
        "axis 1 ends before it starts"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(binary, "WholeExtent=\"0 4 0 3 0 2\"",
                           "WholeExtent=\"0 100000 0 100000 0 100000\""));
        },
        "test.vti: WholeExtent"));
    const std::string ascii = sample_text("small_ascii.vti");
    EXPECT_TRUE(throws_input_error([&] { parse(replaced(ascii, " 84\n", "\n")); },
                                   "expected 60 values, found 59"));
    EXPECT_TRUE(throws_input_error([&] { parse(replaced(ascii, " 84\n", " 84 85\n")); },
                                   "more than the expected 60 values"));
    EXPECT_TRUE(throws_input_error([&] { parse(replaced(ascii, " 84\n", " 8x4\n")); },
                                   "value 59: expected a number, found '8x4'"));
}

TEST(Vti, PiecesMustCoverTheWholeExtent) {
    std::string text = sample_text("small_pieces.vti");
    const std::size_t third = text.find("<Piece Extent=\"1 4 1 3 0 2\"");
    const std::size_t end = text.find("</Piece>", third) + std::string("</Piece>").size();
    ASSERT_NE(third, std::string::npos);
    text.erase(third, end - third);
    EXPECT_TRUE(throws_input_error(
        [&] { parse(text); }, "the Pieces hold 48 voxels, fewer than the 60 of the WholeExtent"));
    // Pieces that claim enough voxels but overlap, leaving some without data.
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(sample_text("small_pieces.vti"), "Piece Extent=\"1 4 1 3 0 2\"",
                           "Piece Extent=\"0 3 0 2 0 2\""));
        },
        "of the WholeExtent without data"));
    // Issue 14 item 4: pieces that claim fewer voxels than a huge WholeExtent are refused before
    // its voxels are allocated (1 GiB as float here).
    EXPECT_TRUE(testing::refused_quickly(
        [&] {
            parse(replaced(text, "WholeExtent=\"0 4 0 3 0 2\"",
                           "WholeExtent=\"0 1023 0 1023 0 255\""));
        },
        "test.vti: the Pieces hold 48 voxels, fewer than the 268435456 of the WholeExtent"));
}

TEST(Vti, AppendedOffsetsAndCompressedBlocksAreChecked) {
    const std::string raw = sample_text("small_appended_raw_zlib.vti");
    EXPECT_TRUE(throws_input_error([&] { parse(replaced(raw, "offset=\"0\"", "offset=\"9999\"")); },
                                   "offset 9999 lies past the end of AppendedData"));
    // Damage the first zlib block (its stream starts 16 bytes after '_': 4 header words).
    std::string damaged = raw;
    const std::size_t data = damaged.find('_', damaged.find("<AppendedData")) + 1;
    for (std::size_t i = data + 16 + 2; i < data + 16 + 12; ++i)
        damaged[i] = char(damaged[i] ^ 0x5A);
    EXPECT_THROW(parse(damaged), InputError);
    EXPECT_TRUE(
        throws_input_error([&] { parse(replaced(raw, "format=\"appended\"", "format=\"ascii\"")); },
                           "expected 60 values, found 0"));
    const std::string no_appended = raw.substr(0, raw.find("<AppendedData")) + "</VTKFile>\n";
    EXPECT_TRUE(throws_input_error([&] { parse(no_appended); }, "the file has no <AppendedData>"));
}

TEST(Vti, LyingCompressionHeadersAreCaught) {
    const io::VtkBinaryLayout zlib{false, io::Endian::Little, true};
    using testing::Bytes;
    const auto header = [](std::initializer_list<std::uint32_t> words) {
        Bytes out;
        for (std::uint32_t w : words)
            testing::put(out, w, io::Endian::Little);
        return out;
    };
    const Bytes block = testing::zlib_bytes(Bytes(8, 7)); // 8 bytes of value 7
    // The header's sizes disagree with the 4 int16 voxels wanted (8 bytes).
    EXPECT_TRUE(throws_input_error(
        [&] {
            io::decode_vtk_binary(header({2, 8, 0, 1, 1}), VoxelType::I16, 4, zlib, "h");
        },
        "the compression header describes 2 blocks of 8 bytes"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            io::decode_vtk_binary(header({1, 0, 0}), VoxelType::I16, 4, zlib, "h");
        },
        "names 1 blocks of 0 bytes"));
    // Issue 14 item 4: more block sizes than the bytes left hold, refused before they are
    // allocated (16 M blocks of 1 byte: 128 MiB of sizes for a header of 12 bytes).
    EXPECT_TRUE(testing::refused_quickly(
        [&] {
            io::decode_vtk_binary(header({1 << 24, 1, 0}), VoxelType::U8, 1 << 24, zlib, "h");
        },
        "h: 16777216 compressed block sizes in the compression header need at least 4 bytes "
        "each, but only 0 bytes are left"));
    // A compressed size larger than what is there.
    EXPECT_TRUE(throws_input_error(
        [&] {
            io::decode_vtk_binary(header({1, 8, 0, 1000}), VoxelType::I16, 4, zlib, "h");
        },
        "compressed block 0 of 1 needs 1000 bytes, 0 remain"));
    // Blocks that inflate to more, or fewer, bytes than the header says.
    const Bytes long_block = testing::zlib_bytes(Bytes(16, 7));
    EXPECT_THROW(
        io::decode_vtk_binary(
            testing::concat(header({1, 8, 0, std::uint32_t(long_block.size())}), long_block),
            VoxelType::I16, 4, zlib, "h"),
        InputError);
    const Bytes short_block = testing::zlib_bytes(Bytes(6, 7));
    EXPECT_THROW(
        io::decode_vtk_binary(
            testing::concat(header({1, 8, 0, std::uint32_t(short_block.size())}), short_block),
            VoxelType::I16, 4, zlib, "h"),
        InputError);
    // And the honest one decodes.
    const std::vector<float> values = io::decode_vtk_binary(
        testing::concat(header({1, 8, 0, std::uint32_t(block.size())}), block), VoxelType::U8, 8,
        zlib, "h");
    EXPECT_EQ(values, std::vector<float>(8, 7.0f));
}

TEST(Vti, EveryTruncationIsAnInputError) {
    for (const char* name :
         {"small_appended_raw_zlib.vti", "small_binary_zlib.vti", "small_ascii.vti"}) {
        SCOPED_TRACE(name);
        const std::vector<std::uint8_t> whole = io::read_file(vtk_sample(name));
        const std::string text(whole.begin(), whole.end());
        // Past the appended data or </VTKFile> the file is complete enough to read.
        std::size_t complete = text.rfind("</AppendedData>");
        if (complete == std::string::npos)
            complete = text.rfind("</VTKFile>");
        while (text[complete - 1] == ' ' || text[complete - 1] == '\n')
            --complete;
        for (std::size_t n = 0; n < complete; ++n) {
            const std::span<const std::uint8_t> prefix(whole.data(), n);
            EXPECT_THROW(io::read_vti_bytes(prefix, "cut.vti", {}), InputError) << n << " bytes";
        }
    }
}

TEST(Vti, GarbageIsAnInputError) {
    std::mt19937 random(11);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<std::uint8_t> junk(std::size_t(random() % 4096));
        for (auto& b : junk)
            b = std::uint8_t(random());
        if (trial % 2 == 1) { // junk after a plausible start
            const std::string start =
                "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 1 0 1\"><Piece "
                "Extent=\"0 1 0 1 0 1\"><PointData><DataArray type=\"Float32\" format=\"binary\">";
            junk.insert(junk.begin(), start.begin(), start.end());
        }
        EXPECT_THROW(io::read_vti_bytes(junk, "junk.vti", {}), InputError);
    }
}

TEST(Vti, UnsupportedContentIsNamed) {
    const std::string ascii = sample_text("small_ascii.vti");
    EXPECT_TRUE(throws_input_error(
        [&] { parse(replaced(ascii, "type=\"ImageData\"", "type=\"PolyData\"")); },
        "test.vti:1: expected <VTKFile type=\"ImageData\">, found type=\"PolyData\""));
    EXPECT_TRUE(
        throws_input_error([&] { parse(replaced(ascii, "type=\"Int16\"", "type=\"Int64\"")); },
                           "test.vti:5: DataArray type=\"Int64\": expected Int8"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(ascii, "Name=\"values\"", "Name=\"values\" NumberOfComponents=\"3\""));
        },
        "volfuse reads one-component scalars"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(ascii, "header_type=\"UInt32\"",
                           "header_type=\"UInt32\" compressor=\"vtkLZ4DataCompressor\""));
        },
        "only vtkZLibDataCompressor is supported"));
    EXPECT_TRUE(throws_input_error(
        [&] { parse(replaced(ascii, "Scalars=\"values\"", "Scalars=\"other\"")); },
        "PointData names Scalars=\"other\" but holds no DataArray of that Name"));
    EXPECT_TRUE(throws_input_error(
        [&] { parse(replaced(ascii, "</PointData>", "</CellData>")); },
        "test.vti:17: expected </PointData> (opened at line 4), found </CellData>"));
    EXPECT_TRUE(throws_input_error(
        [&] { parse(replaced(ascii, "Spacing=\"0.5 2 3\"", "Spacing=\"0.5 0 3\"")); },
        "Spacing: expected nonzero numbers"));
    EXPECT_TRUE(throws_input_error(
        [&] {
            parse(replaced(ascii, "Direction=\"0 -1 0 1 0 0 0 0 1\"",
                           "Direction=\"0 -1 0 0 1 0 0 0 0\""));
        },
        "Direction: the matrix is singular"));
}

TEST(Vti, OnlyPiecesOfTheImageDataCount) {
    // A Piece under another element is no piece of the image (this once read an empty list).
    std::string text = sample_text("small_ascii.vti");
    text = replaced(replaced(text, "<ImageData ", "<ImageDatum "), "</ImageData>", "</ImageDatum>");
    EXPECT_TRUE(throws_input_error([&] { parse(text); }, "test.vti: no <ImageData> element"));
}

TEST(VtkXml, TokenizerDecodesEntitiesAndSkipsComments) {
    io::XmlTokenizer xml(
        "<?xml version=\"1.0\"?>\n<!-- note -->\n<a x='1 &lt; 2' y=\"&#65;&#x42;&amp;\">"
        "text<b/></a>",
        "t.xml");
    const io::XmlToken a = xml.next();
    ASSERT_EQ(a.kind, io::XmlToken::Kind::StartTag);
    EXPECT_EQ(a.name, "a");
    EXPECT_EQ(a.line, 3);
    EXPECT_EQ(*a.attribute("x"), "1 < 2");
    EXPECT_EQ(*a.attribute("y"), "AB&");
    const io::XmlToken text = xml.next();
    EXPECT_EQ(text.kind, io::XmlToken::Kind::Text);
    EXPECT_EQ(text.text, "text");
    const io::XmlToken b = xml.next();
    EXPECT_TRUE(b.self_closing);
    EXPECT_EQ(xml.next().kind, io::XmlToken::Kind::EndTag);
    EXPECT_EQ(xml.next().kind, io::XmlToken::Kind::End);

    EXPECT_TRUE(throws_input_error(
        [] {
            io::XmlTokenizer t("<a x=\"1\" x=\"2\">", "t");
            t.next();
        },
        "attribute x given twice"));
    EXPECT_TRUE(throws_input_error(
        [] {
            io::XmlTokenizer t("<a x=\"&bogus;\">", "t");
            t.next();
        },
        "unknown entity '&bogus;'"));
    EXPECT_TRUE(throws_input_error(
        [] {
            io::XmlTokenizer t("<a>\n<b>", "t");
            while (t.next().kind != io::XmlToken::Kind::End) {
            }
        },
        "t:2: file ends inside <b> opened at line 2"));
}

TEST(VtkXml, Base64RunsMayBePaddedSeparately) {
    const auto text = [](const std::vector<std::uint8_t>& b) {
        return std::string(b.begin(), b.end());
    };
    EXPECT_EQ(text(io::decode_base64("TWFu", 100, "b")), "Man");
    EXPECT_EQ(text(io::decode_base64("TQ==TWE=\n TWFu", 100, "b")), "MMaMan");
    EXPECT_EQ(text(io::decode_base64("TWFuTWFu", 4, "b")), "ManM");
    EXPECT_EQ(text(io::decode_base64("TWFu</DataArray>", 100, "b")), "Man");
    EXPECT_TRUE(throws_input_error([] { io::decode_base64("TW#u", 100, "b"); },
                                   "unexpected character '#'"));
}

} // namespace
} // namespace volfuse
