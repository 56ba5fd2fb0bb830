// The slice and pyramid rules of adaptive sampling (see adaptive_slices.hpp).
#include "sampling/adaptive_slices.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

namespace volfuse::sampling {

int slice_level(std::int64_t i, int lmax) {
    assert(i >= 0 && lmax >= 0);
    if (i == 0)
        return lmax;
    return std::min(std::countr_zero(std::uint64_t(i)), lmax);
}

std::int64_t last_slice_index(std::int64_t slices, int lmax) {
    assert(slices >= 1 && lmax >= 0);
    const std::int64_t m = std::int64_t(1) << lmax;
    return (slices - 1 + m - 1) / m * m;
}

bool slice_takes_part(double stored, int l_slice, int lmax) {
    return l_slice == lmax || stored < std::ldexp(1.0, l_slice + 1);
}

std::int64_t next_slice_distance(std::int64_t i, double stored, int lmax) {
    std::int64_t j = i + 1;
    while (!slice_takes_part(stored, slice_level(j, lmax), lmax))
        ++j;
    return j - i;
}

std::int64_t slice_walk_iterations(std::int64_t last, int lmax, int tile, int lanes) {
    assert(last >= 0 && lmax >= 0 && tile >= 1 && lanes >= 1);
    if (lmax == 0) // one pixel an invocation, one iteration a slice
        return last + 1;
    // A list loop strides its items over the lanes and runs its body at least once.
    auto turns = [&](std::int64_t items) {
        return std::max<std::int64_t>(1, (items + lanes - 1) / lanes);
    };
    auto side = [&](int l) { return std::int64_t(tile >> l) + 2; };
    const std::int64_t pixels = std::int64_t(tile) * tile;
    std::int64_t pyramid = 0;
    for (int l = 1; l <= lmax; ++l)
        pyramid += side(l) * side(l);
    // The rays, the coarse pixels' next slices and the image: once a tile.
    std::int64_t n = 2 * turns(pixels) + turns(pyramid);
    for (std::int64_t i = 0; i <= last; ++i) {
        n += 1 + 3 * turns(pixels) + turns(pyramid); // the slice, level 0's lists, the vote
        // Its pyramid levels; on a slice of level 0 the masked loop still runs once.
        for (int l = std::max(slice_level(i, lmax), 1); l >= 1; --l)
            n += 1 + 2 * turns(side(l) * side(l));
    }
    return n;
}

SynthesisTaps synthesis_taps(int x, int y) {
    // Pixel x of level l lies in coarse pixel x >> 1 (floor, also for the apron's -1): its
    // left child when x is even, whose other neighbour is the coarse pixel to the left.
    const int cx = x >> 1, cy = y >> 1;
    const int nx = cx + ((x & 1) ? 1 : -1), ny = cy + ((y & 1) ? 1 : -1);
    return {{{{cx, cy}, {nx, cy}, {cx, ny}, {nx, ny}}},
            {9.0 / 16.0, 3.0 / 16.0, 3.0 / 16.0, 1.0 / 16.0}};
}

double level_pixel_centre(int l, int x) {
    return std::ldexp(double(x) + 0.5, l);
}

} // namespace volfuse::sampling
