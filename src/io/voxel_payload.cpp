// read_payload() and its helpers: chunked reading and conversion so that big files report
// progress and never need more memory than the float volume plus one chunk.
#include "io/voxel_payload.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "io/inflate_stream.hpp"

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

std::vector<float> read_raw(const Payload& payload, std::size_t count, VoxelType type, Endian order,
                            const Progress& progress, double slope, double intercept) {
    const std::string where = payload.file.string();
    const std::size_t size = voxel_type_size(type);
    const std::uint64_t need = std::uint64_t(count) * size;
    const std::uint64_t total = data_file_size(payload.file);
    std::uint64_t start = payload.offset;
    if (payload.at_end) {
        if (total < need)
            throw InputError(where, "expected " + bytes_text(need) + " of voxel data (" +
                                        std::to_string(count) + " " + voxel_type_name(type) +
                                        " voxels) at the end of the file, but the file is only " +
                                        bytes_text(total));
        start = total - need;
    } else if (start > total || total - start < need) {
        throw InputError(where, "expected " + bytes_text(need) + " of voxel data (" +
                                    std::to_string(count) + " " + voxel_type_name(type) +
                                    " voxels) from offset " + std::to_string(start) +
                                    ", but the file is only " + bytes_text(total));
    }
    std::vector<float> out(count);
    for (std::size_t done = 0; done < count;) {
        std::size_t n = std::min(kChunkVoxels, count - done);
        auto bytes = read_file_range(payload.file, start + std::uint64_t(done) * size,
                                     std::uint64_t(n) * size);
        if (bytes.size() != n * size)
            throw InputError(where, "file changed while reading: short read at offset " +
                                        std::to_string(start + std::uint64_t(done) * size));
        convert_voxels_into(bytes, type, order, std::span(out).subspan(done, n), where, slope,
                            intercept, done);
        done += n;
        report(progress, double(done) / double(count));
    }
    return out;
}

std::vector<float> read_compressed(const Payload& payload, std::size_t count, VoxelType type,
                                   Endian order, const Progress& progress, double slope,
                                   double intercept) {
    const std::string where = payload.file.string();
    const std::size_t size = voxel_type_size(type);
    const std::uint64_t need = std::uint64_t(count) * size;
    auto compressed =
        read_file_range(payload.file, payload.offset, std::numeric_limits<std::uint64_t>::max());
    const std::uint64_t limit = max_inflated_size(compressed.size());
    if (payload.inflated_skip > limit || need > limit - payload.inflated_skip)
        throw InputError(where, "expected " + bytes_text(payload.inflated_skip + need) +
                                    " after decompression, more than the " +
                                    bytes_text(compressed.size()) +
                                    " of compressed data from offset " +
                                    std::to_string(payload.offset) + " can hold");
    InflateStream stream(compressed, where);
    if (stream.skip(payload.inflated_skip) != payload.inflated_skip)
        throw InputError(where, "compressed data ends after " + bytes_text(stream.produced()) +
                                    ", before the voxels at decompressed offset " +
                                    std::to_string(payload.inflated_skip));
    std::vector<float> out(count);
    std::vector<std::uint8_t> chunk(std::min(kChunkVoxels, count) * size);
    for (std::size_t done = 0; done < count;) {
        std::size_t n = std::min(kChunkVoxels, count - done);
        std::size_t got = stream.read(std::span(chunk.data(), n * size));
        if (got != n * size)
            throw InputError(where, "compressed voxel data ends after " +
                                        bytes_text(std::uint64_t(done) * size + got) + " of the " +
                                        bytes_text(need) + " expected (" + std::to_string(count) +
                                        " " + voxel_type_name(type) + " voxels)");
        convert_voxels_into(std::span(chunk.data(), got), type, order,
                            std::span(out).subspan(done, n), where, slope, intercept, done);
        done += n;
        report(progress, double(done) / double(count));
    }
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

std::vector<float> read_payload(const Payload& payload, std::size_t count, VoxelType type,
                                Endian order, const Progress& progress, double slope,
                                double intercept) {
    if (count > std::numeric_limits<std::size_t>::max() / voxel_type_size(type))
        throw InputError(payload.file.string(),
                         "voxel count " + std::to_string(count) + " does not fit in memory");
    report(progress, 0.0);
    switch (payload.encoding) {
    case PayloadEncoding::Raw:
        return read_raw(payload, count, type, order, progress, slope, intercept);
    case PayloadEncoding::Compressed:
        return read_compressed(payload, count, type, order, progress, slope, intercept);
    case PayloadEncoding::Ascii:
        return read_ascii(payload, count, progress, slope, intercept);
    }
    return {};
}

Volume read_payload_volume(const Payload& payload, const glm::i64vec3& dims, VoxelType type,
                           Endian order, const glm::dmat4& world_from_index,
                           const std::filesystem::path& path, const std::string& where,
                           const Progress& progress) {
    Volume volume;
    const std::size_t count = checked_voxel_count(dims, voxel_type_size(type), where);
    volume.values = read_payload(payload, count, type, order, progress);
    volume.dims = glm::ivec3(dims);
    volume.source_type = type;
    volume.world_from_index = world_from_index;
    volume.source = path.string();
    volume.compute_range();
    return volume;
}

void convert_voxels_into(std::span<const std::uint8_t> bytes, VoxelType type, Endian order,
                         std::span<float> out, const std::string& where, double slope,
                         double intercept, std::size_t first_index) {
    // Callers size `bytes` from `out`; a mismatch is our bug, not the user's file.
    if (bytes.size() < out.size() * voxel_type_size(type))
        throw std::logic_error("convert_voxels_into(): byte block smaller than the output");
    const bool swap = order != native_endian();
    auto run = [&](auto tag) {
        convert_typed<decltype(tag)>(bytes, swap, out, where, slope, intercept, first_index);
    };
    switch (type) {
    case VoxelType::U8:
        return run(std::uint8_t{});
    case VoxelType::I8:
        return run(std::int8_t{});
    case VoxelType::U16:
        return run(std::uint16_t{});
    case VoxelType::I16:
        return run(std::int16_t{});
    case VoxelType::U32:
        return run(std::uint32_t{});
    case VoxelType::I32:
        return run(std::int32_t{});
    case VoxelType::F32:
        return run(float{});
    case VoxelType::F64:
        return run(double{});
    }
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
