// Tests of the NIfTI reader on real files (Colin27, nibabel's and dipy's samples) and on
// synthetic ones (both byte orders, both versions, each orientation rule, damage). Expected
// affines and voxel values of the real files were obtained with nibabel 5.0
// (img.affine, header.get_qform(), np.asanyarray(img.dataobj)[i, j, k]) and are hard-coded here.
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

#include <volfuse/error.hpp>
#include <volfuse/io.hpp>

#include "io/inflate_stream.hpp"
#include "io/nifti.hpp"
#include "io/readers.hpp"
#include "io_test_files.hpp"
#include "testing.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;
using testing::data_path;
using testing::NiftiSpec;

using testing::input_error;

// Compares the top three rows of `m` with `rows` (row-major, as nibabel prints an affine).
void expect_affine(const glm::dmat4& m, const double (&rows)[3][4], double tolerance) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(m[c][r], rows[r][c], tolerance) << "row " << r << " column " << c;
    EXPECT_EQ(m[0][3], 0.0);
    EXPECT_EQ(m[3][3], 1.0);
}

TEST(NiftiReal, Colin27) {
    const auto path = data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nifti(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(181, 217, 181));
    EXPECT_EQ(v.source_type, VoxelType::U8);
    EXPECT_EQ(v.source, path.string());
    // nibabel: sform_code 4, affine = identity axes, origin (-90, -125, -71).
    const double affine[3][4] = {{1, 0, 0, -90}, {0, 1, 0, -125}, {0, 0, 1, -71}};
    expect_affine(v.world_from_index, affine, 0.0);
    // nibabel: d[90,108,90] = 33, d[60,54,36] = 92, min 0, max 254, sum 317151210.
    EXPECT_EQ(v.at(90, 108, 90), 33.0f);
    EXPECT_EQ(v.at(60, 54, 36), 92.0f);
    EXPECT_EQ(v.at(180, 216, 180), 0.0f);
    EXPECT_EQ(v.min_value, 0.0f);
    EXPECT_EQ(v.max_value, 254.0f);
    double sum = 0.0;
    for (float x : v.values.to_floats())
        sum += x;
    EXPECT_EQ(sum, 317151210.0);
    // The world box: voxel centres at integer index, box over index [-0.5, n - 0.5].
    const Box3 box = world_bounds(v.world_from_index, v.dims);
    EXPECT_EQ(box.lo, glm::dvec3(-90.5, -125.5, -71.5));
    EXPECT_EQ(box.hi, glm::dvec3(90.5, 91.5, 109.5));
}

TEST(NiftiReal, BigEndianAnatomical) {
    const auto path = data_path("nibabel/anatomical.nii");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nifti(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(33, 41, 25));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    // nibabel: big-endian int16, sform_code 2.
    const double affine[3][4] = {{-2, 0, 0, 32}, {0, 2, 0, -40}, {0, 0, 2, -16}};
    expect_affine(v.world_from_index, affine, 0.0);
    EXPECT_EQ(v.at(0, 0, 0), 10712.0f);
    EXPECT_EQ(v.at(16, 20, 12), 11881.0f);
    EXPECT_EQ(v.at(32, 40, 24), 2971.0f);
    EXPECT_EQ(v.at(11, 10, 5), 11825.0f);
    EXPECT_EQ(v.min_value, -610.0f);
    EXPECT_EQ(v.max_value, 30393.0f);
}

// example4d.nii.gz and example_nifti2.nii.gz hold the same geometry (nibabel's sform, code 1).
const double kExample4dSform[3][4] = {{-2.0, 0.0, 0.0, 117.855102539062},
                                      {0.0, 1.973711490631, -0.355528235435, -35.722942352295},
                                      {0.0, 0.323207616806, 2.171081781387, -7.248798370361}};

