// Reading volumes from files. The format comes from the file name:
//   .nrrd .nhdr            NRRD (raw, gzip; attached or detached data)
//   .nii .nii.gz           NIfTI-1 and NIfTI-2 (both byte orders, sform/qform)
//   .mhd .mha              MetaImage
//   .inr .inr.gz           INRIMAGE-4 (CGAL's and CImg's format; both byte orders)
//   .vtk .vti              legacy VTK STRUCTURED_POINTS, XML ImageData
//   .dcm or a directory    DICOM series (sorted along the slice normal)
//   .raw/.bin + .json      raw voxels described by a JSON sidecar (FILE.json beside FILE)
// Every reader validates every header field and size before reading and throws InputError
// naming the file and what was wrong; orientation follows DESIGN.md §1 (RAS world).
#pragma once

#include <cstdint>
#include <filesystem>

#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

namespace volfuse {

// The most bytes a reader may hold for what one input claims: this machine's physical memory,
// or the byte count the developer switch VOLFUSE_MAX_INPUT_BYTES gives when that is less
// (scripts/fuzz sets 256 MiB; anything but a whole number > 0 there is an InputError). Every
// allocation sized from a file is checked against it, or against the file's own size, before
// it is made (README, "Limits").
std::uint64_t max_input_bytes();

// The most voxels of `bytes_per_voxel` bytes a volume may have: max_input_bytes() of them (a
// mapped file's pages count too). Readers refuse larger ones before allocating, counting the
// bytes a voxel takes in memory (its file type's, or a float's when converted); there is no
// other limit on the voxel count (indices are 64-bit).
std::size_t max_voxel_count(std::size_t bytes_per_voxel = sizeof(float));

Volume load_volume(const std::filesystem::path& path, const Progress& progress = {});

} // namespace volfuse
