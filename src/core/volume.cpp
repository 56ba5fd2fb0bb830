// Volume helpers: voxel type names, range, trilinear reconstruction, bounds.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include <volfuse/volume.hpp>

namespace volfuse {

const char* voxel_type_name(VoxelType type) {
    switch (type) {
    case VoxelType::U8:
        return "uint8";
    case VoxelType::I8:
        return "int8";
    case VoxelType::U16:
        return "uint16";
    case VoxelType::I16:
        return "int16";
    case VoxelType::U32:
        return "uint32";
    case VoxelType::I32:
        return "int32";
    case VoxelType::F32:
        return "float32";
    case VoxelType::F64:
        return "float64";
    }
    return "?";
}

std::size_t voxel_type_size(VoxelType type) {
    switch (type) {
    case VoxelType::U8:
    case VoxelType::I8:
        return 1;
    case VoxelType::U16:
    case VoxelType::I16:
        return 2;
    case VoxelType::U32:
    case VoxelType::I32:
    case VoxelType::F32:
        return 4;
    case VoxelType::F64:
        return 8;
    }
    return 0;
}

glm::dvec3 Volume::spacing() const {
    return {glm::length(glm::dvec3(world_from_index[0])),
            glm::length(glm::dvec3(world_from_index[1])),
            glm::length(glm::dvec3(world_from_index[2]))};
}

void Volume::compute_range() {
    assert(values.size() == voxel_count() && "Volume::compute_range(): size mismatch");
    if (values.empty()) {
        min_value = max_value = 0.0f;
        return;
    }
    auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    min_value = *lo;
    max_value = *hi;
}

double sample_trilinear(const Volume& volume, const glm::dvec3& index_pos) {
    const glm::ivec3 n = volume.dims;
    double c[3];
    int i0[3], i1[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
        c[a] = std::clamp(index_pos[a], 0.0, double(n[a] - 1));
        double fl = std::floor(c[a]);
        i0[a] = int(fl);
        i1[a] = std::min(i0[a] + 1, n[a] - 1);
        f[a] = c[a] - fl;
    }
    auto v = [&](int i, int j, int k) { return double(volume.at(i, j, k)); };
    double c00 = v(i0[0], i0[1], i0[2]) * (1 - f[0]) + v(i1[0], i0[1], i0[2]) * f[0];
    double c10 = v(i0[0], i1[1], i0[2]) * (1 - f[0]) + v(i1[0], i1[1], i0[2]) * f[0];
    double c01 = v(i0[0], i0[1], i1[2]) * (1 - f[0]) + v(i1[0], i0[1], i1[2]) * f[0];
    double c11 = v(i0[0], i1[1], i1[2]) * (1 - f[0]) + v(i1[0], i1[1], i1[2]) * f[0];
    double c0 = c00 * (1 - f[1]) + c10 * f[1];
    double c1 = c01 * (1 - f[1]) + c11 * f[1];
    return c0 * (1 - f[2]) + c1 * f[2];
}

Box3 world_bounds(const glm::dmat4& world_from_index, const glm::ivec3& dims) {
    Box3 box{glm::dvec3(std::numeric_limits<double>::infinity()),
             glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (int corner = 0; corner < 8; ++corner) {
        glm::dvec3 idx((corner & 1) ? dims.x - 0.5 : -0.5, (corner & 2) ? dims.y - 0.5 : -0.5,
                       (corner & 4) ? dims.z - 0.5 : -0.5);
        glm::dvec3 p = glm::dvec3(world_from_index * glm::dvec4(idx, 1.0));
        box.lo = glm::min(box.lo, p);
        box.hi = glm::max(box.hi, p);
    }
    return box;
}

Volume downsample(const Volume& volume, int factor) {
    assert(factor >= 1 && "downsample(): factor must be >= 1");
    const glm::ivec3 f = glm::min(glm::ivec3(factor), volume.dims);
    Volume out;
    out.dims = volume.dims / f;
    out.source_type = volume.source_type;
    out.source = volume.source + "/" + std::to_string(factor);
    glm::dmat4 shift(1.0);
    shift[3] = glm::dvec4(0.5 * glm::dvec3(f - 1), 1.0);
    glm::dmat4 scale(1.0);
    for (int a = 0; a < 3; ++a)
        scale[a][a] = double(f[a]);
    out.world_from_index = volume.world_from_index * shift * scale;
    out.values.assign(out.voxel_count(), 0.0f);
    const double weight = 1.0 / (double(f.x) * f.y * f.z);
    for (int k = 0; k < out.dims.z; ++k)
        for (int j = 0; j < out.dims.y; ++j)
            for (int i = 0; i < out.dims.x; ++i) {
                double sum = 0.0;
                for (int c = 0; c < f.z; ++c)
                    for (int b = 0; b < f.y; ++b)
                        for (int a = 0; a < f.x; ++a)
                            sum += volume.at(f.x * i + a, f.y * j + b, f.z * k + c);
                out.values[(std::size_t(k) * std::size_t(out.dims.y) + std::size_t(j)) *
                               std::size_t(out.dims.x) +
                           std::size_t(i)] = float(sum * weight);
            }
    out.compute_range();
    return out;
}

} // namespace volfuse
