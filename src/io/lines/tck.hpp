// The MRtrix .tck reader (tck.cpp).
#pragma once

#include <filesystem>

#include <volfuse/lines.hpp>
#include <volfuse/progress.hpp>

namespace volfuse::io {

// The text header: the line "mrtrix tracks", then "key: value" lines (a line without ':'
// continues the previous key's value; repeated keys are joined), up to the line "END".
// `datatype` must be Float32LE, Float32BE, Float64LE or Float64BE; `file` must be ". OFFSET"
// with OFFSET past the header (missing: just after END, as nibabel assumes). The data are
// x y z triplets in RAS+ mm: a triplet of three NaNs ends a streamline, one of three infinities
// ends the data and must be the last triplet of the file. Empty streamlines (two NaN triplets
// in a row) are dropped, as nibabel does. `count` is not checked against the streamlines
// (real files hold wrong counts). Throws InputError naming the file and the line or offset.
LineSet read_tck(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
