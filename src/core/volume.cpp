// Volume helpers: range, trilinear reconstruction, bounds, downsampling.
#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include <volfuse/parallel.hpp>
#include <volfuse/volume.hpp>

namespace volfuse {

glm::dvec3 Volume::spacing() const {
    return {glm::length(glm::dvec3(world_from_index[0])),
            glm::length(glm::dvec3(world_from_index[1])),
            glm::length(glm::dvec3(world_from_index[2]))};
}

namespace {

// Voxels between progress reports.
constexpr std::size_t kProgressVoxels = std::size_t(1) << 24;

} // namespace

std::size_t Volume::compute_range(const Progress& progress) {
    assert(values.size() == voxel_count() && "Volume::compute_range(): size mismatch");
    return values.visit([&](auto voxels) {
        using T = typename decltype(voxels)::value_type;
        T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
        std::size_t bad = voxels.size();
        for (std::size_t first = 0; first < voxels.size(); first += kProgressVoxels) {
            const std::size_t last = std::min(voxels.size(), first + kProgressVoxels);
            for (std::size_t i = first; i < last; ++i) {
                const T x = voxels[i];
                if constexpr (std::is_floating_point_v<T>)
                    if (!std::isfinite(x)) {
                        bad = std::min(bad, i);
                        continue;
                    }
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
            if (progress)
                progress(double(last) / double(voxels.size()));
        }
        const bool any = lo <= hi;
        min_value = any ? float(lo) : 0.0f;
        max_value = any ? float(hi) : 0.0f;
        return bad;
    });
}

double sample_trilinear(const Volume& volume, const glm::dvec3& index_pos) {
    const glm::ivec3 n = volume.dims;
    std::size_t i0[3], i1[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
        const double c = std::clamp(index_pos[a], 0.0, double(n[a] - 1));
        const double fl = std::floor(c);
        i0[a] = std::size_t(fl);
        i1[a] = std::min(i0[a] + 1, std::size_t(n[a] - 1));
        f[a] = c - fl;
    }
    const std::size_t nx = std::size_t(n.x), nxy = nx * std::size_t(n.y);
    return volume.values.visit([&](auto voxels) {
        auto v = [&](std::size_t i, std::size_t j, std::size_t k) {
            return double(voxels[k * nxy + j * nx + i]);
        };
        const double c00 = v(i0[0], i0[1], i0[2]) * (1 - f[0]) + v(i1[0], i0[1], i0[2]) * f[0];
        const double c10 = v(i0[0], i1[1], i0[2]) * (1 - f[0]) + v(i1[0], i1[1], i0[2]) * f[0];
        const double c01 = v(i0[0], i0[1], i1[2]) * (1 - f[0]) + v(i1[0], i0[1], i1[2]) * f[0];
        const double c11 = v(i0[0], i1[1], i1[2]) * (1 - f[0]) + v(i1[0], i1[1], i1[2]) * f[0];
        const double c0 = c00 * (1 - f[1]) + c10 * f[1];
        const double c1 = c01 * (1 - f[1]) + c11 * f[1];
        return c0 * (1 - f[2]) + c1 * f[2];
    });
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

Volume downsample(const Volume& volume, int factor, const Progress& progress) {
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
    const std::size_t nx = std::size_t(volume.dims.x), nxy = nx * std::size_t(volume.dims.y);
    const std::size_t ox = std::size_t(out.dims.x), oxy = ox * std::size_t(out.dims.y);
    const double weight = 1.0 / (double(f.x) * f.y * f.z);
    out.values = volume.values.visit([&](auto in) {
        using T = typename decltype(in)::value_type;
        std::vector<T> values(out.voxel_count());
        // Output slices k = next, next + 1, ... taken by the threads in turn; thread 0
        // reports the progress.
        std::atomic<int> next{0};
        const int slices = out.dims.z;
        const unsigned threads = worker_count(0, std::size_t(slices));
        run_on_threads(threads, [&](unsigned thread) {
            for (int k; (k = next++) < slices;) {
                for (int j = 0; j < out.dims.y; ++j)
                    for (int i = 0; i < out.dims.x; ++i) {
                        double sum = 0.0;
                        for (int c = 0; c < f.z; ++c)
                            for (int b = 0; b < f.y; ++b) {
                                const T* row = in.data() + std::size_t(f.z * k + c) * nxy +
                                               std::size_t(f.y * j + b) * nx + std::size_t(f.x * i);
                                for (int a = 0; a < f.x; ++a)
                                    sum += double(row[a]);
                            }
                        const double mean = sum * weight;
                        T& o = values[std::size_t(k) * oxy + std::size_t(j) * ox + std::size_t(i)];
                        if constexpr (std::is_integral_v<T>)
                            o = T(std::floor(mean + 0.5));
                        else
                            o = T(mean);
                    }
                if (thread == 0 && progress)
                    progress(double(k + 1) / double(slices));
            }
        });
        if (progress)
            progress(1.0);
        return VoxelData::owned(std::move(values));
    });
    out.compute_range();
    return out;
}

} // namespace volfuse
