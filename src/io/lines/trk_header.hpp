// The 1000-byte TrackVis header (trk_header.cpp): the fields the reader needs, validated, and
// the map from TrackVis "voxel mm" point coordinates to world RAS+ mm that they imply.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>

#include "io/raw_data.hpp"

namespace volfuse::io {

constexpr std::size_t kTrkHeaderBytes = 1000;

struct TrkHeader {
    Endian order = Endian::Little; // of every number in the file, found from hdr_size
    int version = 2;               // 1 or 2 (3 is read as 2, as nibabel does)
    glm::ivec3 dim{0};             // the reference image's size, in the voxel_order axes
    glm::dvec3 voxel_size{1.0};    // mm, every one finite and > 0
    int n_scalars = 0;             // float32 values after each point's x y z, >= 0
    int n_properties = 0;          // float32 values after each streamline's points, >= 0
    // Voxel index (of the image in the matrix's own axis order) to RAS+ mm; from the file when
    // recorded ([3][3] != 0, version 2), else the voxel size as a diagonal.
    glm::dmat4 vox_to_ras{1.0};
    bool vox_to_ras_recorded = false;
    std::string voxel_order = "LPS"; // three of L/R, P/A, I/S; LPS when the file leaves it empty
    std::int64_t count = 0;          // streamlines; 0: as many as the file holds
};

// Reads and checks the header at the start of `bytes` (the whole file, so that sizes can be
// checked); throws InputError naming `file`, the field and its byte offset.
TrkHeader read_trk_header(std::span<const std::uint8_t> bytes, const std::string& file);

// The affine from TrackVis point coordinates (voxel mm: p / voxel_size is the voxel index plus
// 0.5, in the voxel_order axes) to RAS+ mm: scale by 1 / voxel_size, shift by -0.5, reorder and
// flip the axes from voxel_order to the axes of vox_to_ras (index i -> dim - 1 - i on flipped
// axes), then vox_to_ras. Throws InputError(file, ...) when vox_to_ras has no clear axis
// directions or a flipped axis has no size.
glm::dmat4 trackvis_to_rasmm(const TrkHeader& header, const std::string& file);

} // namespace volfuse::io
