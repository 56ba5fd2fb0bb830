// NIfTI-1 / NIfTI-2 reader. The two versions differ only in field widths and offsets, so both
// are read into one set of raw fields (RawFields) and interpreted by the same code. Offsets are
// those of nifti1.h and nifti2.h (and of nibabel's header dtypes).
#include "io/nifti.hpp"

#include <array>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>

#include <volfuse/error.hpp>

#include "io/inflate_stream.hpp"
#include "io/orientation.hpp"
#include "io/readers.hpp"
#include "io/voxel_payload.hpp"

namespace volfuse::io {

namespace {

constexpr std::size_t kHeader1 = 348;
constexpr std::size_t kHeader2 = 540;
constexpr double kMaxVoxOffset = 9007199254740992.0; // 2^53 bytes

// `value` as the shortest text that reads back as it (4.2e+37, not 38 digits).
std::string number_text(double value) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

// The header fields volfuse uses, widened to the NIfTI-2 types.
struct RawFields {
    std::array<std::int64_t, 8> dim{};
    std::int32_t datatype = 0;
    std::array<double, 8> pixdim{};
    double vox_offset = 0.0;
    double scl_slope = 0.0;
    double scl_inter = 0.0;
    std::int32_t qform_code = 0;
    std::int32_t sform_code = 0;
    double quatern[3]{}; // b, c, d
    double qoffset[3]{}; // x, y, z
    double srow[3][4]{}; // srow_x, srow_y, srow_z
};

std::uint32_t swap32(std::uint32_t v) {
    return __builtin_bswap32(v);
}

RawFields read_fields_1(ByteReader& in) {
    RawFields f;
    in.seek(40);
    for (auto& d : f.dim)
        d = in.i16();
    in.seek(70);
    f.datatype = in.i16();
    in.seek(76);
    for (auto& p : f.pixdim)
        p = in.f32();
    f.vox_offset = in.f32();
    f.scl_slope = in.f32();
    f.scl_inter = in.f32();
    in.seek(252);
    f.qform_code = in.i16();
    f.sform_code = in.i16();
    for (auto& q : f.quatern)
        q = in.f32();
    for (auto& q : f.qoffset)
        q = in.f32();
    for (auto& row : f.srow)
        for (auto& v : row)
            v = in.f32();
    return f;
}

RawFields read_fields_2(ByteReader& in) {
    RawFields f;
    in.seek(12);
    f.datatype = in.i16();
    in.seek(16);
    for (auto& d : f.dim)
        d = in.i64();
    in.seek(104);
    for (auto& p : f.pixdim)
        p = in.f64();
    std::int64_t offset = in.i64();
    f.vox_offset = offset < 0 ? -1.0 : double(offset);
    f.scl_slope = in.f64();
    f.scl_inter = in.f64();
    in.seek(344);
    f.qform_code = in.i32();
    f.sform_code = in.i32();
    for (auto& q : f.quatern)
        q = in.f64();
    for (auto& q : f.qoffset)
        q = in.f64();
    for (auto& row : f.srow)
        for (auto& v : row)
            v = in.f64();
    return f;
}

VoxelType voxel_type(std::int32_t datatype, const std::string& where) {
    switch (datatype) {
    case 2:
        return VoxelType::U8;
    case 4:
        return VoxelType::I16;
    case 8:
        return VoxelType::I32;
    case 16:
        return VoxelType::F32;
    case 64:
        return VoxelType::F64;
    case 256:
        return VoxelType::I8;
    case 512:
        return VoxelType::U16;
    case 768:
        return VoxelType::U32;
    }
    const char* name = "unknown";
    switch (datatype) {
    case 1:
        name = "binary";
        break;
    case 32:
        name = "complex64";
        break;
    case 128:
        name = "RGB24";
        break;
    case 1024:
        name = "int64";
        break;
    case 1280:
        name = "uint64";
        break;
    case 1536:
        name = "float128";
        break;
    case 1792:
        name = "complex128";
        break;
    case 2048:
        name = "complex256";
        break;
    case 2304:
        name = "RGBA32";
        break;
    }
    throw InputError(where, "datatype " + std::to_string(datatype) + " (" + name +
                                ") is not supported; expected uint8, int8, uint16, int16, "
                                "uint32, int32, float32 or float64");
}

// A pixdim used as a voxel size: positive and finite. A single-slice axis written with 0 (as
// many 2-D writers do) has no spacing to measure and gets 1.
double voxel_size(const RawFields& f, int axis, const std::string& where, const char* rule) {
    double size = f.pixdim[axis];
    if (size == 0.0 && f.dim[axis] <= 1)
        return 1.0;
    if (!(size > 0.0) || !std::isfinite(size))
        throw InputError(where, "pixdim[" + std::to_string(axis) + "] = " + std::to_string(size) +
                                    ": expected a positive voxel size (used by the " + rule + ")");
    return size;
}

// The qform as nibabel computes it: a = sqrt(1 - b^2 - c^2 - d^2) (0 when rounding makes that
// slightly negative), the rotation of the quaternion normalised by its norm, columns scaled by
// pixdim[1..3] and the k axis also by qfac = pixdim[0] < 0 ? -1 : 1. (nifti1_io instead sets
// a = 0 whenever a^2 < 1e-7, which moves axes by up to ~1e-4 of a rotation; nibabel is the
// reference the tests hold us to.)
glm::dmat4 qform_matrix(const RawFields& f, const std::string& where) {
    const double b = f.quatern[0], c = f.quatern[1], d = f.quatern[2];
    const double a2 = 1.0 - (b * b + c * c + d * d);
    if (!std::isfinite(a2) || a2 < -3.0 * double(FLT_EPSILON))
        throw InputError(where, "quatern_b/c/d do not form a rotation (b^2 + c^2 + d^2 > 1)");
    const double a = a2 > 0.0 ? std::sqrt(a2) : 0.0;
    const double norm = a * a + b * b + c * c + d * d;
    const double s = 2.0 / norm;
    const double x = b * s, y = c * s, z = d * s;
    glm::dmat3 r; // columns
    r[0] = {1.0 - (c * y + d * z), b * y + a * z, b * z - a * y};
    r[1] = {b * y - a * z, 1.0 - (b * x + d * z), c * z + a * x};
    r[2] = {b * z + a * y, c * z - a * x, 1.0 - (b * x + c * y)};
    const double qfac = f.pixdim[0] < 0.0 ? -1.0 : 1.0;
    return affine_from_axes(r[0] * voxel_size(f, 1, where, "qform"),
                            r[1] * voxel_size(f, 2, where, "qform"),
                            r[2] * (voxel_size(f, 3, where, "qform") * qfac),
                            {f.qoffset[0], f.qoffset[1], f.qoffset[2]});
}

glm::dmat4 sform_matrix(const RawFields& f) {
    glm::dmat4 m(1.0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            m[c][r] = f.srow[r][c];
    return m;
}

} // namespace

NiftiHeader parse_nifti_header(std::span<const std::uint8_t> bytes, const std::string& where) {
    if (bytes.size() < 4)
        throw InputError(where, "file is " + std::to_string(bytes.size()) +
                                    " bytes, too short for a NIfTI header");
    std::uint32_t sizeof_hdr;
    std::memcpy(&sizeof_hdr, bytes.data(), 4);
    NiftiHeader h;
    const Endian native = native_endian();
    const Endian swapped = native == Endian::Little ? Endian::Big : Endian::Little;
    if (sizeof_hdr == kHeader1 || sizeof_hdr == kHeader2) {
        h.byte_order = native;
    } else if (swap32(sizeof_hdr) == kHeader1 || swap32(sizeof_hdr) == kHeader2) {
        h.byte_order = swapped;
        sizeof_hdr = swap32(sizeof_hdr);
    } else {
        throw InputError(where, "not a NIfTI file: sizeof_hdr is " + std::to_string(sizeof_hdr) +
                                    ", expected 348 (NIfTI-1) or 540 (NIfTI-2) in either byte "
                                    "order");
    }
    h.version = sizeof_hdr == kHeader1 ? 1 : 2;
    const std::size_t header_size = h.version == 1 ? kHeader1 : kHeader2;
    if (bytes.size() < header_size)
        throw InputError(where, "truncated NIfTI-" + std::to_string(h.version) +
                                    " header: " + std::to_string(bytes.size()) + " of " +
                                    std::to_string(header_size) + " bytes");

    // The magic string tells a single .nii file from the header of a .hdr/.img pair.
    std::string magic(reinterpret_cast<const char*>(bytes.data()) + (h.version == 1 ? 344 : 4),
                      h.version == 1 ? 4 : 8);
    const std::string single =
        h.version == 1 ? std::string("n+1\0", 4) : std::string("n+2\0\r\n\x1a\n", 8);
    if (magic != single) {
        if (magic.compare(0, 3, h.version == 1 ? "ni1" : "ni2") == 0)
            throw InputError(where, "this is the header of a .hdr/.img pair; volfuse reads "
                                    "single-file .nii (magic 'n+" +
                                        std::to_string(h.version) + "')");
        if (h.version == 2 && magic.compare(0, 4, std::string("n+2\0", 4)) == 0)
            throw InputError(where, "NIfTI-2 magic is damaged after 'n+2' (the file went "
                                    "through a text-mode transfer?)");
        throw InputError(where, "bad NIfTI-" + std::to_string(h.version) + " magic: expected 'n+" +
                                    std::to_string(h.version) + "'");
    }

    ByteReader in(bytes.first(header_size), where, h.byte_order);
    const RawFields f = h.version == 1 ? read_fields_1(in) : read_fields_2(in);

    // Dimensions. A 4-D file (a time series, or several images) is read as its first volume:
    // volfuse shows one scalar field a volume. Five and more dimensions with any extent > 1
    // (vectors, tensors, colour) are refused, since taking one component would be a guess.
    const std::int64_t ndim = f.dim[0];
    if (ndim < 1 || ndim > 7)
        throw InputError(where, "dim[0] = " + std::to_string(ndim) + ": expected 1 to 7");
    for (int a = 1; a <= ndim; ++a)
        if (f.dim[a] < 1)
            throw InputError(where, "dim[" + std::to_string(a) + "] = " + std::to_string(f.dim[a]) +
                                        ": expected >= 1");
    for (int a = 5; a <= ndim; ++a)
        if (f.dim[a] > 1)
            throw InputError(where, "dim[" + std::to_string(a) + "] = " + std::to_string(f.dim[a]) +
                                        ": data with more than 4 dimensions (vectors, "
                                        "tensors) is not supported");
    auto extent = [&](int a) { return a <= ndim ? f.dim[a] : std::int64_t(1); };
    h.dims = {extent(1), extent(2), extent(3)};
    h.volumes = extent(4);
    h.type = voxel_type(f.datatype, where);

    // Data offset. vox_offset 0 in a single file is an old writers' habit; nibabel repairs it
    // to "just after the header and its 4 extension bytes", and so do we.
    const double minimum = double(header_size + 4);
    if (!std::isfinite(f.vox_offset) || f.vox_offset < 0.0 ||
        f.vox_offset != std::floor(f.vox_offset))
        throw InputError(where, "vox_offset = " + std::to_string(f.vox_offset) +
                                    ": expected a whole number of bytes");
    // Past 2^53 doubles skip whole numbers (and past 2^64 the offset does not fit in 64 bits);
    // no file is that long.
    if (f.vox_offset > kMaxVoxOffset)
        throw InputError(where, "vox_offset = " + number_text(f.vox_offset) +
                                    ": expected a byte offset of at most 2^53");
    if (f.vox_offset == 0.0) {
        h.vox_offset = std::uint64_t(minimum);
    } else if (f.vox_offset < minimum) {
        throw InputError(where, "vox_offset = " + std::to_string(std::int64_t(f.vox_offset)) +
                                    " lies inside the header (expected >= " +
                                    std::to_string(std::int64_t(minimum)) + ")");
    } else {
        h.vox_offset = std::uint64_t(f.vox_offset);
    }

    // Scaling as nibabel applies it: only when scl_slope is finite and non-zero; a non-finite
    // intercept then counts as 0.
    if (std::isfinite(f.scl_slope) && f.scl_slope != 0.0) {
        h.slope = f.scl_slope;
        h.intercept = std::isfinite(f.scl_inter) ? f.scl_inter : 0.0;
    }

    // Orientation (DESIGN.md §1). The pixdim fallback is NIfTI's "method 1" (voxel sizes at the
    // origin), which is DESIGN's "sit at the origin with their spacing"; nibabel's Analyze
    // fallback would also flip x and centre the grid, which no NIfTI reader agrees on.
    if (f.sform_code > 0) {
        h.world_from_index = sform_matrix(f);
        h.orientation = NiftiOrientation::Sform;
        check_world_from_index(h.world_from_index, where, "the sform (srow_x/y/z)");
    } else if (f.qform_code > 0) {
        h.world_from_index = qform_matrix(f, where);
        h.orientation = NiftiOrientation::Qform;
        check_world_from_index(h.world_from_index, where, "the qform");
    } else {
        h.world_from_index =
            affine_from_axes({voxel_size(f, 1, where, "pixdim scaling"), 0, 0},
                             {0, voxel_size(f, 2, where, "pixdim scaling"), 0},
                             {0, 0, voxel_size(f, 3, where, "pixdim scaling")}, glm::dvec3(0.0));
        h.orientation = NiftiOrientation::Pixdim;
    }
    return h;
}

Volume read_nifti(const std::filesystem::path& path, const Progress& progress) {
    const std::string where = path.string();
    // Compression is detected from the bytes, not the name: some .nii.gz are not gzipped.
    auto head = read_file_range(path, 0, 1 << 16);
    const bool gzipped = looks_gzipped(head);
    std::vector<std::uint8_t> header(kNiftiHeaderBytes);
    if (gzipped) {
        InflateStream stream(head, where);
        header.resize(stream.read(header));
    } else {
        // Not memcpy: an empty file has no data() to copy from.
        header.assign(head.begin(),
                      head.begin() + std::ptrdiff_t(std::min(head.size(), kNiftiHeaderBytes)));
    }
    const NiftiHeader h = parse_nifti_header(header, where);

    Payload payload;
    payload.file = path;
    if (gzipped) {
        payload.encoding = PayloadEncoding::Compressed;
        payload.inflated_skip = h.vox_offset;
    } else {
        payload.offset = h.vox_offset;
    }
    return read_payload_volume(payload, h.dims, h.type, h.byte_order, h.world_from_index, path,
                               where, progress, h.slope, h.intercept);
}

} // namespace volfuse::io
