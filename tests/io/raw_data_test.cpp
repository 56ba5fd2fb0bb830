// Tests of the readers' byte helpers: voxel-count limits, conversion with byte order and
// scaling, bounded reading, inflation with caps, truncation and corruption.
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <limits>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io/inflate_stream.hpp"
#include "io/raw_data.hpp"
#include "io/voxel_payload.hpp"
#include "io_test_files.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;

using testing::input_error;

// scripts/fuzz lowers the limit below libFuzzer's 2 GiB (fuzz_dicom: a JPEG 2000 file may
// rightly claim 256 x 16253952 voxels, which no fuzzing run can hold). The same limit holds
// for every file read whole.
TEST(MaxInputBytes, TheDeveloperSwitchLowersTheLimit) {
    const std::uint64_t physical = max_input_bytes();
    EXPECT_EQ(max_voxel_count(4), physical / 4);
    setenv("VOLFUSE_MAX_INPUT_BYTES", "1048576", 1);
    EXPECT_EQ(max_input_bytes(), std::min<std::uint64_t>(physical, 1048576));
    EXPECT_EQ(max_voxel_count(4), std::min<std::uint64_t>(physical, 1048576) / 4);
    EXPECT_EQ(input_error([] {
                  checked_voxel_count({1024, 1024, 2}, 1, "f");
              }),
              "f: dimensions 1024 x 1024 x 2 need 2.0 MiB, more than the limit "
              "VOLFUSE_MAX_INPUT_BYTES sets (1.0 MiB)");
    testing::TempDir dir;
    testing::write_bytes(dir / "big.obj", Bytes(1048577, ' '));
    EXPECT_EQ(input_error([&] { read_file(dir / "big.obj"); }),
              (dir / "big.obj").string() +
                  ": reading the file of 1048577 bytes (1.0 MiB) would take more than the limit "
                  "VOLFUSE_MAX_INPUT_BYTES sets (1.0 MiB)");
    EXPECT_EQ(read_file_range(dir / "big.obj", 1, 1 << 20).size(), 1u << 20);
    // Anything but a whole number > 0 is refused, not ignored.
    for (const char* bad : {"-5", "0", "1e6", "12 MiB", ""}) {
        setenv("VOLFUSE_MAX_INPUT_BYTES", bad, 1);
        EXPECT_EQ(input_error([] { max_input_bytes(); }),
                  "VOLFUSE_MAX_INPUT_BYTES: expected a whole number of bytes > 0, got '" +
                      std::string(bad) + "'");
    }
    unsetenv("VOLFUSE_MAX_INPUT_BYTES");
    EXPECT_EQ(max_input_bytes(), physical);
}

TEST(CheckedVoxelCount, CountsAndRefusesBeforeAllocating) {
    EXPECT_EQ(checked_voxel_count({181, 217, 181}, 1, "f"), std::size_t(181) * 217 * 181);
    EXPECT_EQ(checked_voxel_count({1, 1, 1}, 8, "f"), 1u);
    // The limit itself (what physical memory holds, here of one-byte voxels) is allowed, one
    // row more is not; nothing is allocated. Past 2^31 voxels when the machine has more than
    // 2 GiB.
    const std::int64_t rows = std::int64_t(max_voxel_count(1) >> 20);
    EXPECT_EQ(checked_voxel_count({1 << 20, rows, 1}, 1, "f"), std::size_t(rows) << 20);
    EXPECT_NE(input_error([&] {
                  checked_voxel_count({1 << 20, rows + 1, 1}, 1, "f");
              }).find("more than this machine's memory"),
              std::string::npos);
    auto message = input_error([] { checked_voxel_count({100000, 100000, 100000}, 2, "big.nii"); });
    EXPECT_NE(message.find("big.nii"), std::string::npos) << message;
    EXPECT_NE(message.find("100000 x 100000 x 100000"), std::string::npos) << message;
    EXPECT_NE(input_error([] {
                  checked_voxel_count({0, 5, 5}, 1, "f");
              }).find(">= 1"),
              std::string::npos);
    input_error([] { checked_voxel_count({-3, 5, 5}, 1, "f"); });
    // A product that would wrap 64 bits must not slip through.
    input_error([] {
        checked_voxel_count({std::int64_t(1) << 31, std::int64_t(1) << 31, std::int64_t(1) << 31},
                            1, "f");
    });
}

