// MetaImage headers (ITK's MetaIO format, .mhd with a separate data file or .mha with
// `ElementDataFile = LOCAL`): "Key = Value" lines ending with ElementDataFile. Geometry is
// ElementSpacing, Offset (alias Origin, Position) and TransformMatrix (alias Rotation,
// Orientation), whose values come axis by axis: numbers n*N .. n*N+N-1 are the direction of
// index axis n, as ITK's MetaImageIO reads and writes them. MetaImage space is LPS; x and y are
// negated into the RAS world (DESIGN.md §1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include <volfuse/volume.hpp>

#include "io/raw_data.hpp"
#include "io/voxel_payload.hpp"

namespace volfuse::io {

struct MetaImageHeader {
    glm::i64vec3 dims{1}; // voxels along i, j, k (a 4-D image: its first volume)
    VoxelType type = VoxelType::U8;
    Endian endian = Endian::Little;                  // BinaryDataByteOrderMSB / ElementByteOrderMSB
    PayloadEncoding encoding = PayloadEncoding::Raw; // Compressed: zlib (CompressedData = True)
    std::filesystem::path data_file;                 // empty: LOCAL, the data follow the header
    std::uint64_t local_offset = 0;                  // LOCAL: header bytes before the data
    std::int64_t header_size = 0;     // separate file: bytes before the data, -1: at the end
    glm::dmat4 world_from_index{1.0}; // index -> RAS world
};

// Parses the header text (the start of the file; parsing stops after ElementDataFile).
// `header_path` names the file in errors ("FILE:LINE") and anchors a relative data file.
MetaImageHeader parse_metaimage_header(std::string_view text,
                                       const std::filesystem::path& header_path);

} // namespace volfuse::io
