// Reader of VTK XML ImageData files (.vti): WholeExtent, Origin, Spacing, Direction, and the
// point-data scalars (the DataArray that PointData's Scalars attribute names, else the first),
// stored ascii, inline binary (base64, optionally zlib-compressed) or appended (raw or base64),
// in one or several Pieces. The grid sits in world as the file gives it (VTK has no patient
// frame): world = Origin + Direction * ((extent start + index) * Spacing).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "readers.hpp"

namespace volfuse::io {

// read_vti() (declared in readers.hpp) from a buffer: throws InputError naming `where`, the line
// and what was expected on anything malformed; `where` names it in errors and becomes
// Volume::source.
Volume read_vti_bytes(std::span<const std::uint8_t> bytes, const std::string& where,
                      const Progress& progress);

} // namespace volfuse::io
