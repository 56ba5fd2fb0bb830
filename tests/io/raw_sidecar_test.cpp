// Tests of raw voxel files with a JSON sidecar: both sidecar names, types and byte orders,
// spacing/origin or a full matrix, and the errors for unknown keys and bad values.
#include <gtest/gtest.h>

#include <volfuse/error.hpp>

#include "io/raw_sidecar.hpp"
#include "io/readers.hpp"
#include "io_test_files.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;

using testing::input_error;

TEST(RawSidecar, BesideTheRawFileWithSpacingAndOrigin) {
    testing::TempDir dir;
    Bytes data(4, 0xaa); // offset bytes
    for (int n = 0; n < 6; ++n)
        testing::put(data, float(n) * 0.5f - 1.0f, Endian::Big);
    testing::write_bytes(dir / "v.raw", data);
    testing::write_text(dir / "v.raw.json",
                        R"({"dims": [3, 2, 1], "type": "float32", "endian": "big", "offset": 4,
                            "spacing": [0.5, 2, 3], "origin": [-1, 0, 7]})");
    const Volume v = read_raw_sidecar(dir / "v.raw", {});
    EXPECT_EQ(v.dims, glm::ivec3(3, 2, 1));
    EXPECT_EQ(v.source_type, VoxelType::F32);
    EXPECT_EQ(v.values.to_floats(), (std::vector<float>{-1.0f, -0.5f, 0.0f, 0.5f, 1.0f, 1.5f}));
    EXPECT_EQ(v.min_value, -1.0f);
    EXPECT_EQ(v.max_value, 1.5f);
    EXPECT_EQ(v.spacing(), glm::dvec3(0.5, 2, 3));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(-1, 0, 7, 1));
    EXPECT_EQ(v.source, (dir / "v.raw").string());
}

TEST(RawSidecar, StemJsonAndColumnMajorMatrix) {
    testing::TempDir dir;
    Bytes data;
    for (int n = 0; n < 8; ++n)
        testing::put(data, std::uint16_t(60000 + n), Endian::Little);
    testing::write_bytes(dir / "w.bin", data);
    // Columns: i -> (0, 2, 0), j -> (-1, 0, 0), k -> (0, 0, 4), origin (5, 6, 7).
    testing::write_text(dir / "w.json", R"({"dims": [2, 2, 2], "type": "uint16",
        "world_from_index": [0, 2, 0, 0,  -1, 0, 0, 0,  0, 0, 4, 0,  5, 6, 7, 1]})");
    const Volume v = read_raw_sidecar(dir / "w.bin", {});
    EXPECT_EQ(v.at(1, 1, 1), 60007.0f);
    EXPECT_EQ(v.source_type, VoxelType::U16);
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0, 2, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(-1, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(5, 6, 7, 1));
}

TEST(RawSidecar, ErrorsNameTheKey) {
    auto error = [](const std::string& json) {
        return input_error([&] { parse_raw_sidecar(json, "s.json"); });
    };
    auto message = error(R"({"dims": [2, 2, 2], "type": "uint8", "spacin": [1, 1, 1]})");
    EXPECT_NE(message.find("s.json: spacin: unknown key"), std::string::npos) << message;
    EXPECT_NE(error(R"({"type": "uint8"})").find("dims: required"), std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 0, 2], "type": "uint8"})").find("dims[1]"), std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2], "type": "int64"})").find("type: expected"),
              std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2], "type": "uint8", "endian": "middle"})").find("endian"),
              std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2], "type": "uint8", "spacing": [1, 1]})")
                  .find("spacing: expected an array of 3 numbers"),
              std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2], "type": "uint8", "offset": -1})").find("offset"),
              std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2], "type": "uint8", "origin": [0, 0, 0],
                        "world_from_index": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})")
                  .find("not both"),
              std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2], "type": "uint8",
                        "world_from_index": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]})")
                  .find("singular"),
              std::string::npos);
    EXPECT_NE(error(R"({"dims": [2, 2, 2],)").find("invalid JSON"), std::string::npos);
    EXPECT_NE(error(R"([1, 2])").find("expected a JSON object"), std::string::npos);
    // Found by fuzz_raw_sidecar: a number past the doubles' range escaped as nlohmann's
    // out_of_range (error 406) instead of an InputError.
    message = error(R"({"dims": [2, 2, 2], "type": "uint8", "offset": 7777E77777})");
    EXPECT_EQ(message.rfind("s.json: invalid JSON: ", 0), 0u) << message;
    EXPECT_NE(message.find("7777E77777"), std::string::npos) << message;
}

// Found in the audit of issue 14 item 4: messages showed the value found with nlohmann's dump(),
// which recurses once per level (a sidecar nested 300000 levels deep overflowed the stack) and
// copies the whole value. They now show a scalar, a string's first 40 bytes or a size.
TEST(RawSidecar, MessagesShowAValueBrieflyHoweverDeepOrLong) {
    auto error = [](const std::string& json) {
        return input_error([&] { parse_raw_sidecar(json, "s.json"); });
    };
    const std::size_t depth = 300000;
    auto message = error(R"({"dims": )" + std::string(depth, '[') + std::string(depth, ']') +
                         R"(, "type": "uint8"})");
    EXPECT_EQ(message, "s.json: dims: expected [nx, ny, nz] or [nx, ny], got an array of length 1");
    message = error(R"({"dims": [2, 2, 2], "type": ")" + std::string(1 << 20, 'x') + "\"}");
    EXPECT_NE(message.find("got \"" + std::string(40, 'x') + "\"..."), std::string::npos);
    EXPECT_LT(message.size(), 200u) << message;
    message = error(R"({"dims": [2, 2, 2], "type": {"a": 1, "b": 2}})");
    EXPECT_NE(message.find("got an object with 2 keys"), std::string::npos) << message;
    // A character cut in two by the 40 bytes shows as U+FFFD, not as an exception.
    message = error(R"({"dims": [2, 2, 2], "type": ")" + std::string(39, 'x') + "\u00e9\"}");
    EXPECT_NE(message.find(std::string(39, 'x') + "\xEF\xBF\xBD\"..."), std::string::npos)
        << message;
}

TEST(RawSidecar, MissingSidecarAndShortData) {
    testing::TempDir dir;
    testing::write_bytes(dir / "n.raw", Bytes(7, 0));
    auto message = input_error([&] { read_raw_sidecar(dir / "n.raw", {}); });
    EXPECT_NE(message.find("no JSON sidecar"), std::string::npos) << message;
    testing::write_text(dir / "n.json", R"({"dims": [2, 2, 2], "type": "uint8"})");
    message = input_error([&] { read_raw_sidecar(dir / "n.raw", {}); });
    EXPECT_NE(message.find("expected 8 bytes of voxel data"), std::string::npos) << message;
    testing::write_text(dir / "n.json", R"({"dims": [100000, 100000, 100000], "type": "uint8"})");
    message = input_error([&] { read_raw_sidecar(dir / "n.raw", {}); });
    EXPECT_NE(message.find("more than this machine's memory"), std::string::npos) << message;
}

} // namespace
} // namespace volfuse::io
