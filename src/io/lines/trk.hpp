// The TrackVis reader (trk.cpp).
#pragma once

#include <filesystem>

#include <volfuse/lines.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// Reads the header (trk_header.hpp), then the streamlines: each an int32 point count m, m
// points of 3 + n_scalars float32 (x y z in voxel mm, then the scalars, which are skipped)
// and n_properties float32 (skipped). When n_count is non-zero exactly that many streamlines
// are read and the file must end there; when it is 0 they run to the end of the file.
// Streamlines of 0 points (which draw nothing) are dropped. Points are mapped to RAS+ mm by
// trackvis_to_rasmm(). Throws InputError naming the file and the byte offset.
LineSet read_trk(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
