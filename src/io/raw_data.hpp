// Shared helpers of the volume readers: bounded reading of untrusted bytes,
// gzip inflation with a size cap, and conversion of typed voxel buffers to float.
// Nothing here trusts its input: every size is checked before it is used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <volfuse/error.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::io {

enum class Endian { Little, Big };
Endian native_endian();

// The whole file; throws InputError(path, ...) when it cannot be read or is larger than
// max_input_bytes() (check_input_bytes).
std::vector<std::uint8_t> read_file(const std::filesystem::path& path);
// At most `max_bytes` of the file starting at `offset`; throws when the file is shorter than
// offset (but returns fewer bytes when it ends early: callers check the size they need).
std::vector<std::uint8_t> read_file_range(const std::filesystem::path& path, std::uint64_t offset,
                                          std::uint64_t max_bytes);

// Inflates gzip or zlib data (auto-detected). Throws InputError(where, ...) on corrupt data or when
// the output would exceed `max_output` bytes.
std::vector<std::uint8_t> inflate(std::span<const std::uint8_t> compressed, std::size_t max_output,
                                  const std::string& where);
bool looks_gzipped(std::span<const std::uint8_t> bytes);

// What max_input_bytes() stands for, in messages: "this machine's memory (15.6 GiB)", or "the
// limit VOLFUSE_MAX_INPUT_BYTES sets (256.0 MiB)".
std::string input_limit_text();
// Throws InputError(where, "WHAT of N bytes (...) would take more than LIMIT") when `bytes` is
// more than max_input_bytes(). Call before allocating by a size taken from a file.
void check_input_bytes(std::uint64_t bytes, const std::string& where, const std::string& what);

// Throws InputError(where, ...) unless every dimension is >= 1 and the voxel count fits in
// max_voxel_count(bytes_per_voxel) ("dimensions X x Y x Z need N GiB, more than LIMIT"). Call
// before allocating.
std::size_t checked_voxel_count(const glm::i64vec3& dims, std::size_t bytes_per_voxel,
                                const std::string& where);

// Converts `count` voxels of `type` in `byte_order` from `bytes` (which must hold at least
// count * voxel_type_size(type) bytes, else InputError saying how many were expected and found)
// into floats. Applies value = raw * slope + intercept.
std::vector<float> convert_voxels(std::span<const std::uint8_t> bytes, VoxelType type,
                                  Endian byte_order, std::size_t count, const std::string& where,
                                  double slope = 1.0, double intercept = 0.0);

// A cursor over untrusted bytes; every read checks the remaining length and throws
// InputError(where, "truncated ...") instead of reading past the end.
class ByteReader {
public:
    ByteReader(std::span<const std::uint8_t> bytes, std::string where, Endian order)
        : bytes_(bytes), where_(std::move(where)), order_(order) {}
    std::size_t offset() const { return offset_; }
    std::size_t remaining() const { return bytes_.size() - offset_; }
    void seek(std::size_t offset);
    void skip(std::size_t n);
    std::span<const std::uint8_t> take(std::size_t n);
    std::uint8_t u8();
    std::uint16_t u16();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int16_t i16() { return std::int16_t(u16()); }
    std::int32_t i32() { return std::int32_t(u32()); }
    std::int64_t i64() { return std::int64_t(u64()); }
    float f32();
    double f64();
    void set_order(Endian order) { order_ = order; }
    const std::string& where() const { return where_; }

private:
    std::span<const std::uint8_t> bytes_;
    std::string where_;
    Endian order_;
    std::size_t offset_ = 0;
};

} // namespace volfuse::io
