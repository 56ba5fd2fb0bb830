// Helpers for the reader tests: a temporary folder that removes itself, writing bytes and text,
// gzip/zlib compression, NIfTI-1/NIfTI-2 and INRIMAGE-4 header writers for synthetic files,
// checks that a call throws InputError, and the VTK samples (tests/io/samples) with their known
// contents.
// Only the tests use these; real files come from data/ (testing.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <span>
#include <string>
#include <vector>

#include <volfuse/error.hpp>
#include <volfuse/volume.hpp>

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
// gzip (RFC 1952), zlib (RFC 1950) or raw deflate (RFC 1951) streams of `bytes`.
Bytes gzip_bytes(std::span<const std::uint8_t> bytes);
Bytes zlib_bytes(std::span<const std::uint8_t> bytes);
Bytes raw_deflate_bytes(std::span<const std::uint8_t> bytes);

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

// An INRIMAGE-4 header of `size` bytes: the magic line, `lines` (each ending in '\n'), newlines
// and the closing "##}\n" as its last 4 bytes. CGAL pads to 256 bytes (or a multiple when the
// lines need more); any size the text fits in may be asked for.
std::string inrimage_header(const std::string& lines, std::size_t size = 256);

// Runs `f`, expects it to throw InputError (a test failure otherwise) and returns the message.
template <class F> std::string input_error(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
}

// Runs `load` and checks it throws InputError whose message holds `expected`.
template <class F>
::testing::AssertionResult throws_input_error(F&& load, const std::string& expected) {
    try {
        load();
    } catch (const InputError& e) {
        if (std::string(e.what()).find(expected) != std::string::npos)
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << "message '" << e.what() << "' lacks '" << expected << "'";
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "threw a non-InputError: " << e.what();
    }
    return ::testing::AssertionFailure() << "did not throw";
}

// The process's peak resident memory so far, in MiB (getrusage).
double peak_rss_mib();

// How much longer refused_quickly() allows in the address-sanitizer build: ASan writes the
// shadow of each allocation it frees (128 MiB for a GiB reserved and never touched, 2.4 s).
#ifdef __SANITIZE_ADDRESS__
inline constexpr double kSanitizerSlowdown = 10.0;
#else
inline constexpr double kSanitizerSlowdown = 1.0;
#endif

// The resource-limit tests' check (README, "Limits"): `load` throws InputError holding
// `expected` within `seconds` (times kSanitizerSlowdown), and the process's peak resident memory
// grows by at most 256 MiB meanwhile (the claims tested are of GiBs): the input was refused
// before anything sized from its claims was filled.
template <class F>
::testing::AssertionResult refused_quickly(F&& load, const std::string& expected,
                                           double seconds = 1.0) {
    const double rss = peak_rss_mib();
    const auto start = std::chrono::steady_clock::now();
    auto result = throws_input_error(load, expected);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!result)
        return result;
    if (elapsed > seconds * kSanitizerSlowdown)
        return ::testing::AssertionFailure() << "refused after " << elapsed << " s, more than "
                                             << seconds * kSanitizerSlowdown << " s";
    if (peak_rss_mib() - rss > 256)
        return ::testing::AssertionFailure()
               << "peak memory grew by " << peak_rss_mib() - rss << " MiB before the refusal";
    return ::testing::AssertionSuccess();
}

// tests/io/samples/`name`: small files VTK itself wrote (samples/make_vtk_samples.py).
std::filesystem::path vtk_sample(const std::string& name);
// The samples hold v(i, j, k) = i + 10 j + 100 k - 150 on 5 x 4 x 3 voxels.
void expect_vtk_sample_values(const Volume& v);
// Origin (10, 20, 30), spacing (0.5, 2, 3), identity direction, extent from 0.
void expect_vtk_sample_geometry(const Volume& v);
// mayavi's heart.vtk / heart.vti (the same data) as read from `path`, with the progress
// `fractions` reported while reading.
void expect_vtk_heart(const Volume& v, const std::filesystem::path& path,
                      const std::vector<double>& fractions);

} // namespace volfuse::testing
