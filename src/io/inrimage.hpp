// INRIMAGE-4 headers (INRIA's format, read and written by CGAL's ImageIO and CImg): the magic
// line "#INRIMAGE-4#{", "KEY=VALUE" lines, comment lines starting with '#', newlines padding
// the header (usually to 256 bytes or a multiple of it), and the line "##}"; the voxels follow
// that line at once, x fastest. A .inr.gz is the whole file gzipped. There are no direction
// cosines and no anatomical frame: voxel (0, 0, 0) is at TX/TY/TZ (default 0) and index axes
// step VX/VY/VZ (default 1) along world x, y, z, used as given (DESIGN.md §1, "files with no
// orientation").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <volfuse/volume.hpp>

#include "io/raw_data.hpp"

namespace volfuse::io {

struct InrimageHeader {
    glm::i64vec3 dims{1};             // XDIM, YDIM, ZDIM: voxels along i, j, k, each >= 1
    VoxelType type = VoxelType::U8;   // TYPE with PIXSIZE
    Endian endian = Endian::Little;   // CPU; meaningful for voxels of more than one byte
    std::uint64_t data_offset = 0;    // bytes of the (inflated) file before the voxels: just past
                                      //   the "##}" line, whatever its length
    glm::dmat4 world_from_index{1.0}; // index -> world: VX/VY/VZ steps, TX/TY/TZ origin
};

// Parses the start of an (inflated) INRIMAGE-4 file: the header and, after it, anything (the
// voxels, not looked at). `where` names the file in errors ("FILE:LINE: KEY: expected ...").
// Keys are matched as CGAL writes them (upper case). Keys CGAL ignores when reading are ignored
// too; those it reads are checked: XDIM/YDIM/ZDIM (required), VDIM (1: vectors are refused),
// TYPE and PIXSIZE (required; unsigned/signed fixed of 8, 16, 32 bits, float of 32 or 64),
// SCALE (2**0 only), CPU (decm, alpha, pc, linux: little-endian; sun, sgi: big-endian;
// required for multi-byte voxels), VX/VY/VZ (positive), TX/TY/TZ (finite), RX/RY/RZ (0: a
// rotated image is refused) and XO/YO/ZO (integers; the "image centre", which places nothing).
InrimageHeader parse_inrimage_header(std::string_view text, const std::string& where);

} // namespace volfuse::io
