// The few DICOM attributes the series reader needs from each file, read with GDCM without
// decoding pixel data, each parsed and checked as it is read.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace volfuse::io {

struct DicomHeader {
    std::filesystem::path file;
    std::string series_uid;                           // SeriesInstanceUID (0020,000E), may be empty
    unsigned rows = 0;                                // Rows (0028,0010); 0: not an image
    unsigned columns = 0;                             // Columns (0028,0011)
    unsigned frames = 1;                              // NumberOfFrames (0028,0008)
    std::optional<std::array<double, 3>> position;    // ImagePositionPatient (0020,0032), LPS mm
    std::optional<std::array<double, 6>> orientation; // ImageOrientationPatient (0020,0037)
    std::optional<std::array<double, 2>> pixel_spacing; // PixelSpacing (0028,0030): row, column
    double slope = 1.0;                                 // RescaleSlope (0028,1053)
    double intercept = 0.0;                             // RescaleIntercept (0028,1052)
    double dose_scaling = 1.0;                          // DoseGridScaling (3004,000E)
    double slice_thickness = 0.0;                       // SliceThickness (0018,0050), 0: absent
    double spacing_between_slices = 0.0;                // SpacingBetweenSlices (0018,0088)
    std::vector<double> frame_offsets;                  // GridFrameOffsetVector (3004,000C), mm
    std::string problem; // non-empty: the file's first malformed attribute (an InputError text)
};

// The header of `file`, or nullopt when it is not DICOM. A file with the DICOM magic but a
// broken structure (dicom_structure.hpp), or an attribute that is present but malformed, sets
// `problem` to the InputError text ("file: ...: what was expected"), so that a broken file of
// another series in the same folder does not stop a load; rows == 0 means the file holds no
// image. Only structurally sound files reach GDCM.
std::optional<DicomHeader> read_dicom_header(const std::filesystem::path& file);

} // namespace volfuse::io
