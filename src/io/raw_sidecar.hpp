// Raw voxel files described by a JSON sidecar: FILE.raw (or .bin) beside FILE.raw.json, or
// failing that FILE.json. The sidecar is one object; any key not listed is an error:
//   "dims":    [nx, ny, nz]      required, integers >= 1 (or [nx, ny] for one slice)
//   "type":    "uint8" | "int8" | "uint16" | "int16" | "uint32" | "int32" | "float32" |
//              "float64"         required
//   "endian":  "little" | "big"  default "little"
//   "offset":  bytes before the voxels in FILE, default 0
//   "spacing": [sx, sy, sz]      world units per voxel step, default [1, 1, 1]
//   "origin":  [x, y, z]         world position of voxel (0, 0, 0), default [0, 0, 0]
//   "world_from_index": 16 numbers, a column-major 4x4 matrix (as a scene's "transform"),
//              instead of spacing and origin
// Voxels are stored i fastest, then j, then k. The world frame is taken as given (no LPS flip).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <volfuse/volume.hpp>

#include "io/raw_data.hpp"

namespace volfuse::io {

struct RawSidecar {
    glm::i64vec3 dims{1};
    VoxelType type = VoxelType::U8;
    Endian endian = Endian::Little;
    std::uint64_t offset = 0;
    glm::dmat4 world_from_index{1.0};
};

// Parses sidecar JSON text; `where` (the sidecar's path) prefixes errors, which name the key.
RawSidecar parse_raw_sidecar(std::string_view json_text, const std::string& where);

// The sidecar of `raw`: FILE.raw.json if it exists, else FILE.json; throws InputError naming
// both when neither exists.
std::filesystem::path find_raw_sidecar(const std::filesystem::path& raw);

} // namespace volfuse::io
