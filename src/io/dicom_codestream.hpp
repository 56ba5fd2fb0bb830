// The image headers inside encapsulated DICOM pixel data (JPEG and JPEG-LS frame headers, the
// JPEG 2000 SIZ marker, bare or inside a JP2 file), checked against Rows, Columns and
// SamplesPerPixel before GDCM decodes anything: the decoders size their buffers from these
// headers, not from the DICOM attributes (OpenJPEG allocated 16 GB for a 3 KB file whose SIZ
// said 256 x 16253952 where Rows said 1024; found by fuzz_dicom).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dicom_structure.hpp"

namespace volfuse::io {

// What a codestream header says about its image.
struct CodestreamImage {
    std::uint32_t columns = 0;
    std::uint32_t rows = 0;
    std::uint32_t components = 0;
    std::uint64_t tiles = 1; // JPEG 2000: the tile grid's size; 1 for JPEG and JPEG-LS
    const char* kind = "";   // "JPEG", "JPEG-LS", "JPEG 2000"
};

// The image `fragment` starts with: a JPEG or JPEG-LS stream (SOI, then markers up to the
// frame header), a JPEG 2000 codestream (SOC, SIZ) or a JP2 file (its signature box, then boxes
// up to the codestream); nullopt when it starts with none of them (a frame continued from an
// earlier fragment). Throws InputError(where, ...) when such a header is cut short or broken.
std::optional<CodestreamImage> codestream_image(std::span<const std::uint8_t> fragment,
                                                const std::string& where);

// Checks every fragment of `fragments` (in `file`) that starts an image against `rows`,
// `columns` and one component, and that a JPEG 2000 tile grid has at most 65535 tiles (the
// most its tile indices can count); for the JPEG, JPEG-LS and JPEG 2000 transfer syntaxes the
// first fragment must start one. Throws InputError(where, ...) naming the fragment.
void check_codestreams(std::span<const std::uint8_t> file,
                       const std::vector<DicomFragment>& fragments, const std::string& syntax,
                       unsigned rows, unsigned columns, const std::string& where);

} // namespace volfuse::io
