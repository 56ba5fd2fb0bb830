// Reading the voxel block of a file once its header has been parsed: where the bytes lie (an
// offset into a file, possibly gzip/zlib compressed, possibly the last bytes of the file), how
// many are needed, and their conversion to float with progress reports. Shared by the NIfTI,
// NRRD, MetaImage, INRIMAGE-4 and raw readers so that every size check lives in one place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

#include "io/raw_data.hpp"

namespace volfuse::io {

enum class PayloadEncoding {
    Raw,        // the voxels as stored bytes
    Compressed, // a gzip or zlib stream (auto-detected) that inflates to the voxels
    Ascii,      // decimal numbers separated by white space or commas
};

// Where a file's voxel block lies and how it is stored.
struct Payload {
    std::filesystem::path file; // the file holding the voxels
    std::uint64_t offset = 0;   // bytes of `file` before the (possibly compressed) block
    PayloadEncoding encoding = PayloadEncoding::Raw;
    std::uint64_t inflated_skip = 0; // Compressed: decompressed bytes dropped before the voxels
    bool at_end = false;             // Raw: the voxels are the last bytes of `file` (offset unused)
};

// Reads `count` voxels of `type` stored in `order` from `payload`. With slope 1 and
// intercept 0 binary voxels keep their type, in the machine's byte order: mapped from the
// file (MappedFile) when the payload is raw, in that order and aligned for the type, else
// read. Otherwise, and for ASCII payloads, they become float, raw * slope + intercept.
// Refuses (InputError naming payload.file, the bytes expected and found) before allocating
// when the file cannot hold that many voxels. Progress goes from 0 to 1 in a few steps;
// `progress` may be empty.
VoxelData read_payload(const Payload& payload, std::size_t count, VoxelType type, Endian order,
                       const Progress& progress, double slope = 1.0, double intercept = 0.0);

// The whole Volume of a parsed header: checks `dims` (checked_voxel_count, naming `where`),
// reads the voxels of `payload` as read_payload() does and fills dims, source_type,
// world_from_index (index -> RAS world, as given), source (`path`) and the range; refuses a
// voxel that is not finite.
Volume read_payload_volume(const Payload& payload, const glm::i64vec3& dims, VoxelType type,
                           Endian order, const glm::dmat4& world_from_index,
                           const std::filesystem::path& path, const std::string& where,
                           const Progress& progress, double slope = 1.0, double intercept = 0.0);

// Converts out.size() voxels from `bytes` (which must hold out.size() * voxel_type_size(type)
// bytes) into `out`, as convert_voxels() does. Throws InputError(where, "voxel N ...") when a
// value is not finite (NaN or infinity, which no transfer function can classify); N counts
// from `first_index`, the position of out[0] in the whole volume.
void convert_voxels_into(std::span<const std::uint8_t> bytes, VoxelType type, Endian order,
                         std::span<float> out, const std::string& where, double slope,
                         double intercept, std::size_t first_index = 0);

// The offset just past `lines` newline characters counted from `offset` in `file` (NRRD
// "line skip"); throws InputError when the file ends first.
std::uint64_t skip_lines(const std::filesystem::path& file, std::uint64_t offset,
                         std::uint64_t lines);

// A Progress reporting fraction f of the sub-task as lo + f * (hi - lo) of `outer`.
Progress sub_progress(const Progress& outer, double lo, double hi);

} // namespace volfuse::io
