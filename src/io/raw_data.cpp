// Implementation of the readers' shared byte helpers (raw_data.hpp): file reading with sizes
// checked against the file, inflation with an output cap, voxel counts checked before any
// allocation, and the bounds-checked ByteReader.
#include "io/raw_data.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>
#include <unistd.h>

#include <volfuse/io.hpp>

#include "io/inflate_stream.hpp"
#include "io/voxel_payload.hpp"

namespace volfuse::io {

namespace {

std::uint64_t file_size_or_throw(const std::filesystem::path& path) {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status))
        throw InputError(path.string(), "no such file");
    if (std::filesystem::is_directory(status))
        throw InputError(path.string(), "is a directory, expected a file");
    std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec)
        throw InputError(path.string(), "cannot read file size: " + ec.message());
    return size;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path, std::uint64_t offset,
                                     std::uint64_t count) {
    check_input_bytes(count, path.string(), offset == 0 ? "reading the file" : "reading a part");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path.string(), "cannot open file");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
    in.seekg(std::streamoff(offset));
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(count));
    if (std::uint64_t(in.gcount()) != count)
        throw InputError(path.string(), "read error after " + std::to_string(in.gcount()) + " of " +
                                            std::to_string(count) + " bytes at offset " +
                                            std::to_string(offset));
    return bytes;
}

} // namespace

Endian native_endian() {
    return std::endian::native == std::endian::big ? Endian::Big : Endian::Little;
}

std::vector<std::uint8_t> read_file(const std::filesystem::path& path) {
    return read_bytes(path, 0, file_size_or_throw(path));
}

std::vector<std::uint8_t> read_file_range(const std::filesystem::path& path, std::uint64_t offset,
                                          std::uint64_t max_bytes) {
    std::uint64_t size = file_size_or_throw(path);
    if (offset > size)
        throw InputError(path.string(), "file is " + std::to_string(size) +
                                            " bytes, shorter than the offset " +
                                            std::to_string(offset) + " where data should start");
    return read_bytes(path, offset, std::min(max_bytes, size - offset));
}

std::vector<std::uint8_t> inflate(std::span<const std::uint8_t> compressed, std::size_t max_output,
                                  const std::string& where) {
    InflateStream stream(compressed, where);
    std::vector<std::uint8_t> out;
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    while (true) {
        std::size_t old_size = out.size();
        // Grows by what arrives, so a lying header cannot make us allocate up front.
        // One byte past the cap is asked for, to detect output beyond it.
        std::size_t room = max_output - old_size; // old_size <= max_output, checked below
        std::size_t want = room >= kChunk ? kChunk : room + 1;
        out.resize(old_size + want);
        std::size_t got = stream.read(std::span(out.data() + old_size, want));
        out.resize(old_size + got);
        if (out.size() > max_output)
            throw InputError(where, "decompressed data exceeds the expected " +
                                        std::to_string(max_output) + " bytes");
        if (got < want)
            break;
    }
    if (stream.truncated())
        throw InputError(where, "compressed data is truncated (ends after " +
                                    std::to_string(out.size()) + " decompressed bytes)");
    return out;
}

} // namespace volfuse::io

namespace volfuse {

namespace {

std::uint64_t physical_memory_bytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page)
                                 : std::uint64_t(8) << 30; // unknown: assume 8 GiB
}

// VOLFUSE_MAX_INPUT_BYTES (a developer switch, as VOLFUSE_MAX_ATLAS_BYTES), read at each use; 0
// when unset. scripts/fuzz sets it below libFuzzer's memory limit, so that what a file may
// rightly claim but the run cannot hold is refused instead of allocated.
std::uint64_t switch_bytes() {
    const char* text = std::getenv("VOLFUSE_MAX_INPUT_BYTES");
    if (!text)
        return 0;
    const std::string_view value(text);
    std::uint64_t bytes = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), bytes);
    if (error != std::errc() || end != value.data() + value.size() || bytes == 0)
        throw InputError("VOLFUSE_MAX_INPUT_BYTES", "expected a whole number of bytes > 0, got '" +
                                                        std::string(value.substr(0, 40)) + "'");
    return bytes;
}

} // namespace

std::uint64_t max_input_bytes() {
    const std::uint64_t asked = switch_bytes();
    const std::uint64_t physical = physical_memory_bytes();
    return asked > 0 ? std::min(asked, physical) : physical;
}

std::size_t max_voxel_count(std::size_t bytes_per_voxel) {
    return std::size_t(max_input_bytes() / std::max<std::size_t>(bytes_per_voxel, 1));
}

} // namespace volfuse

