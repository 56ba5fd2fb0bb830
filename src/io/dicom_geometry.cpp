// Sorting and gridding DICOM slices: see dicom_geometry.hpp. The k axis of the grid is the mean
// step between the first and last slice in 3D (not just the normal times the spacing), so a
// stack acquired with gantry tilt keeps its shear.
#include "dicom_geometry.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <sstream>

#include <volfuse/error.hpp>

namespace volfuse::io {
namespace {

constexpr double kSamePosition = 1e-3; // mm along the normal under which two slices coincide

std::string mm(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v << " mm";
    return s.str();
}

} // namespace

DicomPlane make_dicom_plane(const std::array<double, 6>& orientation,
                            const std::array<double, 2>& pixel_spacing, const std::string& where) {
    const glm::dvec3 row(orientation[0], orientation[1], orientation[2]);
    const glm::dvec3 col(orientation[3], orientation[4], orientation[5]);
    const double row_length = glm::length(row);
    const double col_length = glm::length(col);
    if (!(std::abs(row_length - 1.0) < 1e-2) || !(std::abs(col_length - 1.0) < 1e-2))
        throw InputError(where, "ImageOrientationPatient (0020,0037): expected two unit vectors, "
                                "found lengths " +
                                    std::to_string(row_length) + " and " +
                                    std::to_string(col_length));
    DicomPlane plane;
    plane.row_dir = row / row_length;
    plane.col_dir = col / col_length;
    if (!(std::abs(glm::dot(plane.row_dir, plane.col_dir)) < 1e-2))
        throw InputError(where, "ImageOrientationPatient (0020,0037): the row and column "
                                "directions are not orthogonal");
    if (!(pixel_spacing[0] > 0.0) || !(pixel_spacing[1] > 0.0) ||
        !std::isfinite(pixel_spacing[0]) || !std::isfinite(pixel_spacing[1]))
        throw InputError(where, "PixelSpacing (0028,0030): expected two positive numbers");
    plane.row_spacing = pixel_spacing[0];
    plane.column_spacing = pixel_spacing[1];
    return plane;
}

DicomStack stack_dicom_slices(const DicomPlane& plane, const std::vector<glm::dvec3>& positions,
                              const std::vector<std::string>& names, double single_slice_thickness,
                              const std::string& where) {
    assert(positions.size() == names.size() && !positions.empty() &&
           "stack_dicom_slices(): one name per slice, at least one slice");
    const glm::dvec3 normal = glm::normalize(plane.normal());
    const std::size_t n = positions.size();
    std::vector<double> along(n);
    for (std::size_t i = 0; i < n; ++i)
        along[i] = glm::dot(positions[i], normal);

    DicomStack stack;
    stack.order.resize(n);
    std::iota(stack.order.begin(), stack.order.end(), std::size_t(0));
    std::stable_sort(stack.order.begin(), stack.order.end(),
                     [&](std::size_t a, std::size_t b) { return along[a] < along[b]; });

    glm::dvec3 step;
    if (n == 1) {
        const double thickness = single_slice_thickness > 0.0 ? single_slice_thickness : 1.0;
        step = normal * thickness;
        stack.slice_spacing = thickness;
    } else {
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const std::size_t a = stack.order[k], b = stack.order[k + 1];
            if (along[b] - along[a] < kSamePosition)
                throw InputError(where, names[a] + " and " + names[b] +
                                            " lie at the same position along the slice normal (" +
                                            mm(along[a]) +
                                            "): the series may hold several stacks (echoes, time "
                                            "points or a localizer); load one stack at a time");
        }
        const glm::dvec3 first = positions[stack.order.front()];
        step = (positions[stack.order.back()] - first) / double(n - 1);
        stack.slice_spacing = glm::dot(step, normal);
        double worst = 0.0;
        for (std::size_t k = 0; k < n; ++k)
            worst = std::max(worst,
                             glm::length(positions[stack.order[k]] - (first + double(k) * step)));
        if (worst > kSliceGridTolerance * stack.slice_spacing) {
            std::size_t small = 0, large = 0;
            for (std::size_t k = 0; k + 1 < n; ++k) {
                const double gap = along[stack.order[k + 1]] - along[stack.order[k]];
                if (gap < along[stack.order[small + 1]] - along[stack.order[small]])
                    small = k;
                if (gap > along[stack.order[large + 1]] - along[stack.order[large]])
                    large = k;
            }
            const auto gap_text = [&](std::size_t k) {
                return mm(along[stack.order[k + 1]] - along[stack.order[k]]) + " (" +
                       names[stack.order[k]] + " to " + names[stack.order[k + 1]] + ")";
            };
            throw InputError(where,
                             "slices are not evenly spaced: gaps along the normal range from " +
                                 gap_text(small) + " to " + gap_text(large) + ", mean " +
                                 mm(stack.slice_spacing) +
                                 " (a missing slice?); volfuse does not resample uneven "
                                 "stacks");
        }
    }

    glm::dmat4 lps(1.0);
    lps[0] = glm::dvec4(plane.row_dir * plane.column_spacing, 0.0);
    lps[1] = glm::dvec4(plane.col_dir * plane.row_spacing, 0.0);
    lps[2] = glm::dvec4(step, 0.0);
    lps[3] = glm::dvec4(positions[stack.order.front()], 1.0);
    stack.world_from_index = ras_from_lps(lps);
    return stack;
}

glm::dmat4 ras_from_lps(const glm::dmat4& lps_from_index) {
    glm::dmat4 flip(1.0);
    flip[0][0] = -1.0;
    flip[1][1] = -1.0;
    return flip * lps_from_index;
}

} // namespace volfuse::io
