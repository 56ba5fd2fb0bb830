// Adaptive sampling in three dimensions (seed 000, Kraus et al., §3): the rules that decide,
// from the slice index alone and the distances stored per pixel, which slices and which
// levels of the image pyramid a renderer works on. shaders/adaptive/adaptive.comp follows
// them; plain C++ here so that the tests can check them against the paper's Table 1 and
// Figure 5.
//
// Slices are view-aligned, one base step apart, indexed from the frontmost (0). Pixel (x, y)
// of pyramid level l stands for the 2^l x 2^l block of level-0 pixels from (2^l x, 2^l y):
// its ray passes through the block's centre.
#pragma once

#include <array>
#include <cstdint>

namespace volfuse::sampling {

// The paper's l_slice (§3.1, Table 1): the number of trailing zeros of slice index `i` in
// binary, bounded by `lmax`; slice 0 has lmax. A slice works on levels l_slice down to 0.
int slice_level(std::int64_t i, int lmax);

// The last slice index when `slices` slices (>= 1) cover the volume: the index slices - 1
// rounded up to a multiple of 2^lmax, so that the last slice samples every level (§3.1:
// "the index of the last slice should be divisible by 2^lmax"; Figure 8's
// i_max = 2^lmax ceil(n_slices / 2^lmax), read as the first multiple at or past the last
// slice: the OCR drops the ceiling's argument's -1, which would add 2^lmax slices when
// n_slices is a multiple).
std::int64_t last_slice_index(std::int64_t slices, int lmax);

// Whether a pixel whose stored sampling distance is `stored` base steps takes part in slice
// `l_slice`'s work (§3.1's skipping condition inverted): on a slice of level lmax always,
// else when stored < 2^(l_slice + 1). A pixel that does not keeps its stored values.
bool slice_takes_part(double stored, int l_slice, int lmax);

// The distance to the next slice a pixel takes part in after slice `i`, if every slice from
// there on keeps the distance `stored` it holds: the skipping the rule above gives, at most
// `stored` base steps (at least 1) and at most 2^lmax.
std::int64_t next_slice_distance(std::int64_t i, double stored, int lmax);

// The loop iterations a tile of shaders/adaptive/adaptive.comp (TILE x TILE pixels, LANES
// invocations) takes at most walking slices 0 … last. lmax 0: one a slice. Else one a slice,
// and per slice its lists, each strided over the lanes and at least one turn (a loop's body
// runs once even when it has nothing to do): level 0's pixels, samples and composites, the
// coarse pixels' vote, and one and two per pyramid level it works on (at least one level:
// the masked loop of a slice of level 0). llvmpipe caps them (gl::kLlvmpipeLoopBudget).
std::int64_t slice_walk_iterations(std::int64_t last, int lmax, int tile, int lanes);

// The four pixels of level l + 1 from which pixel (x, y) of level l is synthesised, and
// their weights: the biquadratic B-spline subdivision of §3.2 (Figures 5 and 6), the
// tensor product of (3/4, 1/4) along each axis: 9/16 for the coarse pixel whose block holds
// (x, y), 3/16 for its neighbours toward (x, y) along x and along y, 1/16 diagonally. The
// taps' order is (nearest, x-neighbour, y-neighbour, diagonal).
struct SynthesisTaps {
    std::array<std::array<int, 2>, 4> pixel;
    std::array<double, 4> weight;
};
SynthesisTaps synthesis_taps(int x, int y);

// The level-0 window position (pixel centres at k + 0.5) of the ray of level-l pixel x
// along one axis: the centre of its block, 2^l (x + 1/2) (Figure 7's SAMPLEDATA position
// 2^l x + 2^(l-1) - 1/2 in pixel indices).
double level_pixel_centre(int l, int x);

} // namespace volfuse::sampling
