// Polylines as they come from tractography files (fibre streamlines), before a scene places
// them; geometry/ turns them into tubes. Positions are in world RAS+ millimetres as the file
// defines them (the convention of nibabel's streamlines: the centre of voxel (0, 0, 0) of the
// reference image is at its vox_to_ras translation); a scene's transform maps them further.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

#include <volfuse/progress.hpp>

namespace volfuse {

struct LineSet {
    // One polyline per streamline, its points in order along it; every point is finite.
    // A streamline may hold a single point (real files do); none is empty.
    std::vector<std::vector<glm::dvec3>> lines;
};

// Reading streamlines; the format comes from the file name (compared without case):
//   .trk  TrackVis (versions 1 and 2, both byte orders). Points are stored in "voxel mm"
//         (voxel corner at 0); they are mapped to RAS+ mm by vox_to_ras when its [3][3] is
//         non-zero, else by the voxel size alone, after the voxel_order flips (LPS when empty).
//         Per-point scalars and per-streamline properties are skipped.
//   .tck  MRtrix (Float32 and Float64, both byte orders); points are already RAS+ mm.
// Every count is checked against the file's size before allocating; damaged files throw
// InputError naming the file, the byte offset or header line, and what was expected.
LineSet load_lines(const std::filesystem::path& path, const Progress& progress = {});

} // namespace volfuse
