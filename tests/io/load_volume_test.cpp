// Tests of load_volume(): dispatch by file name, progress reports, and the RAS contract of
// DESIGN.md §1: the same data written as NIfTI (RAS) and as NRRD in LPS land in the same place.
#include <gtest/gtest.h>
#include <sstream>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse {
namespace {

using testing::Bytes;
using testing::data_path;

using testing::input_error;

TEST(LoadVolume, DispatchesByExtension) {
    const auto nii = data_path("mricron/ch2.nii.gz");
    const auto nhdr = data_path("itk/BrainProtonDensitySliceBorder20.nhdr");
    const auto mha = data_path("itk/BrainProtonDensity3Slices.mha");
    VOLFUSE_REQUIRE_DATA(nii);
    VOLFUSE_REQUIRE_DATA(nhdr);
    VOLFUSE_REQUIRE_DATA(mha);
    EXPECT_EQ(load_volume(nii).dims, glm::ivec3(181, 217, 181));
    EXPECT_EQ(load_volume(nhdr).dims, glm::ivec3(221, 257, 1));
    EXPECT_EQ(load_volume(mha).dims, glm::ivec3(181, 217, 3));

    testing::TempDir dir;
    testing::write_bytes(dir / "x.RAW", Bytes{1, 2});
    testing::write_text(dir / "x.RAW.json", R"({"dims": [2, 1, 1], "type": "uint8"})");
    EXPECT_EQ(load_volume(dir / "x.RAW").values.to_floats(), (std::vector<float>{1, 2}));

    testing::write_text(dir / "x.png", "not a volume");
    auto message = input_error([&] { load_volume(dir / "x.png"); });
    EXPECT_NE(message.find("unknown volume format"), std::string::npos) << message;
    message = input_error([&] { load_volume(dir / "absent.nii"); });
    EXPECT_NE(message.find("absent.nii: no such file"), std::string::npos) << message;
}

TEST(LoadVolume, DispatchesInrimageByName) {
    // A 2 x 1 x 1 uint8 INRIMAGE-4 file, plain and gzipped; names in any case.
    const Bytes file =
        testing::concat(testing::to_bytes(testing::inrimage_header(
                            "XDIM=2\nYDIM=1\nZDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n")),
                        Bytes{7, 9});
    testing::TempDir dir;
    testing::write_bytes(dir / "a.inr", file);
    testing::write_bytes(dir / "b.INR.GZ", testing::gzip_bytes(file));
    for (const char* name : {"a.inr", "b.INR.GZ"}) {
        const Volume v = load_volume(dir / name);
        EXPECT_EQ(v.source_type, VoxelType::U8) << name;
        EXPECT_EQ(v.values.to_floats(), (std::vector<float>{7, 9})) << name;
    }
}

TEST(LoadVolume, ReportsProgressFromZeroToOne) {
    const auto nii = data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(nii);
    std::vector<double> calls;
    load_volume(nii, [&](double f) { calls.push_back(f); });
    ASSERT_GE(calls.size(), 5u); // 7.1 M voxels in 1 M-voxel chunks: 8 reports and the start
    EXPECT_EQ(calls.front(), 0.0);
    EXPECT_EQ(calls.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(calls.begin(), calls.end()));
}

// Writes an LPS NRRD (gzip, uint8 or int16) whose axes and origin are those of `ras` with x and
// y negated: the same patient geometry described from the other side.
void write_lps_nrrd(const std::filesystem::path& path, const glm::dmat4& ras,
                    const glm::ivec3& dims, const char* type, const Bytes& voxels) {
    std::ostringstream h;
    h.precision(17);
    auto vec = [&](const glm::dvec4& c) { h << "(" << -c.x << "," << -c.y << "," << c.z << ")"; };
    h << "NRRD0004\ntype: " << type << "\ndimension: 3\nspace: left-posterior-superior\n"
      << "sizes: " << dims.x << " " << dims.y << " " << dims.z << "\nspace directions: ";
    vec(ras[0]);
    h << " ";
    vec(ras[1]);
    h << " ";
    vec(ras[2]);
    h << "\nspace origin: ";
    vec(ras[3]);
    h << "\nendian: little\nencoding: gzip\n\n";
    testing::write_bytes(path,
                         testing::concat(testing::to_bytes(h.str()), testing::gzip_bytes(voxels)));
}

void expect_same_placement(const Volume& a, const Volume& b) {
    ASSERT_EQ(a.dims, b.dims);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(a.world_from_index[c][r], b.world_from_index[c][r], 1e-6) << c << r;
    EXPECT_EQ(a.values.to_floats(), b.values.to_floats());
    // The voxel at any world point is the same one in both.
    const glm::dvec3 points[] = {{0.3, -1.2, 2.0}, {4.0, 1.0, -3.5}, {-2.0, 2.5, 0.5}};
    for (const auto& p : points) {
        glm::dvec3 ia(glm::inverse(a.world_from_index) * glm::dvec4(p, 1.0));
        glm::dvec3 ib(glm::inverse(b.world_from_index) * glm::dvec4(p, 1.0));
        EXPECT_NEAR(sample_trilinear(a, ia), sample_trilinear(b, ib), 1e-4);
    }
}

TEST(LoadVolume, NiftiRasAndLpsNrrdLandInTheSamePlace) {
    testing::TempDir dir;
    // An oblique 4 x 3 x 2 grid; numbers exact in float32 so both files hold the same matrix.
    testing::NiftiSpec spec;
    spec.dim = {3, 4, 3, 2, 1, 1, 1, 1};
    spec.datatype = 4; // int16
    spec.sform_code = 1;
    spec.srow = {{{0.5, -1.0, 0.25, -3.5}, {1.0, 0.5, 0.0, 2.25}, {0.0, 0.25, 2.0, -1.0}}};
    Bytes voxels;
    for (int n = 0; n < 24; ++n)
        testing::put(voxels, std::int16_t(n * n - 40), io::Endian::Little);
    testing::write_bytes(dir / "g.nii", testing::nifti_file(spec, voxels));
    const Volume nifti = load_volume(dir / "g.nii");
    write_lps_nrrd(dir / "g.nrrd", nifti.world_from_index, nifti.dims, "short", voxels);
    const Volume nrrd = load_volume(dir / "g.nrrd");
    expect_same_placement(nifti, nrrd);
    // And the RAS matrix is the sform itself (column 3 = origin).
    EXPECT_EQ(nifti.world_from_index[3], glm::dvec4(-3.5, 2.25, -1.0, 1.0));
    EXPECT_EQ(nifti.world_from_index[1], glm::dvec4(-1.0, 0.5, 0.25, 0.0));
}

TEST(LoadVolume, Colin27AsLpsNrrdMatchesTheNifti) {
    const auto nii = data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(nii);
    const Volume nifti = load_volume(nii);
    Bytes voxels(nifti.values.size());
    for (std::size_t n = 0; n < voxels.size(); ++n)
        voxels[n] = std::uint8_t(nifti.values[n]);
    testing::TempDir dir;
    write_lps_nrrd(dir / "colin-lps.nrrd", nifti.world_from_index, nifti.dims, "uchar", voxels);
    const Volume nrrd = load_volume(dir / "colin-lps.nrrd");
    expect_same_placement(nifti, nrrd);
    EXPECT_EQ(world_bounds(nrrd.world_from_index, nrrd.dims).lo, glm::dvec3(-90.5, -125.5, -71.5));
}

} // namespace
} // namespace volfuse