TEST(ConvertVoxels, ByteOrderTypesAndScaling) {
    const Bytes bytes = {0x01, 0x02, 0xff, 0xfe};
    auto be = convert_voxels(bytes, VoxelType::U16, Endian::Big, 2, "f");
    EXPECT_EQ(be[0], 258.0f);
    EXPECT_EQ(be[1], 65534.0f);
    auto le = convert_voxels(bytes, VoxelType::I16, Endian::Little, 2, "f");
    EXPECT_EQ(le[0], 513.0f);
    EXPECT_EQ(le[1], -257.0f);
    auto i8 = convert_voxels(bytes, VoxelType::I8, Endian::Little, 4, "f");
    EXPECT_EQ(i8[3], -2.0f);
    // value = raw * slope + intercept
    auto scaled = convert_voxels(bytes, VoxelType::U8, Endian::Little, 2, "f", 0.5, 10.0);
    EXPECT_EQ(scaled[0], 10.5f);
    EXPECT_EQ(scaled[1], 11.0f);

    Bytes f32, f64, u32;
    testing::put(f32, 1.5f, Endian::Big);
    testing::put(f64, -2.25, Endian::Little);
    testing::put(u32, std::uint32_t(4000000000u), Endian::Big);
    EXPECT_EQ(convert_voxels(f32, VoxelType::F32, Endian::Big, 1, "f")[0], 1.5f);
    EXPECT_EQ(convert_voxels(f64, VoxelType::F64, Endian::Little, 1, "f")[0], -2.25f);
    EXPECT_EQ(convert_voxels(u32, VoxelType::U32, Endian::Big, 1, "f")[0], 4.0e9f);
}

TEST(ConvertVoxels, RefusesShortBuffersAndNonFiniteValues) {
    const Bytes three(3, 0);
    auto message =
        input_error([&] { convert_voxels(three, VoxelType::I16, Endian::Little, 2, "x.raw"); });
    EXPECT_NE(message.find("x.raw"), std::string::npos);
    EXPECT_NE(message.find("expected 2 int16 voxels (4 bytes), found 3 bytes"), std::string::npos)
        << message;
    Bytes nan;
    testing::put(nan, 1.0f, Endian::Little);
    testing::put(nan, std::numeric_limits<float>::quiet_NaN(), Endian::Little);
    EXPECT_NE(input_error([&] {
                  convert_voxels(nan, VoxelType::F32, Endian::Little, 2, "n");
              }).find("voxel 1"),
              std::string::npos);
}

TEST(ByteReader, ReadsBothOrdersAndNeverPastTheEnd) {
    const Bytes bytes = {0x5c, 0x01, 0x00, 0x00, 0x00, 0x00, 0x01, 0x5c};
    ByteReader little(bytes, "h", Endian::Little);
    EXPECT_EQ(little.u32(), 348u);
    EXPECT_EQ(little.remaining(), 4u);
    ByteReader big(bytes, "h", Endian::Big);
    big.seek(4);
    EXPECT_EQ(big.i32(), 348);
    EXPECT_EQ(big.remaining(), 0u);
    auto message = input_error([&] { big.u8(); });
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    input_error([&] { big.seek(9); });
    ByteReader r(bytes, "h", Endian::Little);
    r.skip(6);
    input_error([&] { r.u32(); });
    EXPECT_EQ(r.offset(), 6u); // a failed read consumes nothing
}

