// Decoding the payload of one VTK XML DataArray (the .vti reader's inner loop): ascii text,
// base64 text, and the binary layout VTK wraps around the values (a byte-count header, or the
// block table of vtkZLibDataCompressor followed by zlib blocks). Nothing here trusts a size it
// reads: every count is checked against the bytes present and the voxels expected before use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

#include "raw_data.hpp"

namespace volfuse::io {

// VTK's type names (Int8 ... Float64) for the types volfuse keeps; nullopt for any other
// (Int64, UInt64, String, Bit ...).
std::optional<VoxelType> vtk_xml_type(std::string_view name);

// How the binary payload is laid out, from the VTKFile element.
struct VtkBinaryLayout {
    bool header_uint64 = false; // header_type="UInt64" (else UInt32)
    Endian byte_order = Endian::Little;
    bool zlib = false; // compressor="vtkZLibDataCompressor"
};

// Exactly `count` whitespace-separated numbers from `text`, as floats. Throws InputError(where,
// ...) when a token is not a number, or there are fewer or more than `count`. `progress` (may be
// empty) sees the fraction of values read.
std::vector<float> decode_vtk_ascii(std::string_view text, std::size_t count,
                                    const std::string& where, const Progress& progress = {});

// Decodes base64, skipping whitespace. '=' padding may end a run anywhere (VTK encodes the
// compression header and the data as separate runs); decoding stops at the end of `text` or at
// the first '<'. At most `max_bytes` bytes come out. Throws on any other character.
std::vector<std::uint8_t> decode_base64(std::string_view text, std::size_t max_bytes,
                                        const std::string& where);

// `count` voxels of `type` from a binary payload that starts with VTK's header (it may run on
// past the array's end: only the bytes the header names are read). Throws InputError(where, ...)
// when the header's sizes disagree with `count`, or the payload is truncated or corrupt.
// `progress` (may be empty) sees the fraction of compressed blocks inflated.
std::vector<float> decode_vtk_binary(std::span<const std::uint8_t> payload, VoxelType type,
                                     std::size_t count, const VtkBinaryLayout& layout,
                                     const std::string& where, const Progress& progress = {});

} // namespace volfuse::io
