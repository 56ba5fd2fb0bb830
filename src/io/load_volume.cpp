// volfuse::load_volume(): picks the reader from the file name (include/volfuse/io.hpp lists
// the formats; the readers live one a file, declared in readers.hpp) and checks that what the
// reader returns keeps the Volume contract.
#include <cassert>
#include <system_error>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io/readers.hpp"
#include "io/text_fields.hpp"

namespace volfuse {

namespace {

using Reader = Volume (*)(const std::filesystem::path&, const Progress&);

bool ends_with(const std::string& name, const char* suffix) {
    std::string s(suffix);
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
}

Reader pick_reader(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return io::read_dicom_series;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string(), "no such file");
    const std::string name = io::lowercase(path.filename().string());
    if (ends_with(name, ".nii") || ends_with(name, ".nii.gz"))
        return io::read_nifti;
    if (ends_with(name, ".nrrd") || ends_with(name, ".nhdr"))
        return io::read_nrrd;
    if (ends_with(name, ".mhd") || ends_with(name, ".mha"))
        return io::read_metaimage;
    if (ends_with(name, ".inr") || ends_with(name, ".inr.gz"))
        return io::read_inrimage;
    if (ends_with(name, ".vtk"))
        return io::read_vtk_legacy;
    if (ends_with(name, ".vti"))
        return io::read_vti;
    if (ends_with(name, ".dcm"))
        return io::read_dicom_series;
    if (ends_with(name, ".raw") || ends_with(name, ".bin"))
        return io::read_raw_sidecar;
    throw InputError(path.string(),
                     "unknown volume format: expected .nii, .nii.gz, .nrrd, .nhdr, .mhd, .mha, "
                     ".inr, .inr.gz, .vtk, .vti, .dcm, a DICOM directory, or .raw/.bin with a "
                     "JSON sidecar");
}

} // namespace

Volume load_volume(const std::filesystem::path& path, const Progress& progress) {
    Volume volume = pick_reader(path)(path, progress);
    assert(volume.dims.x >= 1 && volume.dims.y >= 1 && volume.dims.z >= 1 &&
           volume.values.size() == volume.voxel_count() && !volume.source.empty() &&
           "load_volume(): the reader broke the Volume contract");
    return volume;
}

} // namespace volfuse
