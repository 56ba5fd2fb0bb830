// Reading volumes from files. The format comes from the file name:
//   .nrrd .nhdr            NRRD (raw, gzip; attached or detached data)
//   .nii .nii.gz           NIfTI-1 and NIfTI-2 (both byte orders, sform/qform)
//   .mhd .mha              MetaImage
//   .vtk .vti              legacy VTK STRUCTURED_POINTS, XML ImageData
//   .dcm or a directory    DICOM series (sorted along the slice normal)
//   .raw/.bin + .json      raw voxels described by a JSON sidecar (FILE.json beside FILE)
// Every reader validates every header field and size before reading and throws InputError
// naming the file and what was wrong; orientation follows DESIGN.md §1 (RAS world).
#pragma once

#include <filesystem>

#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

namespace volfuse {

// Refuses volumes larger than this many voxels before allocating (2^31: 8 GiB as float).
inline constexpr std::size_t kMaxVoxelCount = std::size_t(1) << 31;

Volume load_volume(const std::filesystem::path& path, const Progress& progress = {});

} // namespace volfuse
