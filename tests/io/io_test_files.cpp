// Test file helpers (see io_test_files.hpp).
#include "io_test_files.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <stdexcept>
#include <sys/resource.h>
#include <unistd.h>
#include <zlib.h>

namespace volfuse::testing {

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("volfuse-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

void write_bytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out)
        throw std::runtime_error("write_bytes(): cannot write " + path.string());
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    write_bytes(path, to_bytes(text));
}

Bytes to_bytes(const std::string& text) {
    return Bytes(text.begin(), text.end());
}

Bytes concat(const Bytes& a, const Bytes& b) {
    Bytes out = a;
    out.insert(out.end(), b.begin(), b.end());
    return out;
}

namespace {

Bytes deflate_bytes(std::span<const std::uint8_t> bytes, int window_bits) {
    z_stream z{};
    if (deflateInit2(&z, 6, Z_DEFLATED, window_bits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("deflate_bytes(): deflateInit2 failed");
    Bytes out(deflateBound(&z, uLong(bytes.size())) + 32);
    z.next_in = const_cast<Bytef*>(bytes.data());
    z.avail_in = uInt(bytes.size());
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    if (deflate(&z, Z_FINISH) != Z_STREAM_END)
        throw std::runtime_error("deflate_bytes(): deflate failed");
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

} // namespace

Bytes gzip_bytes(std::span<const std::uint8_t> bytes) {
    return deflate_bytes(bytes, 15 + 16);
}
Bytes zlib_bytes(std::span<const std::uint8_t> bytes) {
    return deflate_bytes(bytes, 15);
}
Bytes raw_deflate_bytes(std::span<const std::uint8_t> bytes) {
    return deflate_bytes(bytes, -15);
}

Bytes nifti_file(const NiftiSpec& s, std::span<const std::uint8_t> data) {
    const bool v1 = s.version == 1;
    const std::size_t header = v1 ? 348 : 540;
    Bytes out;
    auto pad_to = [&](std::size_t offset) {
        if (out.size() > offset)
            throw std::logic_error("nifti_file(): field order");
        out.resize(offset, 0);
    };
    auto real = [&](double v) {
        if (v1)
            put(out, float(v), s.order);
        else
            put(out, v, s.order);
    };
    put(out, std::int32_t(header), s.order);
    if (v1) {
        pad_to(40);
        for (auto d : s.dim)
            put(out, std::int16_t(d), s.order);
        pad_to(70);
        put(out, std::int16_t(s.datatype), s.order);
        pad_to(76);
    } else {
        const char magic[8] = {'n', '+', '2', '\0', '\r', '\n', '\032', '\n'};
        out.insert(out.end(), magic, magic + 8);
        put(out, std::int16_t(s.datatype), s.order);
        put(out, std::int16_t(0), s.order); // bitpix, unused by readers
        for (auto d : s.dim)
            put(out, std::int64_t(d), s.order);
        pad_to(104);
    }
    for (auto p : s.pixdim)
        real(p);
    const double offset = s.vox_offset < 0 ? double(header + 4) : s.vox_offset;
    if (v1)
        put(out, float(offset), s.order);
    else
        put(out, std::int64_t(offset), s.order);
    real(s.scl_slope);
    real(s.scl_inter);
    pad_to(v1 ? 252 : 344);
    if (v1) {
        put(out, std::int16_t(s.qform_code), s.order);
        put(out, std::int16_t(s.sform_code), s.order);
    } else {
        put(out, std::int32_t(s.qform_code), s.order);
        put(out, std::int32_t(s.sform_code), s.order);
    }
    for (auto q : s.quatern)
        real(q);
    for (auto q : s.qoffset)
        real(q);
    for (auto& row : s.srow)
        for (auto v : row)
            real(v);
    if (v1) {
        pad_to(344);
        const char magic[4] = {'n', '+', '1', '\0'};
        out.insert(out.end(), magic, magic + 4);
    }
    pad_to(header);
    out.resize(std::max<std::size_t>(header + 4, std::size_t(offset)), 0);
    out.insert(out.end(), data.begin(), data.end());
    return out;
}

double peak_rss_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0; // KiB on Linux
}

std::string inrimage_header(const std::string& lines, std::size_t size) {
    std::string header = "#INRIMAGE-4#{\n" + lines;
    if (header.size() + 4 > size)
        throw std::logic_error("inrimage_header(): the lines do not fit in " +
                               std::to_string(size) + " bytes");
    header.resize(size - 4, '\n');
    return header + "##}\n";
}

std::filesystem::path vtk_sample(const std::string& name) {
    return std::filesystem::path(VOLFUSE_IO_SAMPLES) / name;
}

void expect_vtk_sample_values(const Volume& v) {
    ASSERT_EQ(v.dims, glm::ivec3(5, 4, 3));
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 5; ++i)
                ASSERT_EQ(v.at(i, j, k), float(i + 10 * j + 100 * k - 150));
    EXPECT_EQ(v.min_value, -150.0f);
    EXPECT_EQ(v.max_value, 84.0f);
}

void expect_vtk_sample_geometry(const Volume& v) {
    EXPECT_EQ(v.world_from_index[0], glm::dvec4(0.5, 0, 0, 0));
    EXPECT_EQ(v.world_from_index[1], glm::dvec4(0, 2, 0, 0));
    EXPECT_EQ(v.world_from_index[2], glm::dvec4(0, 0, 3, 0));
    EXPECT_EQ(v.world_from_index[3], glm::dvec4(10, 20, 30, 1));
}

void expect_vtk_heart(const Volume& v, const std::filesystem::path& path,
                      const std::vector<double>& fractions) {
    // Expected numbers from VTK 9.1 (python3-vtk9): vtkStructuredPointsReader (heart.vtk) and
    // vtkXMLImageDataReader (heart.vti) on the same files,
    // GetDimensions/GetSpacing/GetOrigin/GetScalarRange/GetScalarComponentAsDouble.
    EXPECT_EQ(v.dims, glm::ivec3(32, 32, 12));
    EXPECT_EQ(v.source_type, VoxelType::F32);
    EXPECT_EQ(v.spacing(), glm::dvec3(1.0, 1.0, 4.0));
    EXPECT_EQ(glm::dvec3(v.world_from_index[3]), glm::dvec3(0.0));
    EXPECT_EQ(v.min_value, 0.0f);
    EXPECT_EQ(v.max_value, 255.0f);
    EXPECT_EQ(v.at(0, 0, 0), 16.0f);
    EXPECT_EQ(v.at(1, 0, 0), 15.0f);
    EXPECT_EQ(v.at(0, 1, 0), 18.0f);
    EXPECT_EQ(v.at(31, 31, 11), 18.0f);
    EXPECT_EQ(v.at(16, 16, 6), 85.0f);
    EXPECT_EQ(v.at(10, 20, 5), 215.0f);
    EXPECT_EQ(v.at(5, 3, 2), 5.0f);
    EXPECT_EQ(v.source, path.string());
    ASSERT_FALSE(fractions.empty());
    EXPECT_EQ(fractions.front(), 0.0);
    EXPECT_EQ(fractions.back(), 1.0);
}

} // namespace volfuse::testing
