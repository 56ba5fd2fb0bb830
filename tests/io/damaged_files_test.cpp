// Damaged-file tests: valid NIfTI, NRRD, MetaImage and INRIMAGE-4 files with bytes overwritten at
// random (fixed seed) must either load a volume that keeps the Volume contract or throw InputError;
// nothing else (no crash, no other exception, no read past a buffer under the sanitizers).
#include <gtest/gtest.h>
#include <random>

#include <volfuse/error.hpp>

#include "io/readers.hpp"
#include "io_test_files.hpp"

namespace volfuse::io {
namespace {

using testing::Bytes;

struct Outcome {
    int loaded = 0;
    int refused = 0;
};

// Writes `trials` damaged copies of `original` (a few bytes overwritten in its first
// `damage_span` bytes) to `path` and reads each with `reader`.
template <class Reader>
Outcome damage_and_read(const Bytes& original, std::size_t damage_span,
                        const std::filesystem::path& path, int trials, Reader reader) {
    std::mt19937 random(12345);
    Outcome outcome;
    for (int t = 0; t < trials; ++t) {
        Bytes damaged = original;
        const int edits = 1 + int(random() % 4);
        for (int e = 0; e < edits; ++e) {
            std::size_t at = random() % damage_span;
            // Half the edits write printable characters, so text headers stay half-readable.
            damaged[at] = std::uint8_t(t % 2 ? ' ' + random() % 90 : random() % 256);
        }
        if (t % 5 == 0)
            damaged.resize(random() % damaged.size()); // also cut some short
        testing::write_bytes(path, damaged);
        try {
            const Volume v = reader(path, Progress{});
            EXPECT_EQ(v.values.size(), v.voxel_count()) << "trial " << t;
            EXPECT_GE(v.dims.x, 1);
            ++outcome.loaded;
        } catch (const InputError&) {
            ++outcome.refused;
        }
    }
    return outcome;
}

TEST(DamagedFiles, Nifti) {
    testing::TempDir dir;
    testing::NiftiSpec spec;
    spec.dim = {3, 4, 3, 2, 1, 1, 1, 1};
    spec.datatype = 16; // float32
    spec.sform_code = 1;
    spec.srow = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
    Bytes data;
    for (int n = 0; n < 24; ++n)
        testing::put(data, float(n), Endian::Little);
    const Bytes file = testing::nifti_file(spec, data);
    auto outcome = damage_and_read(file, 352, dir / "d.nii", 250, read_nifti);
    EXPECT_EQ(outcome.loaded + outcome.refused, 250);
    EXPECT_GT(outcome.refused, 0);
    EXPECT_GT(outcome.loaded, 0); // damage to unused header bytes is harmless
    const Bytes gz = testing::gzip_bytes(file);
    outcome = damage_and_read(gz, gz.size(), dir / "d.nii.gz", 100, read_nifti);
    EXPECT_EQ(outcome.loaded + outcome.refused, 100);
}

TEST(DamagedFiles, Nrrd) {
    testing::TempDir dir;
    const std::string header = "NRRD0004\ntype: short\ndimension: 3\nsizes: 3 2 2\n"
                               "space: left-posterior-superior\n"
                               "space directions: (0,2,0) (-1.5,0,0) (0,0,3)\n"
                               "space origin: (10,20,30)\nendian: big\nencoding: raw\n\n";
    const Bytes file = testing::concat(testing::to_bytes(header), Bytes(24, 1));
    auto outcome = damage_and_read(file, header.size(), dir / "d.nrrd", 250, read_nrrd);
    EXPECT_EQ(outcome.loaded + outcome.refused, 250);
    EXPECT_GT(outcome.refused, 0);
}

TEST(DamagedFiles, MetaImage) {
    testing::TempDir dir;
    const std::string header = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\n"
                               "ElementType = MET_SHORT\nElementSpacing = 0.5 1 2\n"
                               "Offset = 10 20 30\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
                               "CompressedData = True\nElementDataFile = LOCAL\n";
    const Bytes file =
        testing::concat(testing::to_bytes(header), testing::zlib_bytes(Bytes(16, 3)));
    auto outcome = damage_and_read(file, file.size(), dir / "d.mha", 250, read_metaimage);
    EXPECT_EQ(outcome.loaded + outcome.refused, 250);
    EXPECT_GT(outcome.refused, 0);
}

TEST(DamagedFiles, Inrimage) {
    testing::TempDir dir;
    const std::string header = testing::inrimage_header(
        "XDIM=3\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=signed fixed\nPIXSIZE=16 bits\nSCALE=2**0\n"
        "CPU=sun\nVX=0.5\nVY=1\nVZ=2\nTX=10\nTY=20\nTZ=30\n#GEOMETRY=CARTESIAN\n");
    const Bytes file = testing::concat(testing::to_bytes(header), Bytes(24, 1));
    // The keys, not the newlines padding the header.
    auto outcome = damage_and_read(file, header.find("\n\n"), dir / "d.inr", 250, read_inrimage);
    EXPECT_EQ(outcome.loaded + outcome.refused, 250);
    EXPECT_GT(outcome.refused, 0);
    EXPECT_GT(outcome.loaded, 0); // damage to a comment or a digit of a size is harmless
    const Bytes gz = testing::gzip_bytes(file);
    outcome = damage_and_read(gz, gz.size(), dir / "d.inr.gz", 100, read_inrimage);
    EXPECT_EQ(outcome.loaded + outcome.refused, 100);
}

} // namespace
} // namespace volfuse::io
