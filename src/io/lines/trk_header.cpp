// The TrackVis header (see trk_header.hpp). Field offsets are those of the TrackVis file format
// page (trackvis.org/docs/?subsect=fileformat); the voxel order rules follow nibabel's
// streamlines.trk, which is what most tractography tools write and read against.
#include "io/lines/trk_header.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <string_view>

#include <volfuse/error.hpp>

#include "io/mesh/mesh_common.hpp"

namespace volfuse::io {

namespace {

// Byte offsets of the fields read (the others are names, padding and the DICOM orientation).
constexpr std::size_t kDim = 6;           // int16[3]
constexpr std::size_t kVoxelSize = 12;    // float32[3]
constexpr std::size_t kNScalars = 36;     // int16
constexpr std::size_t kNProperties = 238; // int16
constexpr std::size_t kVoxToRas = 440;    // float32[4][4], row-major
constexpr std::size_t kVoxelOrder = 948;  // char[4]
constexpr std::size_t kCount = 988;       // int32
constexpr std::size_t kVersion = 992;     // int32
constexpr std::size_t kHdrSize = 996;     // int32, 1000

// One image axis as a world (RAS+) axis and a direction: +1 towards R, A or S.
struct AxisCode {
    int world = 0;
    int sign = 1;
};
using AxisCodes = std::array<AxisCode, 3>;

std::string field(const std::string& file, std::size_t offset, const char* name) {
    return at_byte(file, offset) + " (" + name + ")";
}

AxisCodes parse_voxel_order(const std::string& order, const std::string& where) {
    AxisCodes codes;
    bool seen[3] = {false, false, false};
    for (int i = 0; i < 3; ++i) {
        const char c = order.size() == 3 ? order[std::size_t(i)] : '?';
        const std::string_view letters = "LRPAIS";
        const std::size_t k = letters.find(char(std::toupper(static_cast<unsigned char>(c))));
        if (k == std::string_view::npos || seen[k / 2])
            throw InputError(where, "'" + order +
                                        "': expected three letters naming each of the axes once, "
                                        "one of L/R, P/A and I/S each (e.g. LPS or RAS)");
        seen[k / 2] = true;
        codes[std::size_t(i)] = {int(k / 2), k % 2 == 1 ? 1 : -1};
    }
    return codes;
}

// The world axis and direction of each column of `m`'s 3x3 part, taking the largest remaining
// direction cosine first (what nibabel's aff2axcodes gives for all but strongly sheared
// matrices). Throws when a column is zero or not finite.
AxisCodes affine_axis_codes(const glm::dmat4& m, const std::string& where) {
    double cosines[3][3]; // [column][world row]
    for (int c = 0; c < 3; ++c) {
        const glm::dvec3 column(m[c]);
        const double length = glm::length(column);
        if (!(length > 0.0) || !std::isfinite(length))
            throw InputError(where, "vox_to_ras column " + std::to_string(c) +
                                        " has no direction: expected an invertible matrix");
        for (int r = 0; r < 3; ++r)
            cosines[c][r] = column[r] / length;
    }
    AxisCodes codes;
    bool column_done[3] = {false, false, false}, row_done[3] = {false, false, false};
    for (int step = 0; step < 3; ++step) {
        int best_c = -1, best_r = -1;
        double best = 0.0;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                if (!column_done[c] && !row_done[r] && std::abs(cosines[c][r]) > best)
                    best = std::abs(cosines[c][r]), best_c = c, best_r = r;
        if (best_c < 0)
            throw InputError(where, "vox_to_ras: the axis directions cannot be determined "
                                    "(expected an invertible matrix)");
        column_done[best_c] = row_done[best_r] = true;
        codes[std::size_t(best_c)] = {best_r, cosines[best_c][best_r] > 0.0 ? 1 : -1};
    }
    return codes;
}

} // namespace

TrkHeader read_trk_header(std::span<const std::uint8_t> bytes, const std::string& file) {
    if (bytes.size() < kTrkHeaderBytes)
        throw InputError(file, "file is " + std::to_string(bytes.size()) +
                                   " bytes: expected a TrackVis header of 1000 bytes");
    if (std::memcmp(bytes.data(), "TRACK", 5) != 0)
        throw InputError(field(file, 0, "id_string"), "expected 'TRACK'");
    TrkHeader header;
    ByteReader reader(bytes, file, Endian::Little);
    reader.seek(kHdrSize);
    if (reader.i32() != std::int32_t(kTrkHeaderBytes)) {
        reader.set_order(Endian::Big);
        reader.seek(kHdrSize);
        const std::int32_t big = reader.i32();
        if (big != std::int32_t(kTrkHeaderBytes)) {
            reader.set_order(Endian::Little);
            reader.seek(kHdrSize);
            throw InputError(field(file, kHdrSize, "hdr_size"),
                             std::to_string(reader.i32()) + " (little-endian) or " +
                                 std::to_string(big) +
                                 " (big-endian): expected 1000 in either byte order");
        }
        header.order = Endian::Big;
    }

    reader.seek(kVersion);
    header.version = reader.i32();
    if (header.version < 1 || header.version > 3)
        throw InputError(field(file, kVersion, "version"),
                         std::to_string(header.version) + ": expected 1, 2 or 3");
    if (header.version == 3)
        header.version = 2; // nibabel reads version 3 as 2: the fields read here are the same

    reader.seek(kDim);
    for (int i = 0; i < 3; ++i)
        header.dim[i] = reader.i16();
    reader.seek(kVoxelSize);
    for (int i = 0; i < 3; ++i) {
        header.voxel_size[i] = reader.f32();
        if (!(header.voxel_size[i] > 0.0) || !std::isfinite(header.voxel_size[i]))
            throw InputError(field(file, kVoxelSize + 4 * std::size_t(i), "voxel_size"),
                             std::to_string(header.voxel_size[i]) +
                                 ": expected a finite size > 0 mm");
    }
    reader.seek(kNScalars);
    header.n_scalars = reader.i16();
    reader.seek(kNProperties);
    header.n_properties = reader.i16();
    if (header.n_scalars < 0)
        throw InputError(field(file, kNScalars, "n_scalars"),
                         std::to_string(header.n_scalars) + ": expected 0 or more");
    if (header.n_properties < 0)
        throw InputError(field(file, kNProperties, "n_properties"),
                         std::to_string(header.n_properties) + ": expected 0 or more");

    reader.seek(kVoxToRas);
    double m[4][4];
    for (auto& row : m)
        for (double& v : row)
            v = reader.f32();
    header.vox_to_ras_recorded = header.version >= 2 && m[3][3] != 0.0;
    if (header.vox_to_ras_recorded) {
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) {
                if (!std::isfinite(m[r][c]))
                    throw InputError(
                        field(file, kVoxToRas + 4 * std::size_t(4 * r + c), "vox_to_ras"),
                        "expected finite numbers");
                header.vox_to_ras[c][r] = m[r][c]; // glm is column-major
            }
        if (m[3][0] != 0.0 || m[3][1] != 0.0 || m[3][2] != 0.0 || m[3][3] != 1.0)
            throw InputError(field(file, kVoxToRas + 48, "vox_to_ras"),
                             "bottom row (" + std::to_string(m[3][0]) + ", " +
                                 std::to_string(m[3][1]) + ", " + std::to_string(m[3][2]) + ", " +
                                 std::to_string(m[3][3]) + "): expected (0, 0, 0, 1)");
    } else {
        header.vox_to_ras = glm::dmat4(1.0);
        for (int i = 0; i < 3; ++i)
            header.vox_to_ras[i][i] = header.voxel_size[i];
    }

