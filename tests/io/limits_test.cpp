// Resource limits of the volume readers (README, "Limits"), one test per class of allocation
// sized from a file's claims: each input is refused within a second, with a message naming the
// file and what it claims, before anything that size is filled (refused_quickly()). The mesh,
// streamline, DICOM and scene classes are tested beside their readers (ResourceLimits in
// mesh_damaged_test.cpp and lines_test.cpp, DicomLimits in dicom_test.cpp, SceneLimits in
// tests/scene/scene_test.cpp).
#include <gtest/gtest.h>
#include <random>

#include <volfuse/io.hpp>

#include "io_test_files.hpp"

namespace volfuse {
namespace {

using testing::Bytes;
using testing::refused_quickly;

// A gzip bomb: a NIfTI-1 header claiming 2048 x 2048 x 1024 uint16 voxels (8 GiB), gzipped
// with 64 MiB of zeros behind it into a file of about 64 KiB. Deflate inflates at most 1032
// bytes from one, so the file cannot hold the voxels: refused before inflating anything (or,
// on a machine of less than 8 GiB, by the memory limit).
TEST(VolumeLimits, AGzipBombIsRefusedAtOnce) {
    testing::NiftiSpec spec;
    spec.dim = {3, 2048, 2048, 1024, 1, 1, 1, 1};
    spec.datatype = 512; // uint16
    const Bytes file = testing::gzip_bytes(testing::nifti_file(spec, Bytes(64 << 20, 0)));
    ASSERT_LT(file.size(), 100000u);
    testing::TempDir dir;
    testing::write_bytes(dir / "bomb.nii.gz", file);
    const std::string message = testing::input_error([&] { load_volume(dir / "bomb.nii.gz"); });
    EXPECT_TRUE(message.find("can hold") != std::string::npos ||
                message.find("more than this machine's memory") != std::string::npos)
        << message;
    EXPECT_TRUE(refused_quickly([&] { load_volume(dir / "bomb.nii.gz"); },
                                (dir / "bomb.nii.gz").string() + ": "));
}

// NRRD sizes that disagree with the data: raw data too short, gzip data that cannot inflate to
// the sizes, and gzip data that could but ends early (the voxels are taken as they inflate).
TEST(VolumeLimits, NrrdSizesMustAgreeWithTheData) {
    testing::TempDir dir;
    const auto nrrd = [&](const std::string& name, const std::string& sizes,
                          const std::string& encoding, const Bytes& data) {
        const Bytes header =
            testing::to_bytes("NRRD0004\ntype: uint8\ndimension: 3\nsizes: " + sizes +
                              "\nencoding: " + encoding + "\n\n");
        testing::write_bytes(dir / name, testing::concat(header, data));
        return dir / name;
    };
    const auto raw = nrrd("raw.nrrd", "1024 1024 1024", "raw", Bytes(10, 0));
    EXPECT_TRUE(refused_quickly([&] { load_volume(raw); },
                                "raw.nrrd: expected 1073741824 bytes of voxel data"));
    const auto lying =
        nrrd("lying.nrrd", "1024 1024 1024", "gzip", testing::gzip_bytes(Bytes(100, 0)));
    EXPECT_TRUE(refused_quickly([&] { load_volume(lying); },
                                "lying.nrrd: expected 1073741824 bytes after decompression, more "
                                "than the"));
    Bytes noise(1100000); // 1.1 MB of gzip may inflate to 1.1 GB
    std::mt19937 random(14);
    for (std::uint8_t& b : noise)
        b = std::uint8_t(random());
    const auto short_gzip =
        nrrd("short.nrrd", "1024 1024 1024", "gzip", testing::gzip_bytes(noise));
    EXPECT_TRUE(refused_quickly([&] { load_volume(short_gzip); },
                                "short.nrrd: compressed voxel data ends after 1100000 bytes of the "
                                "1073741824 bytes expected"));
}

} // namespace
} // namespace volfuse
