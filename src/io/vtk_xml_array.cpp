// VTK XML DataArray payloads: see vtk_xml_array.hpp. The binary layout (VTK's
// vtkXMLDataParser): uncompressed, one header word holding the byte count, then the bytes;
// compressed, the words [blocks, block size, last block size (0: full), compressed size of each
// block], then the zlib blocks back to back. A word is UInt32 or UInt64 in the file's byte order.
#include "vtk_xml_array.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <limits>

#include "io/mesh/mesh_common.hpp"

namespace volfuse::io {
namespace {

constexpr std::size_t kProgressEvery = std::size_t(1) << 20; // values between progress calls

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// 0..63 for a base64 character, -1 for anything else.
int base64_value(char c) {
    if (c >= 'A' && c <= 'Z')
        return c - 'A';
    if (c >= 'a' && c <= 'z')
        return c - 'a' + 26;
    if (c >= '0' && c <= '9')
        return c - '0' + 52;
    if (c == '+')
        return 62;
    if (c == '/')
        return 63;
    return -1;
}

std::string bytes_of(std::size_t count, VoxelType type) {
    return std::to_string(count) + " voxels of " + voxel_type_name(type) + " = " +
           std::to_string(count * voxel_type_size(type)) + " bytes";
}

} // namespace

std::optional<VoxelType> vtk_xml_type(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, VoxelType>, 8> kTypes{{
        {"Int8", VoxelType::I8},
        {"UInt8", VoxelType::U8},
        {"Int16", VoxelType::I16},
        {"UInt16", VoxelType::U16},
        {"Int32", VoxelType::I32},
        {"UInt32", VoxelType::U32},
        {"Float32", VoxelType::F32},
        {"Float64", VoxelType::F64},
    }};
    for (const auto& [vtk_name, type] : kTypes)
        if (vtk_name == name)
            return type;
    return std::nullopt;
}

std::vector<float> decode_vtk_ascii(std::string_view text, std::size_t count,
                                    const std::string& where, const Progress& progress) {
    std::vector<float> values;
    values.reserve(count);
    std::size_t pos = 0;
    while (true) {
        while (pos < text.size() && is_space(text[pos]))
            ++pos;
        if (pos >= text.size())
            break;
        std::size_t stop = pos;
        while (stop < text.size() && !is_space(text[stop]))
            ++stop;
        const std::string_view token = text.substr(pos, stop - pos);
        if (values.size() == count)
            throw InputError(where, "more than the expected " + std::to_string(count) +
                                        " values (next is '" + std::string(token.substr(0, 32)) +
                                        "')");
        double value = 0.0;
        const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (error != std::errc() || end != token.data() + token.size())
            throw InputError(where, "value " + std::to_string(values.size()) +
                                        ": expected a number, found '" +
                                        std::string(token.substr(0, 32)) + "'");
        values.push_back(float(value));
        if (progress && values.size() % kProgressEvery == 0)
            progress(double(values.size()) / double(count));
        pos = stop;
    }
    if (values.size() != count)
        throw InputError(where, "expected " + std::to_string(count) + " values, found " +
                                    std::to_string(values.size()));
    return values;
}

std::vector<std::uint8_t> decode_base64(std::string_view text, std::size_t max_bytes,
                                        const std::string& where) {
    std::vector<std::uint8_t> out;
    out.reserve(std::min(max_bytes, text.size() / 4 * 3 + 3));
    std::uint32_t bits = 0;
    int bit_count = 0;
    for (std::size_t i = 0; i < text.size() && out.size() < max_bytes; ++i) {
        const char c = text[i];
        if (c == '<')
            break;
        if (is_space(c))
            continue;
        if (c == '=') { // ends this run: the bits left over are padding
            bits = 0;
            bit_count = 0;
            continue;
        }
        const int value = base64_value(c);
        if (value < 0)
            throw InputError(where, "base64 data: unexpected character '" + std::string(1, c) +
                                        "' at character " + std::to_string(i));
        bits = (bits << 6) | std::uint32_t(value);
        bit_count += 6;
        if (bit_count >= 8) {
            bit_count -= 8;
            out.push_back(std::uint8_t((bits >> bit_count) & 0xFF));
            bits &= (1u << bit_count) - 1;
        }
    }
    return out;
}

std::vector<float> decode_vtk_binary(std::span<const std::uint8_t> payload, VoxelType type,
                                     std::size_t count, const VtkBinaryLayout& layout,
                                     const std::string& where, const Progress& progress) {
    const std::uint64_t expected = std::uint64_t(count) * voxel_type_size(type);
    ByteReader reader(payload, where, layout.byte_order);
    auto word = [&]() -> std::uint64_t {
        return layout.header_uint64 ? reader.u64() : reader.u32();
    };

    if (!layout.zlib) {
        const std::uint64_t size = word();
        if (size != expected)
            throw InputError(where, "the data header says " + std::to_string(size) +
                                        " bytes, the extent needs " + bytes_of(count, type));
        return convert_voxels(reader.take(std::size_t(size)), type, layout.byte_order, count,
                              where);
    }

    const std::uint64_t blocks = word();
    const std::uint64_t block_size = word();
    const std::uint64_t last_partial = word();
    if (blocks == 0 || block_size == 0)
        throw InputError(where, "the compression header names " + std::to_string(blocks) +
                                    " blocks of " + std::to_string(block_size) +
                                    " bytes; the extent needs " + bytes_of(count, type));
    if (last_partial > block_size)
        throw InputError(where, "the compression header's last block (" +
                                    std::to_string(last_partial) +
                                    " bytes) is larger than its block size (" +
                                    std::to_string(block_size) + ")");
    const std::uint64_t last_size = last_partial != 0 ? last_partial : block_size;
    // (blocks - 1) * block_size + last_size == expected, tested without overflow (expected is
    // far below 2^63, the caller checked the voxel count).
    if (blocks - 1 > expected / block_size || (blocks - 1) * block_size + last_size != expected)
        throw InputError(where, "the compression header describes " + std::to_string(blocks) +
                                    " blocks of " + std::to_string(block_size) + " bytes (last " +
                                    std::to_string(last_size) + "); the extent needs " +
                                    bytes_of(count, type));

    // One size word a block must follow before the sizes are allocated (blocks of 1 byte over
    // a 64 MB extent would otherwise take 512 MB for a file of a few hundred bytes).
    std::vector<std::uint64_t> compressed_sizes(
        checked_count(std::int64_t(blocks), layout.header_uint64 ? 8 : 4, reader.remaining(), where,
                      "compressed block sizes in the compression header"));
    for (std::uint64_t& size : compressed_sizes)
        size = word();

    std::vector<std::uint8_t> raw;
    raw.reserve(std::size_t(expected));
    for (std::size_t b = 0; b < compressed_sizes.size(); ++b) {
        const std::uint64_t want = b + 1 == compressed_sizes.size() ? last_size : block_size;
        if (compressed_sizes[b] > reader.remaining())
            throw InputError(where, "compressed block " + std::to_string(b) + " of " +
                                        std::to_string(blocks) + " needs " +
                                        std::to_string(compressed_sizes[b]) + " bytes, " +
                                        std::to_string(reader.remaining()) + " remain");
        const std::vector<std::uint8_t> block =
            inflate(reader.take(std::size_t(compressed_sizes[b])), std::size_t(want),
                    where + ": block " + std::to_string(b));
        if (block.size() != want)
            throw InputError(where, "compressed block " + std::to_string(b) + " inflates to " +
                                        std::to_string(block.size()) + " bytes, the header says " +
                                        std::to_string(want));
        raw.insert(raw.end(), block.begin(), block.end());
        if (progress)
            progress(double(b + 1) / double(compressed_sizes.size()));
    }
    return convert_voxels(raw, type, layout.byte_order, count, where);
}

} // namespace volfuse::io