    const char* order = reinterpret_cast<const char*>(bytes.data() + kVoxelOrder);
    header.voxel_order = std::string(order, strnlen(order, 4));
    while (!header.voxel_order.empty() && header.voxel_order.back() == ' ')
        header.voxel_order.pop_back();
    if (header.voxel_order.empty())
        header.voxel_order = "LPS"; // TrackVis's default, as nibabel assumes
    parse_voxel_order(header.voxel_order, field(file, kVoxelOrder, "voxel_order"));

    reader.seek(kCount);
    header.count = reader.i32();
    if (header.count < 0)
        throw InputError(field(file, kCount, "n_count"),
                         std::to_string(header.count) + ": expected 0 (unknown) or more");
    return header;
}

glm::dmat4 trackvis_to_rasmm(const TrkHeader& header, const std::string& file) {
    const AxisCodes from = parse_voxel_order(header.voxel_order, file);
    const AxisCodes to = affine_axis_codes(header.vox_to_ras, field(file, kVoxToRas, "vox_to_ras"));
    // voxel mm -> voxel index in the voxel_order axes (voxel centres at integers).
    glm::dmat4 to_voxels(1.0);
    for (int i = 0; i < 3; ++i) {
        to_voxels[i][i] = 1.0 / header.voxel_size[i];
        to_voxels[3][i] = -0.5;
    }
    // voxel_order axis k -> the vox_to_ras axis j along the same world axis, flipped when
    // the directions differ. (nibabel 5.0 composes the inverse permutation here, which only
    // differs for cyclic reorderings such as ASR against RAS.)
    glm::dmat4 reorder(0.0);
    reorder[3][3] = 1.0;
    for (int k = 0; k < 3; ++k) {
        int j = 0;
        while (to[std::size_t(j)].world != from[std::size_t(k)].world)
            ++j;
        if (to[std::size_t(j)].sign == from[std::size_t(k)].sign) {
            reorder[k][j] = 1.0;
        } else {
            if (header.dim[k] < 1)
                throw InputError(field(file, kDim + 2 * std::size_t(k), "dim"),
                                 std::to_string(header.dim[k]) +
                                     ": expected a size >= 1 (voxel_order " + header.voxel_order +
                                     " flips this axis against vox_to_ras)");
            reorder[k][j] = -1.0;
            reorder[3][j] = double(header.dim[k] - 1);
        }
    }
    return header.vox_to_ras * reorder * to_voxels;
}

} // namespace volfuse::io
