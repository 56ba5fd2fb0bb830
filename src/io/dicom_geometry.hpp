// The geometry of a DICOM slice stack, apart from any file reading: slices are sorted by their
// position along the slice normal (row direction x column direction of ImageOrientationPatient),
// checked to be distinct and evenly spaced, and turned into world_from_index in patient RAS
// (DICOM's LPS with x and y negated, DESIGN.md §1).
#pragma once

#include <array>
#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace volfuse::io {

// Slices may sit off the even grid through first + k * step by this share of the slice spacing
// (the rounding of ImagePositionPatient in real series is about 1%; a missing slice is ~50%).
inline constexpr double kSliceGridTolerance = 0.05;

// What every slice of a stack shares.
struct DicomPlane {
    glm::dvec3 row_dir{1.0, 0.0, 0.0}; // LPS direction of increasing column index i (IOP[0..2])
    glm::dvec3 col_dir{0.0, 1.0, 0.0}; // LPS direction of increasing row index j (IOP[3..5])
    double column_spacing = 1.0;       // mm between columns, along row_dir (PixelSpacing[1])
    double row_spacing = 1.0;          // mm between rows, along col_dir (PixelSpacing[0])
    glm::dvec3 normal() const { return glm::cross(row_dir, col_dir); }
};

// From ImageOrientationPatient and PixelSpacing (row spacing, column spacing) as in the file.
// Normalises the directions; throws InputError(where, ...) unless they are unit length and
// orthogonal within 1e-2 (files round them), and the spacings positive.
DicomPlane make_dicom_plane(const std::array<double, 6>& orientation,
                            const std::array<double, 2>& pixel_spacing, const std::string& where);

struct DicomStack {
    std::vector<std::size_t> order;   // order[k] = index into the slices given, k = 0 first
    double slice_spacing = 0.0;       // mm along the normal between consecutive slices
    glm::dmat4 world_from_index{1.0}; // index -> patient RAS (mm)
};

// `positions` are the ImagePositionPatient (LPS, mm) of each slice, `names` their files for
// messages (same size). A stack of one slice gets `single_slice_thickness` (mm) along the
// normal. Throws InputError(where, ...) when two slices share a position or the positions are
// not evenly spaced within kSliceGridTolerance (naming the largest gap and its files).
DicomStack stack_dicom_slices(const DicomPlane& plane, const std::vector<glm::dvec3>& positions,
                              const std::vector<std::string>& names, double single_slice_thickness,
                              const std::string& where);

// RAS from LPS: negates the x and y rows of an LPS world_from_index.
glm::dmat4 ras_from_lps(const glm::dmat4& lps_from_index);

} // namespace volfuse::io