namespace volfuse::io {

namespace {

// "12.3 GiB", or "256.0 MiB" below a GiB.
std::string bytes_in_gib(double bytes) {
    char text[32];
    if (bytes >= double(1 << 30))
        std::snprintf(text, sizeof text, "%.1f GiB", bytes / double(1 << 30));
    else
        std::snprintf(text, sizeof text, "%.1f MiB", bytes / double(1 << 20));
    return text;
}

} // namespace

std::string input_limit_text() {
    const std::uint64_t limit = max_input_bytes();
    return (limit < physical_memory_bytes() ? "the limit VOLFUSE_MAX_INPUT_BYTES sets ("
                                            : "this machine's memory (") +
           bytes_in_gib(double(limit)) + ")";
}

void check_input_bytes(std::uint64_t bytes, const std::string& where, const std::string& what) {
    if (bytes > max_input_bytes())
        throw InputError(where, what + " of " + std::to_string(bytes) + " bytes (" +
                                    bytes_in_gib(double(bytes)) + ") would take more than " +
                                    input_limit_text());
}

bool looks_gzipped(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b;
}

std::size_t checked_voxel_count(const glm::i64vec3& dims, std::size_t bytes_per_voxel,
                                const std::string& where) {
    auto dims_text = [&] {
        return std::to_string(dims.x) + " x " + std::to_string(dims.y) + " x " +
               std::to_string(dims.z);
    };
    for (int a = 0; a < 3; ++a) {
        if (dims[a] < 1)
            throw InputError(where, "dimensions " + dims_text() + ": every size must be >= 1");
        if (dims[a] > std::int64_t(INT_MAX))
            throw InputError(where, "dimensions " + dims_text() + ": a size exceeds " +
                                        std::to_string(INT_MAX));
    }
    // Each factor is <= 2^31 and the limit below 2^62, so the products are checked before
    // they can overflow 64 bits.
    const std::uint64_t limit = max_voxel_count(bytes_per_voxel);
    std::uint64_t count = std::uint64_t(dims.x) * std::uint64_t(dims.y);
    if (count > limit || count * std::uint64_t(dims.z) > limit)
        throw InputError(where,
                         "dimensions " + dims_text() + " need " +
                             bytes_in_gib(double(dims.x) * double(dims.y) * double(dims.z) *
                                          double(std::max<std::size_t>(bytes_per_voxel, 1))) +
                             ", more than " + input_limit_text());
    count *= std::uint64_t(dims.z);
    if (bytes_per_voxel != 0 && count > std::numeric_limits<std::size_t>::max() / bytes_per_voxel)
        throw InputError(where, "dimensions " + dims_text() + " do not fit in memory");
    return static_cast<std::size_t>(count);
}

std::vector<float> convert_voxels(std::span<const std::uint8_t> bytes, VoxelType type,
                                  Endian byte_order, std::size_t count, const std::string& where,
                                  double slope, double intercept) {
    std::size_t size = voxel_type_size(type);
    if (count > std::numeric_limits<std::size_t>::max() / size || bytes.size() < count * size)
        throw InputError(where, "expected " + std::to_string(count) + " " + voxel_type_name(type) +
                                    " voxels (" + std::to_string(count * size) + " bytes), found " +
                                    std::to_string(bytes.size()) + " bytes");
    std::vector<float> out(count);
    convert_voxels_into(bytes.first(count * size), type, byte_order, out, where, slope, intercept);
    return out;
}

void ByteReader::seek(std::size_t offset) {
    if (offset > bytes_.size())
        throw InputError(where_, "truncated: needs offset " + std::to_string(offset) +
                                     " but has only " + std::to_string(bytes_.size()) + " bytes");
    offset_ = offset;
}

void ByteReader::skip(std::size_t n) {
    if (n > remaining())
        throw InputError(where_, "truncated: expected " + std::to_string(n) +
                                     " more bytes at offset " + std::to_string(offset_) +
                                     ", only " + std::to_string(remaining()) + " remain");
    offset_ += n;
}

std::span<const std::uint8_t> ByteReader::take(std::size_t n) {
    std::size_t start = offset_;
    skip(n);
    return bytes_.subspan(start, n);
}

std::uint8_t ByteReader::u8() {
    return take(1)[0];
}

std::uint16_t ByteReader::u16() {
    auto b = take(2);
    return order_ == Endian::Little ? std::uint16_t(b[0] | (b[1] << 8))
                                    : std::uint16_t(b[1] | (b[0] << 8));
}

std::uint32_t ByteReader::u32() {
    auto b = take(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
        int shift = order_ == Endian::Little ? 8 * i : 8 * (3 - i);
        v |= std::uint32_t(b[i]) << shift;
    }
    return v;
}

std::uint64_t ByteReader::u64() {
    auto b = take(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) {
        int shift = order_ == Endian::Little ? 8 * i : 8 * (7 - i);
        v |= std::uint64_t(b[i]) << shift;
    }
    return v;
}

float ByteReader::f32() {
    return std::bit_cast<float>(u32());
}

double ByteReader::f64() {
    return std::bit_cast<double>(u64());
}

} // namespace volfuse::io