TEST(NiftiReal, Nifti2FirstVolume) {
    const auto path = data_path("nibabel/example_nifti2.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nifti(path, {});
    // nibabel: shape (32, 20, 12, 2); the first volume is read.
    EXPECT_EQ(v.dims, glm::ivec3(32, 20, 12));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    expect_affine(v.world_from_index, kExample4dSform, 1e-9);
    EXPECT_EQ(v.at(0, 0, 0), 424.0f);
    EXPECT_EQ(v.at(16, 10, 6), 265.0f);
    EXPECT_EQ(v.at(31, 19, 11), 484.0f);
    EXPECT_EQ(v.at(10, 5, 2), 419.0f);
    EXPECT_EQ(v.min_value, 49.0f);
    EXPECT_EQ(v.max_value, 742.0f);
}

TEST(NiftiReal, FourDimensionalTakesTheFirstVolume) {
    const auto path = data_path("nibabel/example4d.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nifti(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(128, 96, 24)); // nibabel: (128, 96, 24, 2)
    expect_affine(v.world_from_index, kExample4dSform, 1e-9);
    EXPECT_EQ(v.at(64, 48, 12), 265.0f);
    EXPECT_EQ(v.at(42, 24, 4), 452.0f);
    EXPECT_EQ(v.min_value, 0.0f);
    EXPECT_EQ(v.max_value, 1162.0f);
}

TEST(NiftiReal, QformOfExample4d) {
    // The same header with sform_code set to 0 must give nibabel's get_qform() (qfac -1).
    const auto path = data_path("nibabel/example4d.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Bytes compressed = read_file(path);
    InflateStream stream(compressed, path.string());
    Bytes header(kNiftiHeaderBytes);
    header.resize(stream.read(header));
    header[254] = header[255] = 0; // sform_code (little-endian int16 at offset 254)
    const NiftiHeader h = parse_nifti_header(header, "example4d");
    EXPECT_EQ(h.orientation, NiftiOrientation::Qform);
    const double qform[3][4] = {
        {-1.999999995978, 0.000010282397, 0.000139059804, 117.855102539062},
        {-0.000010282397, 1.973711438036, -0.355528224752, -35.722942352295},
        {0.000126418055, 0.323207610149, 2.171081683334, -7.248798370361}};
    expect_affine(h.world_from_index, qform, 1e-6);
    EXPECT_EQ(h.vox_offset, 416u); // one extension after the header
    EXPECT_EQ(h.volumes, 2);
}

TEST(NiftiReal, DipyAnisotropicVoxels) {
    const auto path = data_path("dipy/aniso_vox.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nifti(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(58, 58, 24));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    // nibabel: column lengths of the sform 3.99999992, 3.99999995, 5.00000015 (4 x 4 x 5 mm).
    EXPECT_NEAR(v.spacing().x, 4.0, 1e-6);
    EXPECT_NEAR(v.spacing().y, 4.0, 1e-6);
    EXPECT_NEAR(v.spacing().z, 5.0, 1e-6);
    const double sform[3][4] = {
        {-3.999786615372, -0.000005817554, -0.051636058837, 118.763442993164},
        {0.023993905634, -3.25639295578, -2.903481006622, 132.198181152344},
        {-0.033626083285, -2.322908639908, 4.070274353027, 22.819555282593}};
    expect_affine(v.world_from_index, sform, 1e-9);
    EXPECT_EQ(v.at(29, 29, 12), 900.0f);
    EXPECT_EQ(v.at(19, 14, 4), 61.0f);
    EXPECT_EQ(v.at(57, 57, 23), 14.0f);
    EXPECT_EQ(v.max_value, 2149.0f);
}

TEST(NiftiReal, ScaleSlopeAndIntercept) {
    // functional.nii: int16 with scl_slope 0.0754069686 and scl_inter 3100.76171875; nibabel's
    // scaled values in float64: d[0,0,0] = 4004.137202501297, d[8,10,1] = 3865.7654151320457.
    const auto path = data_path("nibabel/functional.nii");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = read_nifti(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(17, 21, 3));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    EXPECT_NEAR(v.at(0, 0, 0), 4004.137202501297, 1e-3); // float32 keeps ~7 digits
    EXPECT_NEAR(v.at(8, 10, 1), 3865.7654151320457, 1e-3);
    EXPECT_NEAR(v.min_value, 762.5424365997314, 1e-3);
    EXPECT_NEAR(v.max_value, 5538.065757632256, 1e-3);
}

// --- synthetic files -----------------------------------------------------------------------

// 2 x 2 x 2 int16 voxels 0, -1, 2, -3, ... in `order`.
Bytes int16_ramp(io::Endian order) {
    Bytes data;
    for (int n = 0; n < 8; ++n)
        testing::put(data, std::int16_t(n % 2 ? -n : n), order);
    return data;
}

class NiftiSynthetic : public ::testing::TestWithParam<std::tuple<int, io::Endian, bool>> {};

TEST_P(NiftiSynthetic, ReadsEveryVersionOrderAndCompression) {
    auto [version, order, gzipped] = GetParam();
    testing::TempDir dir;
    NiftiSpec spec;
    spec.version = version;
    spec.order = order;
    spec.datatype = 4; // int16
    spec.pixdim = {1, 0.5, 0.75, 2, 0, 0, 0, 0};
    spec.sform_code = 2;
    spec.srow = {{{0, -0.75, 0, 10}, {0.5, 0, 0, -20}, {0, 0, 2, 30}}};
    Bytes file = testing::nifti_file(spec, int16_ramp(order));
    if (gzipped)
        file = testing::gzip_bytes(file);
    const auto path = dir / (gzipped ? "s.nii.gz" : "s.nii");
    testing::write_bytes(path, file);
    const Volume v = read_nifti(path, {});
    EXPECT_EQ(v.dims, glm::ivec3(2, 2, 2));
    EXPECT_EQ(v.source_type, VoxelType::I16);
    EXPECT_EQ(v.at(1, 0, 0), -1.0f);
    EXPECT_EQ(v.at(0, 1, 0), 2.0f);
    EXPECT_EQ(v.at(1, 1, 1), -7.0f);
    EXPECT_EQ(v.min_value, -7.0f);
    EXPECT_EQ(v.max_value, 6.0f);
    const double sform[3][4] = {{0, -0.75, 0, 10}, {0.5, 0, 0, -20}, {0, 0, 2, 30}};
    expect_affine(v.world_from_index, sform, 0.0);
}

INSTANTIATE_TEST_SUITE_P(VersionsOrders, NiftiSynthetic,
                         ::testing::Combine(::testing::Values(1, 2),
                                            ::testing::Values(io::Endian::Little, io::Endian::Big),
                                            ::testing::Bool()));

TEST(NiftiSynthetic, OrientationRuleSformThenQformThenPixdim) {
    NiftiSpec spec;
    spec.pixdim = {-1, 2, 3, 4, 0, 0, 0, 0};
    spec.srow = {{{1, 0, 0, 5}, {0, 1, 0, 6}, {0, 0, 1, 7}}};
    // A qform of 90 degrees about z: quaternion (a, b, c, d) = (cos 45, 0, 0, sin 45).
    spec.quatern = {0, 0, std::sqrt(0.5)};
    spec.qoffset = {-1, -2, -3};
    const Bytes data(8, 0);

    spec.sform_code = 1;
    spec.qform_code = 1;
    auto h = parse_nifti_header(testing::nifti_file(spec, data), "both");
    EXPECT_EQ(h.orientation, NiftiOrientation::Sform);
    EXPECT_EQ(h.world_from_index[3], glm::dvec4(5, 6, 7, 1));

    spec.sform_code = 0;
    h = parse_nifti_header(testing::nifti_file(spec, data), "qform");
    EXPECT_EQ(h.orientation, NiftiOrientation::Qform);
    // i -> +y * 2, j -> -x * 3, k -> -z * 4 (qfac = pixdim[0] = -1); float32 quaternion.
    const double qform[3][4] = {{0, -3, 0, -1}, {2, 0, 0, -2}, {0, 0, -4, -3}};
    expect_affine(h.world_from_index, qform, 1e-6);

    spec.qform_code = 0;
    h = parse_nifti_header(testing::nifti_file(spec, data), "pixdim");
    EXPECT_EQ(h.orientation, NiftiOrientation::Pixdim);
    const double scaling[3][4] = {{2, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 4, 0}};
    expect_affine(h.world_from_index, scaling, 0.0);
}

TEST(NiftiSynthetic, SlopeZeroMeansNoScaling) {
    NiftiSpec spec;
    spec.scl_slope = 0;
    spec.scl_inter = 100;
    auto h = parse_nifti_header(testing::nifti_file(spec, Bytes(8, 0)), "f");
    EXPECT_EQ(h.slope, 1.0);
    EXPECT_EQ(h.intercept, 0.0);
    spec.scl_slope = 2;
    h = parse_nifti_header(testing::nifti_file(spec, Bytes(8, 0)), "f");
    EXPECT_EQ(h.slope, 2.0);
    EXPECT_EQ(h.intercept, 100.0);
}

TEST(NiftiSynthetic, VoxOffsetZeroMeansAfterTheHeader) {
    testing::TempDir dir;
    NiftiSpec spec;
    spec.vox_offset = 0; // old writers; nibabel repairs it to 352
    Bytes data = {1, 2, 3, 4, 5, 6, 7, 8};
    testing::write_bytes(dir / "z.nii", testing::nifti_file(spec, data));
    const Volume v = read_nifti(dir / "z.nii", {});
    EXPECT_EQ(v.at(0, 0, 0), 1.0f);
    EXPECT_EQ(v.at(1, 1, 1), 8.0f);
}

TEST(NiftiErrors, TruncatedFilesNameWhatIsMissing) {
    testing::TempDir dir;
    NiftiSpec spec;
    spec.dim = {3, 10, 10, 10, 1, 1, 1, 1};
    const Bytes full = testing::nifti_file(spec, Bytes(1000, 9));
    // Cut in the voxels: raw and gzip.
    Bytes cut(full.begin(), full.end() - 1);
    testing::write_bytes(dir / "cut.nii", cut);
    auto message = input_error([&] { read_nifti(dir / "cut.nii", {}); });
    EXPECT_NE(message.find("cut.nii"), std::string::npos) << message;
    EXPECT_NE(message.find("expected 1000 bytes"), std::string::npos) << message;
    testing::write_bytes(dir / "cut.nii.gz", testing::gzip_bytes(cut));
    message = input_error([&] { read_nifti(dir / "cut.nii.gz", {}); });
    EXPECT_NE(message.find("ends after"), std::string::npos) << message;
    // Cut in the header.
    testing::write_bytes(dir / "head.nii", Bytes(full.begin(), full.begin() + 200));
    message = input_error([&] { read_nifti(dir / "head.nii", {}); });
    EXPECT_NE(message.find("truncated NIfTI-1 header: 200 of 348 bytes"), std::string::npos)
        << message;
    // A gzip stream cut in the middle of its compressed bytes.
    const Bytes gz = testing::gzip_bytes(full);
    testing::write_bytes(dir / "half.nii.gz", Bytes(gz.begin(), gz.begin() + 40));
    input_error([&] { read_nifti(dir / "half.nii.gz", {}); });
}

// Found by fuzz_nifti: an empty file reached memcpy(dst, nullptr, 0) (undefined behaviour).
TEST(NiftiErrors, EmptyFile) {
    testing::TempDir dir;
    testing::write_bytes(dir / "empty.nii", Bytes{});
    const std::string message = input_error([&] { read_nifti(dir / "empty.nii", {}); });
    EXPECT_NE(message.find("empty.nii"), std::string::npos) << message;
}

TEST(NiftiErrors, HugeDimensionsAreRefusedWithoutAllocating) {
    testing::TempDir dir;
    const double rss = testing::peak_rss_mib();
    NiftiSpec spec;
    spec.version = 2;
    spec.dim = {3, 100000, 100000, 100000, 1, 1, 1, 1};
    testing::write_bytes(dir / "huge.nii", testing::nifti_file(spec, Bytes(16, 0)));
    auto message = input_error([&] { read_nifti(dir / "huge.nii", {}); });
    EXPECT_NE(message.find("more than this machine's memory"), std::string::npos) << message;
    // 1000^3 voxels is under the limit but the file cannot hold them: refused from its size.
    spec.dim = {3, 1000, 1000, 1000, 1, 1, 1, 1};
    testing::write_bytes(dir / "lying.nii", testing::nifti_file(spec, Bytes(16, 0)));
    message = input_error([&] { read_nifti(dir / "lying.nii", {}); });
    EXPECT_NE(message.find("but the file is only"), std::string::npos) << message;
    testing::write_bytes(dir / "lying.nii.gz",
                         testing::gzip_bytes(testing::nifti_file(spec, Bytes(16, 0))));
    message = input_error([&] { read_nifti(dir / "lying.nii.gz", {}); });
    EXPECT_NE(message.find("can hold"), std::string::npos) << message;
    // Nothing sized from the claims was filled (memory, not time: a loaded machine made a 1 s
    // bound flaky).
    EXPECT_LT(testing::peak_rss_mib() - rss, 256.0);
}

TEST(NiftiErrors, GarbageAndUnsupportedHeaders) {
    auto parse = [](const Bytes& b) {
        return input_error([&] { parse_nifti_header(b, "g.nii"); });
    };
    EXPECT_NE(parse(Bytes(600, 0x41)).find("not a NIfTI file: sizeof_hdr is"), std::string::npos);
    EXPECT_NE(parse(Bytes(2, 0)).find("too short"), std::string::npos);
    NiftiSpec spec;
    Bytes b = testing::nifti_file(spec, Bytes(8, 0));
    b[345] = 'i'; // "ni1": the header of a .hdr/.img pair
    EXPECT_NE(parse(b).find(".hdr/.img pair"), std::string::npos);
    spec.datatype = 128;
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("RGB24"), std::string::npos);
    spec.datatype = 2;
    spec.dim = {5, 2, 2, 2, 1, 3, 1, 1};
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("more than 4 dimensions"),
              std::string::npos);
    spec.dim = {3, 2, -2, 2, 1, 1, 1, 1};
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("dim[2] = -2"), std::string::npos);
    spec.dim = {9, 2, 2, 2, 1, 1, 1, 1};
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("dim[0] = 9"), std::string::npos);
    spec.dim = {3, 2, 2, 2, 1, 1, 1, 1};
    spec.sform_code = 1; // all-zero srow: no volume
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("singular"), std::string::npos);
    spec.sform_code = 0;
    spec.pixdim = {1, 1, -1, 1, 0, 0, 0, 0};
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("pixdim[2]"), std::string::npos);
    spec.pixdim = {1, 1, 1, 1, 0, 0, 0, 0};
    spec.vox_offset = 100;
    EXPECT_NE(parse(testing::nifti_file(spec, {})).find("inside the header"), std::string::npos);
}

