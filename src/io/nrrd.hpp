// NRRD headers (teem's format, NRRD0001..NRRD0005): attached data after the blank line that
// ends the header (.nrrd) or a detached header naming its data file (.nhdr, `data file:`
// relative to the header's folder). Encodings raw, gzip and ascii; `line skip` and `byte skip`
// (including -1, "the last bytes of the file", for raw data); `space directions`,
// `space origin` or `spacings`; a named `space` in LPS or LAS is turned into the RAS world
// (DESIGN.md §1); a space given only by `space dimension` is used as it is.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include <volfuse/volume.hpp>

#include "io/raw_data.hpp"
#include "io/voxel_payload.hpp"

namespace volfuse::io {

struct NrrdHeader {
    glm::i64vec3 dims{1}; // voxels along the spatial axes i, j, k
    VoxelType type = VoxelType::U8;
    PayloadEncoding encoding = PayloadEncoding::Raw;
    Endian endian = Endian::Little;   // meaningful for multi-byte raw/gzip data
    std::filesystem::path data_file;  // empty: the data follow the header in the same file
    std::uint64_t line_skip = 0;      // lines skipped in the data file before the data
    std::int64_t byte_skip = 0;       // bytes skipped after that (after inflating, for
                                      //   gzip); -1: raw data are the file's last bytes
    glm::dmat4 world_from_index{1.0}; // index -> RAS world
};

// Parses header text from the magic line up to (not including) the blank line that ends it,
// or the whole of a detached header. `header_path` names the file in errors ("FILE:LINE") and
// anchors a relative data file. Throws InputError for anything malformed or unsupported
// (block or 64-bit types, bzip2/hex encodings, multi-file data, per-voxel vectors).
NrrdHeader parse_nrrd_header(std::string_view text, const std::filesystem::path& header_path);

} // namespace volfuse::io
