// A bounded walk over the element structure of a DICOM file, run before GDCM sees the file:
// Debian's GDCM 3.0 is built with assertions and aborts the process (or allocates gigabytes) on
// truncated or corrupted files, so every element header, length, sequence, item and pixel data
// fragment is checked to fit in the file first. Values are not interpreted, except the transfer
// syntax UID.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace volfuse::io {

// A fragment of encapsulated pixel data: its bytes in the file.
struct DicomFragment {
    std::size_t offset = 0;
    std::size_t length = 0;
};

struct DicomStructure {
    bool has_magic = false;      // "DICM" after the 128-byte preamble
    std::string transfer_syntax; // (0002,0010), empty when the file has no meta header
    std::string series_uid;      // (0020,000E) when the walk got that far, even in a broken file
    std::size_t content_end = 0; // end of the last element (trailing zero padding excluded)
    std::string problem;         // empty: sound; else "where: not a well-formed DICOM file: ..."
    // The fragments of the top-level encapsulated pixel data after its offset table (none when
    // the pixel data is native, or the data set deflated).
    std::vector<DicomFragment> fragments;
    // The value length of the top-level pixel data when it is native (of defined length).
    std::optional<std::size_t> pixel_data_length;
};

// Walks the whole file. `problem` names the first element that does not fit, an unknown VR,
// unbalanced sequence or item delimiters, a delimiter whose length is not 0, nesting deeper
// than 32 levels, a file with the magic but no meta header or with a sequence in it, a
// top-level element of groups 0008, 0018, 0020, 0028 or 3004 whose VR GDCM's dictionary does
// not accept (GDCM asserts on those), pixel data as a sequence or encapsulated other than as
// explicit-VR OB, OW or UN, or a file without any element. The data set is walked in the
// declared transfer syntax; without file meta information, in the one GDCM guesses from the first
// element (and such a file is refused when that guess cannot be made); with meta information that
// names none, explicit little, implicit little and explicit big endian in turn. The data set of a
// deflated transfer syntax (1.2.840.10008.1.2.1.99) is inflated (up to the memory a volume may
// take) and walked; its problems name "FILE (its inflated data set)" and offsets into the inflated
// bytes. Zero bytes after the last element are allowed (some files carry such padding). RLE
// Lossless frames also have their segment table checked.
DicomStructure inspect_dicom_structure(std::span<const std::uint8_t> bytes,
                                       const std::string& where);

} // namespace volfuse::io
