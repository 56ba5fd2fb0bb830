// Helpers for the reader tests: a temporary folder that removes itself, writing bytes and text,
// gzip/zlib compression, and a NIfTI-1/NIfTI-2 header writer for synthetic files. Only the
// tests use these; real files come from data/ (testing.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/raw_data.hpp"

namespace volfuse::testing {

// A fresh folder under the system temp folder, removed with everything in it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

using Bytes = std::vector<std::uint8_t>;

void write_bytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
void write_text(const std::filesystem::path& path, const std::string& text);
Bytes to_bytes(const std::string& text);
Bytes concat(const Bytes& a, const Bytes& b);
// gzip (RFC 1952) or zlib (RFC 1950) streams of `bytes`.
Bytes gzip_bytes(std::span<const std::uint8_t> bytes);
Bytes zlib_bytes(std::span<const std::uint8_t> bytes);

// Appends `value` in `order`.
template <class T> void put(Bytes& out, T value, io::Endian order) {
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (order != io::native_endian())
        std::reverse(raw, raw + sizeof(T));
    out.insert(out.end(), raw, raw + sizeof(T));
}

// The header fields a synthetic NIfTI file sets; the rest are zero.
struct NiftiSpec {
    int version = 1; // 1 or 2
    io::Endian order = io::Endian::Little;
    std::array<std::int64_t, 8> dim{3, 2, 2, 2, 1, 1, 1, 1};
    int datatype = 2; // uint8
    std::array<double, 8> pixdim{1, 1, 1, 1, 0, 0, 0, 0};
    double vox_offset = -1; // < 0: just after header and extension bytes
    double scl_slope = 0, scl_inter = 0;
    int qform_code = 0, sform_code = 0;
    std::array<double, 3> quatern{0, 0, 0}; // b, c, d
    std::array<double, 3> qoffset{0, 0, 0};
    std::array<std::array<double, 4>, 3> srow{}; // rows x, y, z
};

// A whole .nii file: header, 4 zero extension bytes (padding up to vox_offset), then `data`.
Bytes nifti_file(const NiftiSpec& spec, std::span<const std::uint8_t> data);

} // namespace volfuse::testing
