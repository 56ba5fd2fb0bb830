// NIfTI-1 and NIfTI-2 headers (the .nii single-file form): byte order detected from
// sizeof_hdr (348 or 540, either way round), voxel type, first-volume dimensions, data offset,
// value scaling and the orientation chosen by nibabel's rule (DESIGN.md §1): the sform when
// sform_code > 0, else the qform when qform_code > 0, else the pixdim scaling at the origin.
// NIfTI's world is RAS already, so world_from_index is used as the file gives it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include <volfuse/volume.hpp>

#include "io/raw_data.hpp"

namespace volfuse::io {

// Enough bytes for either header version.
inline constexpr std::size_t kNiftiHeaderBytes = 540;

enum class NiftiOrientation { Sform, Qform, Pixdim };

struct NiftiHeader {
    int version = 1; // 1 or 2
    Endian byte_order = Endian::Little;
    glm::i64vec3 dims{1};     // voxels along i, j, k (axes past dim[0] are 1)
    std::int64_t volumes = 1; // dim[4] when dim[0] >= 4; only the first is read
    VoxelType type = VoxelType::U8;
    std::uint64_t vox_offset = 0;     // byte offset of the voxels in the (inflated) file
    double slope = 1.0;               // value = raw * slope + intercept, already resolved:
    double intercept = 0.0;           //   (1, 0) when scl_slope is 0 or not finite
    glm::dmat4 world_from_index{1.0}; // index -> RAS world, voxel centres at integer index
    NiftiOrientation orientation = NiftiOrientation::Pixdim; // where world_from_index came from
};

// Parses the first bytes of a .nii file after any gzip inflation (at least 348 for NIfTI-1,
// 540 for NIfTI-2). Throws InputError(where, ...) naming the field when the header is not
// NIfTI, is truncated, or describes data volfuse cannot show (more than 4 dimensions,
// complex/RGB types, a singular orientation).
NiftiHeader parse_nifti_header(std::span<const std::uint8_t> bytes, const std::string& where);

} // namespace volfuse::io