TEST(Inflate, GzipAndZlibRoundTripWithCaps) {
    Bytes data(100000);
    for (std::size_t i = 0; i < data.size(); ++i)
        data[i] = std::uint8_t((i * 7) % 251);
    const Bytes gz = testing::gzip_bytes(data);
    const Bytes zl = testing::zlib_bytes(data);
    EXPECT_TRUE(looks_gzipped(gz));
    EXPECT_FALSE(looks_gzipped(zl));
    EXPECT_EQ(inflate(gz, data.size(), "a.gz"), data);
    EXPECT_EQ(inflate(zl, data.size(), "a.z"), data);
    // One byte under the size: refused, not silently cut.
    EXPECT_NE(input_error([&] { inflate(gz, data.size() - 1, "a.gz"); }).find("exceeds"),
              std::string::npos);
    // A cut-off stream and a damaged one.
    Bytes cut(gz.begin(), gz.begin() + std::ptrdiff_t(gz.size() / 2));
    EXPECT_NE(input_error([&] { inflate(cut, data.size(), "cut.gz"); }).find("truncated"),
              std::string::npos);
    Bytes damaged = zl;
    for (std::size_t i = 10; i < 60; ++i)
        damaged[i] ^= 0x5a;
    EXPECT_NE(input_error([&] { inflate(damaged, data.size(), "bad.z"); }).find("corrupt"),
              std::string::npos);
}

TEST(Inflate, ReadsConcatenatedGzipMembers) {
    const Bytes a = testing::to_bytes("first member, ");
    const Bytes b = testing::to_bytes("second member");
    const Bytes both = testing::concat(testing::gzip_bytes(a), testing::gzip_bytes(b));
    EXPECT_EQ(inflate(both, 1000, "two.gz"), testing::concat(a, b));
}

TEST(ReadFileRange, ChecksTheOffsetAgainstTheFile) {
    testing::TempDir dir;
    testing::write_text(dir / "ten", "0123456789");
    EXPECT_EQ(read_file_range(dir / "ten", 7, 100), testing::to_bytes("789"));
    EXPECT_EQ(read_file_range(dir / "ten", 10, 100).size(), 0u);
    EXPECT_NE(input_error([&] { read_file_range(dir / "ten", 11, 1); }).find("shorter"),
              std::string::npos);
    EXPECT_NE(input_error([&] { read_file(dir / "missing"); }).find("no such file"),
              std::string::npos);
    EXPECT_EQ(read_file(dir / "ten").size(), 10u);
}

TEST(ReadPayload, RefusesLyingHeadersBeforeAllocating) {
    testing::TempDir dir;
    testing::write_bytes(dir / "small.gz", testing::gzip_bytes(Bytes(1000, 7)));
    testing::write_bytes(dir / "small.raw", Bytes(1000, 7));
    const double rss = testing::peak_rss_mib();
    // 2^31 float voxels would be 8 GiB of input and 8 GiB of output: refused from the sizes.
    Payload gz{dir / "small.gz", 0, PayloadEncoding::Compressed, 0, false};
    auto message = input_error(
        [&] { read_payload(gz, std::size_t(1) << 31, VoxelType::F32, Endian::Little, {}); });
    EXPECT_NE(message.find("can hold"), std::string::npos) << message;
    Payload raw{dir / "small.raw", 0, PayloadEncoding::Raw, 0, false};
    message = input_error(
        [&] { read_payload(raw, std::size_t(1) << 31, VoxelType::U8, Endian::Little, {}); });
    EXPECT_NE(message.find("but the file is only 1000 bytes"), std::string::npos) << message;
    // Nothing near 8 GiB was filled (memory, not time: a loaded machine made a 1 s bound flaky).
    EXPECT_LT(testing::peak_rss_mib() - rss, 256.0);
    // What is there reads fine, from the end too.
    Payload tail{dir / "small.raw", 0, PayloadEncoding::Raw, 0, true};
    EXPECT_EQ(read_payload(tail, 10, VoxelType::U8, Endian::Little, {})[9], 7.0f);
}

