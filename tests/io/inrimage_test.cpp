// Tests of the INRIMAGE-4 reader: CGAL's demo images (the gzipped liver segmentation, the
// float skull, the small files of its tests, one with a header shorter than 256 bytes), and
// synthetic files for every voxel type, both byte orders, long headers, gzip and errors.
#include <chrono>
#include <gtest/gtest.h>

#include <volfuse/error.hpp>

#include "io/inrimage.hpp"
#include "io/readers.hpp"
#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;
using testing::data_path;
using testing::input_error;
using testing::inrimage_header;

double sum(const Volume& v) {
    double s = 0.0;
    for (float x : v.values.to_floats())
        s += x;
    return s;
}

// Expected values below were read from the files' bytes with Python's gzip and array modules
// (voxels after the "##}" line, x fastest), not through volfuse.

TEST(InrimageReal, GzippedLiverIsAnisotropicUint8) {
    const auto path = data_path("cgal/data/images/liver.inr.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_inrimage(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(438, 353, 165));
    EXPECT_EQ(v.source_type, VoxelType::U8);
    EXPECT_EQ(v.source, path.string());
    EXPECT_FALSE(v.values.mapped()); // inflated, so read
    // VX=0.617188 VY=0.617188 VZ=1.33333, no TX/TY/TZ: at the origin, axes along x, y, z.
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0.617188, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(0, 0.617188, 0, 0));
    EXPECT_EQ(v.world_from_index[2], glm::dvec4(0, 0, 1.33333, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(0, 0, 0, 1));
    EXPECT_EQ(v.at(0, 0, 0), 0.0f);
    EXPECT_EQ(v.at(219, 176, 82), 255.0f);
    EXPECT_EQ(v.at(150, 250, 60), 127.0f);
    EXPECT_EQ(v.at(250, 180, 90), 255.0f);
    EXPECT_EQ(v.at(437, 352, 164), 0.0f);
    EXPECT_EQ(v.min_value, 0.0f);
    EXPECT_EQ(v.max_value, 255.0f);
    // Labels 0, 84 (2 voxels), 85, 127 and 255.
    EXPECT_EQ(sum(v), 847320240.0);
}

TEST(InrimageReal, FloatSkullIsMapped) {
    const auto path = data_path("cgal/data/images/skull_2.9.inr");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_inrimage(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(64, 64, 64));
    EXPECT_EQ(v.source_type, VoxelType::F32);
    // CPU=decm: little-endian float32 after a 256-byte header, aligned, so mapped on a
    // little-endian machine.
    EXPECT_EQ(v.values.mapped(), native_endian() == Endian::Little);
    EXPECT_EQ(v.spacing(), glm::dvec3(3.943050, 3.943050, 3.650790));
    EXPECT_EQ(v.at(32, 32, 32), 1.360255479812622f);
    EXPECT_EQ(v.at(10, 20, 30), 0.14742572605609894f);
    EXPECT_EQ(v.at(40, 30, 20), 0.8568845987319946f);
    EXPECT_EQ(v.at(20, 40, 32), 1.7172218561172485f);
    EXPECT_EQ(v.at(0, 0, 0), 1.6116002976573895e-10f);
    EXPECT_EQ(v.min_value, 2.1714551543591115e-13f);
    EXPECT_EQ(v.max_value, 5.428802490234375f);
    EXPECT_NEAR(sum(v), 156293.706, 0.01);
}

TEST(InrimageReal, SmallScalarHeaderIsShorterThan256Bytes) {
    // CGAL's small-scalar.inr ends its header with "##}\n" at byte 240, not 256; CGAL reads the
    // voxels from there, and so must we.
    const auto path = data_path("cgal/data/images/small-scalar.inr");
    VOLFUSE_REQUIRE_DATA(path);
    const Bytes bytes = read_file(path);
    const InrimageHeader h = parse_inrimage_header(
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "s.inr");
    EXPECT_EQ(h.data_offset, 240u);
    const Volume v = read_inrimage(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(2, 2, 2));
    EXPECT_EQ(v.source_type, VoxelType::F32);
    EXPECT_EQ(v.spacing(), glm::dvec3(100, 100, 100));
    EXPECT_EQ(v.values.to_floats(), (std::vector<float>{6, -2, -1, 3, -3, 1, -1, -1.4f}));
}

TEST(InrimageReal, TinyTestImagesWithZeroPaddedSizes) {
    // XDIM=002 YDIM=002 ZDIM=02, unsigned fixed 8 bits, VX=VY=VZ=100.
    const std::pair<const char*, std::vector<float>> files[] = {
        {"420.inr", {4, 4, 4, 4, 2, 2, 0, 0}},
        {"12323.inr", {0, 0, 0, 1, 2, 3, 2, 3}},
        {"20012323.inr", {2, 0, 0, 1, 2, 3, 2, 3}},
        {"40420.inr", {4, 0, 4, 4, 2, 2, 0, 0}},
    };
    for (const auto& [name, values] : files) {
        const auto path = data_path(std::string("cgal/data/images/") + name);
        VOLFUSE_REQUIRE_DATA(path);
        const Volume v = read_inrimage(path, {});
        EXPECT_EQ(v.dims, glm::ivec3(2, 2, 2)) << name;
        EXPECT_EQ(v.source_type, VoxelType::U8) << name;
        EXPECT_EQ(v.spacing(), glm::dvec3(100, 100, 100)) << name;
        EXPECT_EQ(v.values.to_floats(), values) << name;
    }
}

// The keys of a 2 x 2 x 2 image of `type` and `bits`, from `cpu`, with `extra` lines.
std::string keys(const std::string& type, int bits, const std::string& cpu,
                 const std::string& extra = "") {
    return "XDIM=2\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=" + type + "\nPIXSIZE=" + std::to_string(bits) +
           " bits\nSCALE=2**0\nCPU=" + cpu + "\nVX=0.5\nVY=1\nVZ=2\n" + extra;
}

// Eight int16 values n * 1000 - 3000 in `order`.
Bytes short_block(Endian order) {
    Bytes b;
    for (int n = 0; n < 8; ++n)
        testing::put(b, std::int16_t(n * 1000 - 3000), order);
    return b;
}

void expect_short_block(const Volume& v) {
    EXPECT_EQ(v.dims, glm::ivec3(2, 2, 2));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    EXPECT_EQ(v.at(0, 0, 0), -3000.0f);
    EXPECT_EQ(v.at(1, 0, 0), -2000.0f);
    EXPECT_EQ(v.at(0, 1, 0), -1000.0f);
    EXPECT_EQ(v.at(1, 1, 1), 4000.0f);
    EXPECT_EQ(v.spacing(), glm::dvec3(0.5, 1, 2));
}

TEST(InrimageSynthetic, BothByteOrders) {
    testing::TempDir dir;
    testing::write_bytes(
        dir / "big.inr",
        testing::concat(testing::to_bytes(inrimage_header(keys("signed fixed", 16, "sun"))),
                        short_block(Endian::Big)));
    const Volume big = read_inrimage(dir / "big.inr", {});
    expect_short_block(big);
    EXPECT_EQ(big.values.mapped(), native_endian() == Endian::Big);
    for (const char* cpu : {"decm", "pc", "alpha", "linux"}) {
        testing::write_bytes(
            dir / "little.inr",
            testing::concat(testing::to_bytes(inrimage_header(keys("signed fixed", 16, cpu))),
                            short_block(Endian::Little)));
        const Volume little = read_inrimage(dir / "little.inr", {});
        expect_short_block(little);
        EXPECT_EQ(little.values.mapped(), native_endian() == Endian::Little) << cpu;
    }
    testing::write_bytes(
        dir / "sgi.inr",
        testing::concat(testing::to_bytes(inrimage_header(keys("signed fixed", 16, "sgi"))),
                        short_block(Endian::Big)));
    expect_short_block(read_inrimage(dir / "sgi.inr", {}));
}

TEST(InrimageSynthetic, LongHeaderWithCommentsAndOrigin) {
    // 512 bytes, as CGAL pads a header whose lines (here long comments) pass 252 bytes.
    const std::string comment = "#" + std::string(150, 'c') + "\n";
    const std::string header = inrimage_header(
        keys("signed fixed", 16, "decm",
             comment + "TX=-10.5\nTY=20\nTZ=30.25\nXO=1\nYO=2\nZO=3\nRX=0\nRY=0\nRZ=0\n" + comment),
        512);
    ASSERT_EQ(header.size(), 512u);
    testing::TempDir dir;
    testing::write_bytes(dir / "long.inr",
                         testing::concat(testing::to_bytes(header), short_block(Endian::Little)));
    EXPECT_EQ(parse_inrimage_header(header, "long.inr").data_offset, 512u);
    const Volume v = read_inrimage(dir / "long.inr", {});
    expect_short_block(v);
    // TX/TY/TZ place voxel (0, 0, 0); XO/YO/ZO (the image centre) place nothing.
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0.5, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(0, 1, 0, 0));
    EXPECT_EQ(v.world_from_index[2], glm::dvec4(0, 0, 2, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(-10.5, 20, 30.25, 1));
}

TEST(InrimageSynthetic, EveryVoxelType) {
    struct Case {
        const char* type;
        int bits;
        VoxelType expected;
        double step; // voxel n holds (n + 1) * step
    };
    const Case cases[] = {
        {"unsigned fixed", 8, VoxelType::U8, 1},   {"unsigned fixed", 16, VoxelType::U16, 1},
        {"unsigned fixed", 32, VoxelType::U32, 1}, {"signed fixed", 8, VoxelType::I8, -1},
        {"signed fixed", 16, VoxelType::I16, -1},  {"signed fixed", 32, VoxelType::I32, -1},
        {"fixed", 16, VoxelType::I16, -1}, // CImg's spelling of signed fixed
        {"float", 32, VoxelType::F32, 0.5},        {"float", 64, VoxelType::F64, 0.5},
    };
    testing::TempDir dir;
    for (const Case& c : cases) {
        Bytes data;
        for (int n = 0; n < 8; ++n)
            with_voxel_type(c.expected, [&](auto t) {
                testing::put(data, decltype(t)((n + 1) * c.step), Endian::Big);
            });
        testing::write_bytes(
            dir / "t.inr",
            testing::concat(testing::to_bytes(inrimage_header(keys(c.type, c.bits, "sun"))), data));
        const Volume v = read_inrimage(dir / "t.inr", {});
        EXPECT_EQ(v.source_type, c.expected) << c.type << " " << c.bits;
        EXPECT_EQ(v.at(0, 0, 0), float(c.step)) << c.type << " " << c.bits;
        EXPECT_EQ(v.at(1, 1, 1), float(8 * c.step)) << c.type << " " << c.bits;
    }
}

TEST(InrimageSynthetic, GzippedWholeFileWhateverItsName) {
    const Bytes file =
        testing::concat(testing::to_bytes(inrimage_header(keys("signed fixed", 16, "sun"))),
                        short_block(Endian::Big));
    testing::TempDir dir;
    testing::write_bytes(dir / "z.inr.gz", testing::gzip_bytes(file));
    const Volume v = read_inrimage(dir / "z.inr.gz", {});
    expect_short_block(v);
    EXPECT_FALSE(v.values.mapped());
    // Compression comes from the bytes, as for NIfTI: a gzipped .inr and a plain .inr.gz.
    testing::write_bytes(dir / "z.inr", testing::gzip_bytes(file));
    expect_short_block(read_inrimage(dir / "z.inr", {}));
    testing::write_bytes(dir / "plain.inr.gz", file);
    expect_short_block(read_inrimage(dir / "plain.inr.gz", {}));
}

TEST(InrimageErrors, HeaderProblemsNameTheKeyAndLine) {
    auto error = [](const std::string& lines) {
        return input_error([&] { parse_inrimage_header(inrimage_header(lines), "e.inr"); });
    };
    const std::string u8 = keys("unsigned fixed", 8, "decm");
    // Line 1 is the magic line, so key lines count from 2 (XDIM=2 is on line 2).
    auto message = input_error([] { parse_inrimage_header("#INRIMAGE-5#{\n##}\n", "m.inr"); });
    EXPECT_NE(message.find("m.inr:1: not an INRIMAGE-4 file"), std::string::npos) << message;
    message = error(u8.substr(u8.find("YDIM")));
    EXPECT_NE(message.find("e.inr: missing key XDIM"), std::string::npos) << message;
    message = error("XDIM=0\n" + u8.substr(u8.find("YDIM")));
    EXPECT_NE(message.find("e.inr:2: XDIM: expected a size >= 1, got 0"), std::string::npos)
        << message;
    message = error("XDIM=two\n" + u8.substr(u8.find("YDIM")));
    EXPECT_NE(message.find("e.inr:2: XDIM: expected an integer, got 'two'"), std::string::npos)
        << message;
    std::string vector = u8;
    vector.replace(vector.find("VDIM=1"), 6, "VDIM=3");
    message = error(vector);
    EXPECT_NE(message.find("e.inr:5: VDIM: 3 components per voxel; only scalar images (VDIM=1)"),
              std::string::npos)
        << message;
    message = error(keys("float", 16, "decm"));
    EXPECT_NE(message.find("e.inr:7: TYPE=float with PIXSIZE=16 bits: expected 32 or 64 bits"),
              std::string::npos)
        << message;
    message = error(keys("unsigned fixed", 64, "decm"));
    EXPECT_NE(message.find("64-bit integers are not supported"), std::string::npos) << message;
    message = error(keys("unsigned fixed", 12, "decm"));
    EXPECT_NE(message.find("e.inr:7: PIXSIZE: expected 8 bits, 16 bits, 32 bits or 64 bits, "
                           "got '12 bits'"),
              std::string::npos)
        << message;
    message = error(keys("packed", 8, "decm"));
    EXPECT_NE(message.find("e.inr:6: TYPE: 'packed' is not supported"), std::string::npos)
        << message;
    message = error(keys("unsigned fixed", 16, "vax"));
    EXPECT_NE(message.find("e.inr:9: CPU: 'vax' is not known"), std::string::npos) << message;
    std::string no_cpu = keys("unsigned fixed", 16, "decm");
    no_cpu.erase(no_cpu.find("CPU=decm\n"), 9);
    message = error(no_cpu);
    EXPECT_NE(message.find("e.inr: missing key CPU (the byte order of uint16 voxels)"),
              std::string::npos)
        << message;
    no_cpu = u8;
    no_cpu.erase(no_cpu.find("CPU=decm\n"), 9);
    EXPECT_NO_THROW(parse_inrimage_header(inrimage_header(no_cpu), "e.inr")); // one byte: no order
    message = error(u8 + "VX=1\n");
    EXPECT_NE(message.find("e.inr:13: key VX given twice (first on line 10)"), std::string::npos)
        << message;
    std::string bad = u8;
    bad.replace(bad.find("VX=0.5"), 6, "VX=0");
    EXPECT_NE(error(bad).find("e.inr:10: VX: expected a positive voxel size, got '0'"),
              std::string::npos);
    bad = u8;
    bad.replace(bad.find("VY=1"), 4, "VY=nan");
    EXPECT_NE(error(bad).find("e.inr:11: VY: expected a finite number"), std::string::npos);
    message = error(u8 + "RY=0.5\n");
    EXPECT_NE(message.find("e.inr:13: RX/RY/RZ: rotated images are not supported"),
              std::string::npos)
        << message;
    message = error(u8 + "XO=1.5\n");
    EXPECT_NE(message.find("e.inr:13: XO: expected an integer"), std::string::npos) << message;
    bad = u8;
    bad.replace(bad.find("SCALE=2**0"), 10, "SCALE=2**3");
    EXPECT_NE(error(bad).find("e.inr:8: SCALE: '2**3' is not supported"), std::string::npos);
    message = error(u8 + "just text\n");
    EXPECT_NE(message.find("e.inr:13: expected 'KEY=VALUE', got 'just text'"), std::string::npos)
        << message;
    message = error(u8 + "=3\n");
    EXPECT_NE(message.find("e.inr:13: expected 'KEY=VALUE', got '=3'"), std::string::npos)
        << message;
    // Keys CGAL does not read are ignored, as CGAL ignores them.
    EXPECT_NO_THROW(parse_inrimage_header(inrimage_header(u8 + "OX=3\n"), "e.inr"));
}

TEST(InrimageErrors, TruncatedHeaderAndPayload) {
    testing::TempDir dir;
    const std::string header = inrimage_header(keys("signed fixed", 16, "decm"));
    const Bytes file = testing::concat(testing::to_bytes(header), short_block(Endian::Little));

    // Cut inside the header: no "##}" line.
    testing::write_bytes(dir / "h.inr", Bytes(file.begin(), file.begin() + 100));
    auto message = input_error([&] { read_inrimage(dir / "h.inr", {}); });
    EXPECT_NE(message.find("h.inr: no '##}' line ends the INRIMAGE header in the first 100 bytes"),
              std::string::npos)
        << message;
    testing::write_bytes(dir / "empty.inr", Bytes{});
    message = input_error([&] { read_inrimage(dir / "empty.inr", {}); });
    EXPECT_NE(message.find("not an INRIMAGE-4 file"), std::string::npos) << message;

    // Cut inside the voxels: 14 of the 16 bytes.
    testing::write_bytes(dir / "p.inr", Bytes(file.begin(), file.end() - 2));
    message = input_error([&] { read_inrimage(dir / "p.inr", {}); });
    EXPECT_NE(message.find("p.inr: expected 16 bytes of voxel data (8 int16 voxels) from offset "
                           "256, but the file is only 270 bytes"),
              std::string::npos)
        << message;
    testing::write_bytes(dir / "p.inr.gz",
                         testing::gzip_bytes(Bytes(file.begin(), file.end() - 2)));
    message = input_error([&] { read_inrimage(dir / "p.inr.gz", {}); });
    EXPECT_NE(message.find("p.inr.gz: compressed voxel data ends after 14 bytes of the 16 bytes "
                           "expected"),
              std::string::npos)
        << message;
    // A gzip stream cut short inside the header.
    const Bytes gz = testing::gzip_bytes(file);
    testing::write_bytes(dir / "cut.inr.gz", Bytes(gz.begin(), gz.begin() + 20));
    input_error([&] { read_inrimage(dir / "cut.inr.gz", {}); });
}

TEST(InrimageErrors, HugeDimensionsAreRefusedWithoutAllocating) {
    testing::TempDir dir;
    const auto start = std::chrono::steady_clock::now();
    auto file = [](const std::string& size) {
        return testing::concat(
            testing::to_bytes(inrimage_header("XDIM=" + size + "\nYDIM=" + size + "\nZDIM=" + size +
                                              "\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n")),
            Bytes(16, 0));
    };
    testing::write_bytes(dir / "huge.inr", file("100000"));
    auto message = input_error([&] { read_inrimage(dir / "huge.inr", {}); });
    EXPECT_NE(message.find("huge.inr: dimensions 100000 x 100000 x 100000 need"), std::string::npos)
        << message;
    EXPECT_NE(message.find("more than this machine's memory"), std::string::npos) << message;
    // 1000^3 voxels fit in memory but not in the file: refused from its size.
    testing::write_bytes(dir / "lying.inr", file("1000"));
    message = input_error([&] { read_inrimage(dir / "lying.inr", {}); });
    EXPECT_NE(message.find("but the file is only 272 bytes"), std::string::npos) << message;
    testing::write_bytes(dir / "lying.inr.gz", testing::gzip_bytes(file("1000")));
    message = input_error([&] { read_inrimage(dir / "lying.inr.gz", {}); });
    EXPECT_NE(message.find("can hold"), std::string::npos) << message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

} // namespace
} // namespace volfuse::io