// Found by fuzz_nifti: a vox_offset past 2^64 was cast to a 64-bit offset (undefined
// behaviour); every offset past 2^53 is refused.
TEST(NiftiErrors, VoxOffsetBeyondAnyFile) {
    NiftiSpec spec;
    spec.order = io::native_endian();
    Bytes b = testing::nifti_file(spec, Bytes(8, 0));
    const float huge = 4.25846e37f;
    std::memcpy(b.data() + 108, &huge, sizeof huge); // vox_offset, in the machine's order
    const std::string message = input_error([&] { parse_nifti_header(b, "far.nii"); });
    EXPECT_NE(message.find("far.nii: vox_offset = 4.25846"), std::string::npos) << message;
    EXPECT_NE(message.find("at most 2^53"), std::string::npos) << message;
}

TEST(NiftiErrors, NotGzipButCorrupt) {
    testing::TempDir dir;
    Bytes gz = testing::gzip_bytes(testing::nifti_file(NiftiSpec{}, Bytes(8, 1)));
    for (std::size_t i = 12; i < gz.size() - 8; ++i)
        gz[i] = std::uint8_t(gz[i] * 31 + 7);
    testing::write_bytes(dir / "bad.nii.gz", gz);
    auto message = input_error([&] { read_nifti(dir / "bad.nii.gz", {}); });
    EXPECT_NE(message.find("bad.nii.gz"), std::string::npos) << message;
}

} // namespace
} // namespace volfuse::io