TEST(ReadPayload, ReportsProgressFromZeroToOne) {
    testing::TempDir dir;
    const std::size_t count = (std::size_t(1) << 20) * 3 + 5; // three full chunks and a bit
    testing::write_bytes(dir / "v.raw", Bytes(2 * count, 3));
    std::vector<double> calls;
    // In the other byte order the voxels are read chunk by chunk (not mapped).
    const Endian other = native_endian() == Endian::Little ? Endian::Big : Endian::Little;
    Payload raw{dir / "v.raw", 0, PayloadEncoding::Raw, 0, false};
    auto values =
        read_payload(raw, count, VoxelType::U16, other, [&](double f) { calls.push_back(f); });
    EXPECT_EQ(values.size(), count);
    EXPECT_FALSE(values.mapped());
    EXPECT_EQ(values[count - 1], float(0x0303));
    ASSERT_GE(calls.size(), 4u);
    EXPECT_EQ(calls.front(), 0.0);
    EXPECT_EQ(calls.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(calls.begin(), calls.end()));
}

// Raw voxels in the machine's byte order, aligned for their type, are mapped from the file
// and keep their type; the other byte order, an unaligned offset, compression, or a slope
// other than 1 are read into memory (scaled values as float).
TEST(ReadPayload, MapsRawVoxelsInTheMachinesOrder) {
    testing::TempDir dir;
    // From offset 1, little-endian uint16 0x0100 .. 0x0103; from offset 2, 0x0101, 0x0201, 0x0301.
    const Bytes bytes = {9, 0x00, 0x01, 0x01, 0x01, 0x02, 0x01, 0x03, 0x01, 9};
    testing::write_bytes(dir / "v.raw", bytes);
    const Endian native = native_endian();
    const Endian other = native == Endian::Little ? Endian::Big : Endian::Little;
    const Endian little = Endian::Little;
    Payload at1{dir / "v.raw", 1, PayloadEncoding::Raw, 0, false};
    Payload at2{dir / "v.raw", 2, PayloadEncoding::Raw, 0, false};
    const VoxelData unaligned = read_payload(at1, 4, VoxelType::U16, little, {});
    EXPECT_FALSE(unaligned.mapped());
    EXPECT_EQ(unaligned.type(), VoxelType::U16);
    EXPECT_EQ(unaligned.to_floats(), (std::vector<float>{256, 257, 258, 259}));
    const VoxelData bytes8 = read_payload(at1, 8, VoxelType::U8, other, {});
    EXPECT_TRUE(bytes8.mapped()); // one byte a voxel: any order, any offset
    EXPECT_EQ(bytes8.type(), VoxelType::U8);
    EXPECT_EQ(bytes8[1], 1.0f);
    const VoxelData aligned = read_payload(at2, 3, VoxelType::U16, native, {});
    EXPECT_TRUE(aligned.mapped());
    const VoxelData swapped = read_payload(at2, 3, VoxelType::U16, other, {});
    EXPECT_FALSE(swapped.mapped());
    EXPECT_EQ(aligned[1], float(native == little ? 0x0201 : 0x0102));
    EXPECT_EQ(swapped[1], float(native == little ? 0x0102 : 0x0201));
    EXPECT_EQ(swapped.type(), VoxelType::U16);
    const VoxelData scaled = read_payload(at2, 3, VoxelType::U16, little, {}, 2.0, 1.0);
    EXPECT_FALSE(scaled.mapped());
    EXPECT_EQ(scaled.type(), VoxelType::F32);
    EXPECT_EQ(scaled[1], float(2 * 0x0201 + 1));
    testing::write_bytes(dir / "v.gz", testing::gzip_bytes(bytes));
    Payload gz{dir / "v.gz", 0, PayloadEncoding::Compressed, 1, false};
    const VoxelData inflated = read_payload(gz, 4, VoxelType::U16, little, {});
    EXPECT_FALSE(inflated.mapped());
    EXPECT_EQ(inflated.to_floats(), (std::vector<float>{256, 257, 258, 259}));
}

} // namespace
} // namespace volfuse::io
