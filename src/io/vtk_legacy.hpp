// Reader of legacy VTK files (.vtk) holding DATASET STRUCTURED_POINTS: DIMENSIONS, SPACING (or
// ASPECT_RATIO), ORIGIN, and the first POINT_DATA SCALARS array (one component; unsigned_char,
// char, unsigned_short, short, unsigned_int, int, float or double), ASCII or BINARY (legacy VTK
// binary is big-endian). The grid sits in world as the file gives it (VTK has no patient frame):
// world = ORIGIN + index * SPACING.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "readers.hpp"

namespace volfuse::io {

// read_vtk_legacy() (declared in readers.hpp) from a buffer: throws InputError naming `where`, the
// line and what was expected on anything malformed; `where` names it in errors and becomes
// Volume::source.
Volume read_vtk_legacy_bytes(std::span<const std::uint8_t> bytes, const std::string& where,
                             const Progress& progress);

} // namespace volfuse::io
