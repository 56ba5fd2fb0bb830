// read_payload() and its helpers: mapping, or chunked reading and conversion, so that big
// files report progress and never need more memory than the volume plus one chunk.
#include "io/voxel_payload.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "io/inflate_stream.hpp"
#include "io/mapped_file.hpp"

namespace volfuse::io {

namespace {

// Voxels converted per step: large enough to be fast, small enough for a few progress calls.
constexpr std::size_t kChunkVoxels = std::size_t(1) << 20;

std::string bytes_text(std::uint64_t n) {
    return std::to_string(n) + " bytes";
}

std::uint64_t data_file_size(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(file.string(), "no such data file");
    std::uint64_t size = std::filesystem::file_size(file, ec);
    if (ec)
        throw InputError(file.string(), "cannot read file size: " + ec.message());
    return size;
}

void report(const Progress& progress, double fraction) {
    if (progress)
        progress(fraction);
}

template <class T> T load(const std::uint8_t* p, bool swap) {
    using U = std::conditional_t<
        sizeof(T) == 1, std::uint8_t,
        std::conditional_t<sizeof(T) == 2, std::uint16_t,
                           std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
    U bits;
    std::memcpy(&bits, p, sizeof(U));
    if (swap) {
        if constexpr (sizeof(U) == 2)
            bits = __builtin_bswap16(bits);
        if constexpr (sizeof(U) == 4)
            bits = __builtin_bswap32(bits);
        if constexpr (sizeof(U) == 8)
            bits = __builtin_bswap64(bits);
    }
    T value;
    std::memcpy(&value, &bits, sizeof(T));
    return value;
}

template <class T>
void convert_typed(std::span<const std::uint8_t> bytes, bool swap, std::span<float> out,
                   const std::string& where, double slope, double intercept,
                   std::size_t first_index) {
    const std::uint8_t* p = bytes.data();
    const bool scaled = slope != 1.0 || intercept != 0.0;
    // Integers converted without scaling are always finite; everything else is checked.
    const bool check = scaled || std::is_floating_point_v<T>;
    for (std::size_t n = 0; n < out.size(); ++n, p += sizeof(T)) {
        T raw = load<T>(p, swap);
        float value = scaled ? float(double(raw) * slope + intercept) : float(raw);
        if (check && !std::isfinite(value))
            throw InputError(where, "voxel " + std::to_string(first_index + n) + " is " +
                                        std::to_string(double(raw) * slope + intercept) +
                                        "; volfuse needs finite values");
        out[n] = value;
    }
}

// Where the voxels of a raw payload start, after checking that the file holds them.
std::uint64_t raw_start(const Payload& payload, std::size_t count, VoxelType type) {
    const std::string where = payload.file.string();
    const std::uint64_t need = std::uint64_t(count) * voxel_type_size(type);
    const std::uint64_t total = data_file_size(payload.file);
    if (payload.at_end) {
        if (total < need)
            throw InputError(where, "expected " + bytes_text(need) + " of voxel data (" +
                                        std::to_string(count) + " " + voxel_type_name(type) +
                                        " voxels) at the end of the file, but the file is only " +
                                        bytes_text(total));
        return total - need;
    }
    if (payload.offset > total || total - payload.offset < need)
        throw InputError(where, "expected " + bytes_text(need) + " of voxel data (" +
                                    std::to_string(count) + " " + voxel_type_name(type) +
                                    " voxels) from offset " + std::to_string(payload.offset) +
                                    ", but the file is only " + bytes_text(total));
    return payload.offset;
}

// Fills `out` chunk by chunk: read(done, n, bytes) gives the bytes of voxels [done, done + n),
// which store(bytes, done, n) puts in place.
template <class Read, class Store>
void read_chunks(std::size_t count, std::size_t size, const Progress& progress, Read&& read,
                 Store&& store) {
    for (std::size_t done = 0; done < count;) {
        const std::size_t n = std::min(kChunkVoxels, count - done);
        store(read(done, n * size), done, n);
        done += n;
        report(progress, double(done) / double(count));
    }
}

// Reads voxels of the raw payload from `start`, as read_chunks' read does.
auto raw_chunk_reader(const Payload& payload, std::uint64_t start, std::size_t size) {
    return [&payload, start, size](std::size_t done, std::size_t bytes) {
        auto chunk = read_file_range(payload.file, start + std::uint64_t(done) * size, bytes);
        if (chunk.size() != bytes)
            throw InputError(payload.file.string(),
                             "file changed while reading: short read at offset " +
                                 std::to_string(start + std::uint64_t(done) * size));
        return chunk;
    };
}

// Reads compressed voxels, as read_chunks' read does, after checking the stream's claims.
class CompressedChunkReader {
public:
    CompressedChunkReader(const Payload& payload, std::size_t count, VoxelType type)
        : where_(payload.file.string()), count_(count), type_(type),
          compressed_(read_file_range(payload.file, payload.offset,
                                      std::numeric_limits<std::uint64_t>::max())) {
        const std::uint64_t need = std::uint64_t(count) * voxel_type_size(type);
        const std::uint64_t limit = max_inflated_size(compressed_.size());
        if (payload.inflated_skip > limit || need > limit - payload.inflated_skip)
            throw InputError(where_, "expected " + bytes_text(payload.inflated_skip + need) +
                                         " after decompression, more than the " +
                                         bytes_text(compressed_.size()) +
                                         " of compressed data from offset " +
                                         std::to_string(payload.offset) + " can hold");
        stream_ = std::make_unique<InflateStream>(compressed_, where_);
        if (stream_->skip(payload.inflated_skip) != payload.inflated_skip)
            throw InputError(where_, "compressed data ends after " +
                                         bytes_text(stream_->produced()) +
                                         ", before the voxels at decompressed offset " +
                                         std::to_string(payload.inflated_skip));
    }
    std::vector<std::uint8_t> operator()(std::size_t done, std::size_t bytes) {
        std::vector<std::uint8_t> chunk(bytes);
        const std::size_t got = stream_->read(chunk);
        if (got != bytes) {
            const std::size_t size = voxel_type_size(type_);
            throw InputError(where_, "compressed voxel data ends after " +
                                         bytes_text(std::uint64_t(done) * size + got) + " of the " +
                                         bytes_text(std::uint64_t(count_) * size) + " expected (" +
                                         std::to_string(count_) + " " + voxel_type_name(type_) +
                                         " voxels)");
        }
        return chunk;
    }

private:
    std::string where_;
    std::size_t count_;
    VoxelType type_;
    std::vector<std::uint8_t> compressed_;
    std::unique_ptr<InflateStream> stream_;
};

// The voxels of a binary payload in their own type and the machine's byte order: mapped
// from the file when they lie there as they are (raw, native order, aligned), else read.
VoxelData read_binary_typed(const Payload& payload, std::size_t count, VoxelType type, Endian order,
                            const Progress& progress) {
    const std::size_t size = voxel_type_size(type);
    const bool swap = order != native_endian() && size > 1;
    std::uint64_t start = 0;
    if (payload.encoding == PayloadEncoding::Raw) {
        start = raw_start(payload, count, type);
        if (!swap && start % size == 0) {
            auto file = MappedFile::map(payload.file, start, std::uint64_t(count) * size);
            report(progress, 1.0);
            const void* data = file->data();
            return VoxelData::view(type, data, count, std::move(file), true);
        }
    }
    // The compressed stream's claims are checked before the voxels are allocated.
    std::optional<CompressedChunkReader> inflated;
    if (payload.encoding == PayloadEncoding::Compressed)
        inflated.emplace(payload, count, type);
    return with_voxel_type(type, [&](auto tag) {
        using T = decltype(tag);
        // Reserved, then filled chunk by chunk: memory follows the voxels that arrive, so a
        // stream that ends early has taken little.
        std::vector<T> out;
        out.reserve(count);
        auto store = [&](const std::vector<std::uint8_t>& bytes, std::size_t done, std::size_t n) {
            out.resize(done + n);
            for (std::size_t v = 0; v < n; ++v)
                out[done + v] = load<T>(bytes.data() + v * size, swap);
        };
        if (inflated)
            read_chunks(count, size, progress, *inflated, store);
        else
            read_chunks(count, size, progress, raw_chunk_reader(payload, start, size), store);
        return VoxelData::owned(std::move(out));
    });
}

// The voxels of a binary payload as float, raw * slope + intercept.
std::vector<float> read_binary_floats(const Payload& payload, std::size_t count, VoxelType type,
                                      Endian order, const Progress& progress, double slope,
                                      double intercept) {
    const std::string where = payload.file.string();
    const std::size_t size = voxel_type_size(type);
    // The payload's size is checked before the voxels are allocated.
    std::optional<CompressedChunkReader> inflated;
    std::uint64_t start = 0;
    if (payload.encoding == PayloadEncoding::Compressed)
        inflated.emplace(payload, count, type);
    else
        start = raw_start(payload, count, type);
    std::vector<float> out;
    out.reserve(count); // filled chunk by chunk, as in read_binary_typed()
    auto store = [&](const std::vector<std::uint8_t>& bytes, std::size_t done, std::size_t n) {
        out.resize(done + n);
        convert_voxels_into(bytes, type, order, std::span(out).subspan(done, n), where, slope,
                            intercept, done);
    };
    if (inflated)
        read_chunks(count, size, progress, *inflated, store);
    else
        read_chunks(count, size, progress, raw_chunk_reader(payload, start, size), store);
    return out;
}

std::vector<float> read_ascii(const Payload& payload, std::size_t count, const Progress& progress,
                              double slope, double intercept) {
    const std::string where = payload.file.string();
    auto text =
        read_file_range(payload.file, payload.offset, std::numeric_limits<std::uint64_t>::max());
    // Each value needs at least one digit and one separator: refuse before allocating.
    if (count > 0 && text.size() < 2 * std::uint64_t(count) - 1)
        throw InputError(where, "expected " + std::to_string(count) + " ASCII values, but only " +
                                    bytes_text(text.size()) + " of text follow offset " +
                                    std::to_string(payload.offset));
    std::vector<float> out(count);
    const char* p = reinterpret_cast<const char*>(text.data());
    const char* end = p + text.size();
    auto is_separator = [](char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == '\f' ||
               c == '\v';
    };
    for (std::size_t n = 0; n < count; ++n) {
        while (p < end && is_separator(*p))
            ++p;
        if (p == end)
            throw InputError(where, "expected " + std::to_string(count) + " ASCII values, found " +
                                        std::to_string(n));
        double value = 0.0;
        auto [next, ec] = std::from_chars(p, end, value);
        if (ec != std::errc() || (next < end && !is_separator(*next)))
            throw InputError(where, "ASCII value " + std::to_string(n) +
                                        ": expected a number, got '" +
                                        std::string(p, std::min<std::size_t>(end - p, 20)) + "'");
        p = next;
        double scaled = value * slope + intercept;
        if (!std::isfinite(float(scaled)))
            throw InputError(where, "ASCII value " + std::to_string(n) + " is not finite");
        out[n] = float(scaled);
        if ((n + 1) % kChunkVoxels == 0)
            report(progress, double(n + 1) / double(count));
    }
    // Values after the first `count` (the later volumes of a 4-D file) are not read, as trailing
    // bytes of binary data are not.
    report(progress, 1.0);
    return out;
}

} // namespace

VoxelData read_payload(const Payload& payload, std::size_t count, VoxelType type, Endian order,
                       const Progress& progress, double slope, double intercept) {
    if (count > std::numeric_limits<std::size_t>::max() / voxel_type_size(type))
        throw InputError(payload.file.string(),
                         "voxel count " + std::to_string(count) + " does not fit in memory");
    report(progress, 0.0);
    if (payload.encoding == PayloadEncoding::Ascii)
        return read_ascii(payload, count, progress, slope, intercept);
    if (slope == 1.0 && intercept == 0.0)
        return read_binary_typed(payload, count, type, order, progress);
    return read_binary_floats(payload, count, type, order, progress, slope, intercept);
}

Volume read_payload_volume(const Payload& payload, const glm::i64vec3& dims, VoxelType type,
                           Endian order, const glm::dmat4& world_from_index,
                           const std::filesystem::path& path, const std::string& where,
                           const Progress& progress, double slope, double intercept) {
    Volume volume;
    const bool floats = payload.encoding == PayloadEncoding::Ascii || slope != 1.0 ||
                        intercept != 0.0; // read_payload's rule
    const std::size_t count =
        checked_voxel_count(dims, floats ? sizeof(float) : voxel_type_size(type), where);
    volume.values = read_payload(payload, count, type, order, sub_progress(progress, 0.0, 0.5),
                                 slope, intercept);
    volume.dims = glm::ivec3(dims);
    volume.source_type = type;
    volume.world_from_index = world_from_index;
    volume.source = path.string();
    const std::size_t bad = volume.compute_range(sub_progress(progress, 0.5, 1.0));
    if (bad < count)
        throw InputError(payload.file.string(), "voxel " + std::to_string(bad) + " is " +
                                                    std::to_string(volume.values[bad]) +
                                                    "; volfuse needs finite values");
    return volume;
}

void convert_voxels_into(std::span<const std::uint8_t> bytes, VoxelType type, Endian order,
                         std::span<float> out, const std::string& where, double slope,
                         double intercept, std::size_t first_index) {
    // Callers size `bytes` from `out`; a mismatch is our bug, not the user's file.
    if (bytes.size() < out.size() * voxel_type_size(type))
        throw std::logic_error("convert_voxels_into(): byte block smaller than the output");
    const bool swap = order != native_endian();
    with_voxel_type(type, [&](auto tag) {
        convert_typed<decltype(tag)>(bytes, swap, out, where, slope, intercept, first_index);
    });
}

std::uint64_t skip_lines(const std::filesystem::path& file, std::uint64_t offset,
                         std::uint64_t lines) {
    std::uint64_t position = offset;
    std::uint64_t remaining = lines;
    constexpr std::uint64_t kBlock = 1 << 16;
    while (remaining > 0) {
        auto block = read_file_range(file, position, kBlock);
        if (block.empty())
            throw InputError(file.string(), "'line skip' of " + std::to_string(lines) +
                                                " lines passes the end of the file");
        for (std::size_t i = 0; i < block.size() && remaining > 0; ++i) {
            ++position;
            if (block[i] == '\n')
                --remaining;
        }
    }
    return position;
}

Progress sub_progress(const Progress& outer, double lo, double hi) {
    if (!outer)
        return {};
    return [outer, lo, hi](double f) { outer(lo + f * (hi - lo)); };
}

} // namespace volfuse::io
