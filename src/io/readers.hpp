// Every volume reader, one function a format; load_volume() (include/volfuse/io.hpp) picks one
// by the file name. Each returns a Volume with dims, values (i fastest; in the file's type,
// mapped where the payload allows, or float when converted: voxel_payload.hpp), source_type,
// world_from_index in the RAS world of DESIGN.md §1, source = the path, and its value range
// computed; each throws InputError naming the file and what was wrong. `progress` may be empty
// and otherwise goes from 0 to 1 while the voxels load.
#pragma once

#include <filesystem>

#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::io {

// NIfTI-1 and NIfTI-2, .nii or .nii.gz, either byte order (nifti.cpp).
Volume read_nifti(const std::filesystem::path& path, const Progress& progress);
// NRRD, attached (.nrrd) or detached (.nhdr) data, raw/gzip/ascii encodings (nrrd.cpp).
Volume read_nrrd(const std::filesystem::path& path, const Progress& progress);
// MetaImage .mhd / .mha, LOCAL or separate data file, optionally zlib-compressed (metaimage.cpp).
Volume read_metaimage(const std::filesystem::path& path, const Progress& progress);
// INRIMAGE-4 .inr, or gzipped whole (.inr.gz), either byte order (inrimage.cpp).
Volume read_inrimage(const std::filesystem::path& path, const Progress& progress);
// Raw voxels described by a JSON sidecar FILE.json or FILE.raw.json (raw_sidecar.cpp).
Volume read_raw_sidecar(const std::filesystem::path& path, const Progress& progress);
// Legacy VTK STRUCTURED_POINTS (vtk_legacy.cpp).
Volume read_vtk_legacy(const std::filesystem::path& path, const Progress& progress);
// VTK XML ImageData (vti.cpp).
Volume read_vti(const std::filesystem::path& path, const Progress& progress);
// DICOM: a directory holding a series, or a .dcm file (dicom.cpp).
Volume read_dicom_series(const std::filesystem::path& path, const Progress& progress);

} // namespace volfuse::io
