// The sampling-distance oracle (see oracle.hpp).
#include "sampling/oracle.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

#include <volfuse/parallel.hpp>

#include "sampling/distance_transform.hpp"
#include "sampling/opacity_span.hpp"

namespace volfuse::sampling {

namespace {

constexpr int kMaxCellsPerAxis = 256;

// One voxel's world extent per index axis: the lengths of world_from_index's columns.
glm::dvec3 axis_lengths(const glm::dmat4& world_from_index) {
    return {glm::length(glm::dvec3(world_from_index[0])),
            glm::length(glm::dvec3(world_from_index[1])),
            glm::length(glm::dvec3(world_from_index[2]))};
}

} // namespace

int default_oracle_cell(const glm::ivec3& dims) {
    int cell = 1;
    while ((std::max({dims.x, dims.y, dims.z}) + cell - 1) / cell > kMaxCellsPerAxis)
        cell *= 2;
    return cell;
}

OracleField compute_oracle(const Volume& volume, const glm::dmat4& world_from_index,
                           const std::function<double(double)>& opacity,
                           const OracleOptions& options, const Progress& progress) {
    assert(options.lmax >= 0 && options.lmax <= 7 && "compute_oracle(): lmax out of range");
    OracleField field;
    field.cell = options.cell > 0 ? options.cell : default_oracle_cell(volume.dims);
    field.cells = (volume.dims + field.cell - 1) / field.cell;
    const std::size_t count =
        std::size_t(field.cells.x) * std::size_t(field.cells.y) * std::size_t(field.cells.z);
    const int largest = 1 << options.lmax;
    if (options.kind == OracleKind::Minimum) {
        field.steps.assign(count, 1);
        if (options.reach)
            field.reach.assign(count, 0.0f);
        return field;
    }

    // Feature cells: a voxel whose opacity changes by more than the threshold per voxel,
    // from three slices of opacities at a time.
    const glm::ivec3 n = volume.dims;
    const std::size_t nx = std::size_t(n.x), slice = nx * std::size_t(n.y);
    std::vector<float> strength(count, 0.0f); // per cell, its voxels' largest
    volume.values.visit([&](auto voxels) {
        using T = typename decltype(voxels)::value_type;
        // Types of at most 16 bits tabulate the transfer function over every value.
        std::vector<float> table;
        if constexpr (sizeof(T) <= 2 && std::is_integral_v<T>) {
            table.resize(std::size_t(1) << (8 * sizeof(T)));
            for (std::size_t v = 0; v < table.size(); ++v)
                table[v] = float(opacity(double(T(std::numeric_limits<T>::min() + v))));
        }
        // The table entry of an integer value.
        auto value_index = [](T x) {
            return std::size_t(int(x) - int(std::numeric_limits<T>::min()));
        };
        auto alpha_of = [&](T x) {
            if constexpr (sizeof(T) <= 2 && std::is_integral_v<T>)
                return table[value_index(x)];
            else
                return float(opacity(double(x)));
        };
        // The opacity change along an edge between neighbours a and b, over every value the
        // trilinear field takes between them: from range queries over the table of every
        // value (types of at most 16 bits) or over kSpanBins bins of the volume's value
        // range (wider types: the opacity at each bin's centre, so exact to a bin, 1/4096 of
        // the range, as fine as the transfer function's table over a window of that range).
        constexpr std::size_t kSpanBins = 4096;
        constexpr bool tabulated = sizeof(T) <= 2 && std::is_integral_v<T>;
        const double lo_value = volume.min_value, hi_value = volume.max_value;
        const double bin_width = (hi_value - lo_value) / double(kSpanBins);
        std::vector<float> binned;
        if constexpr (!tabulated) {
            binned.resize(bin_width > 0.0 ? kSpanBins : 1);
            for (std::size_t b = 0; b < binned.size(); ++b)
                binned[b] = float(opacity(lo_value + (double(b) + 0.5) * bin_width));
        }
        const OpacitySpan span(tabulated ? table : binned);
        auto bin_of = [&](double x) {
            return std::min(std::size_t(std::max(x - lo_value, 0.0) / bin_width), kSpanBins - 1);
        };
        auto edge_variation = [&](T a, T b) -> double { // 0 when a == b
            if constexpr (tabulated) {
                return span.variation(value_index(a), value_index(b));
            } else {
                if (!(bin_width > 0.0))
                    return 0.0;
                return double(span.variation(bin_of(double(a)), bin_of(double(b))));
            }
        };
        // Every pair of 8-bit values' edge_variation, 256 x 256.
        std::vector<float> pairs;
        if constexpr (sizeof(T) == 1) {
            pairs.resize(256 * 256);
            for (std::size_t a = 0; a < 256; ++a)
                for (std::size_t b = 0; b < 256; ++b)
                    pairs[256 * a + b] =
                        float(edge_variation(T(int(a) + std::numeric_limits<T>::min()),
                                             T(int(b) + std::numeric_limits<T>::min())));
        }
        auto load = [&](int k, std::vector<float>& out) {
            out.resize(slice);
            const T* in = voxels.data() + std::size_t(k) * slice;
            for (std::size_t i = 0; i < slice; ++i)
                out[i] = alpha_of(in[i]);
        };
        std::vector<std::size_t> cell_of_x(nx); // voxel column -> cell column
        for (std::size_t i = 0; i < nx; ++i)
            cell_of_x[i] = i / std::size_t(field.cell);
        // Slabs of one cell layer, taken by the threads in turn: each writes its own cells.
        std::atomic<int> next{0};
        run_on_threads(worker_count(0, std::size_t(field.cells.z)), [&](unsigned thread) {
            std::vector<float> slices[3];
            for (int layer; (layer = next++) < field.cells.z;) {
                const int k0 = layer * field.cell, k1 = std::min(k0 + field.cell, n.z);
                load(std::max(k0 - 1, 0), slices[0]);
                load(k0, slices[1]);
                for (int k = k0; k < k1; ++k) {
                    load(std::min(k + 1, n.z - 1), slices[2]);
                    const std::vector<float>&below = slices[0], &at = slices[1], &above = slices[2];
                    const std::size_t slab = std::size_t(k) * slice;
                    // The largest opacity change along an edge from voxel `v` to its face
                    // neighbours `w`, from `e`. 8-bit values look every edge up in
                    // `pairs`; wider ones query the span for all six unless `e` is past the
                    // threshold already (a feature for every step length then). No branch
                    // per edge: they mispredicted.
                    auto edge_strength = [&](std::size_t v, const std::size_t(&w)[6], double e) {
                        if constexpr (sizeof(T) == 1) {
                            const float* pair = pairs.data() + 256 * value_index(voxels[v]);
                            float m = 0.0f;
                            for (std::size_t u : w)
                                m = std::max(m, pair[value_index(voxels[u])]);
                            return std::max(e, double(m));
                        } else {
                            if (e > options.threshold)
                                return e;
                            double m = 0.0;
                            for (std::size_t u : w)
                                m = std::max(m, edge_variation(voxels[v], voxels[u]));
                            return std::max(e, m);
                        }
                    };
                    for (int j = 0; j < n.y; ++j) {
                        const std::size_t row = std::size_t(j) * nx;
                        float* const cell_row =
                            strength.data() + (std::size_t(layer) * std::size_t(field.cells.y) +
                                               std::size_t(j / field.cell)) *
                                                  std::size_t(field.cells.x);
                        const std::size_t up = std::size_t(std::min(j + 1, n.y - 1)) * nx;
                        const std::size_t down = std::size_t(std::max(j - 1, 0)) * nx;
                        for (int i = 0; i < n.x; ++i) {
                            const std::size_t x = std::size_t(i), v = slab + row + x;
                            // The face neighbours, a voxel on the volume's face standing for
                            // its missing one (as the gradient's clamped differences do).
                            const std::size_t w[6] = {
                                i > 0 ? v - 1 : v,     i + 1 < n.x ? v + 1 : v,
                                j > 0 ? v - nx : v,    j + 1 < n.y ? v + nx : v,
                                k > 0 ? v - slice : v, k + 1 < n.z ? v + slice : v};
                            const T a = voxels[v];
                            if (voxels[w[0]] == a && voxels[w[1]] == a && voxels[w[2]] == a &&
                                voxels[w[3]] == a && voxels[w[4]] == a && voxels[w[5]] == a)
                                continue; // no gradient, no edge: nothing changes here
                            const double gx =
                                double(at[row + std::size_t(std::min(i + 1, n.x - 1))]) -
                                double(at[row + std::size_t(std::max(i - 1, 0))]);
                            const double gy = double(at[up + x]) - double(at[down + x]);
                            const double gz = double(above[row + x]) - double(below[row + x]);
                            float& cell_strength = cell_row[cell_of_x[x]];
                            if (cell_strength > options.threshold)
                                continue; // a feature for every length already
                            const double g = 0.5 * std::sqrt(gx * gx + gy * gy + gz * gz);
                            const double e =
                                edge_strength(v, w, std::max(g, double(cell_strength)));
                            cell_strength = float(e);
                        }
                    }
                    std::swap(slices[0], slices[1]);
                    std::swap(slices[1], slices[2]);
                }
                if (thread == 0 && progress)
                    progress(0.8 * double(layer + 1) / double(field.cells.z));
            }
        });
    });
    field.features = std::uint64_t(std::count_if(strength.begin(), strength.end(),
                                                 [&](float e) { return e > options.threshold; }));

    // Distances between cell centres in world units. A point anywhere in a cell's share of
    // the volume lies within half the cell's diagonal of its centre; a feature voxel within
    // half the diagonal of the span of its cell's voxel centres, cell - 1 voxels, of its
    // cell's centre: from anywhere in a cell to the nearest feature voxel is at least the
    // cells' distance less (cell - 1/2) voxel diagonals.
    const glm::dvec3 spacing = axis_lengths(world_from_index);
    const glm::dvec3 cell_size = spacing * double(field.cell);
    const double diagonal = (double(field.cell) - 0.5) * glm::length(spacing);
    field.steps.assign(count, 1);
    if (options.reach)
        field.reach.assign(count, 0.0f);
    // From a cell's centre to a feature voxel in another cell: the cells' distance less
    // (cell - 1) / 2 voxel diagonals (the reach field's distances).
    const double centre_slack = 0.5 * double(field.cell - 1) * glm::length(spacing);
    // A step of m base steps may not pass a voxel whose opacity changes by more than
    // threshold * 2 / m: longer steps need smoother medium (m = 2: the threshold itself).
    // One distance transform per length (each on all threads), from the shortest: a cell
    // takes m where it took m / 2 and the distance allows m.
    std::vector<std::uint8_t> feature(count);
    std::vector<float> distance;
    for (int m = 2; m <= largest; m *= 2) {
        const float level = float(options.threshold * 2.0 / double(m));
        for (std::size_t c = 0; c < count; ++c)
            feature[c] = strength[c] > level ? 1 : 0;
        distance_transform(feature, field.cells, cell_size, distance);
        for (std::size_t c = 0; c < count; ++c) {
            const double free = std::max(0.0, double(distance[c]) - diagonal) / options.base_step;
            if (field.steps[c] == m / 2 && double(m) <= free)
                field.steps[c] = std::uint8_t(m);
        }
        if (options.reach) {
            const double cap = m == largest ? double(reach_limit(options.lmax)) : double(m);
            for (std::size_t c = 0; c < count; ++c) {
                const double d =
                    std::max(0.0, double(distance[c]) - centre_slack) / options.base_step;
                field.reach[c] = std::max(field.reach[c], float(std::min(cap, d)));
            }
        }
        if (progress)
            progress(0.8 + 0.2 * double(std::countr_zero(unsigned(m))) / double(options.lmax));
    }
    if (progress)
        progress(1.0);
    return field;
}

double reach_margin(int cell, const glm::dmat4& world_from_index, double base_step) {
    return 0.5 * double(cell) * glm::length(axis_lengths(world_from_index)) / base_step;
}

} // namespace volfuse::sampling
