// The sampling-distance oracle of adaptive sampling (seed 000, Kraus et al., §3): per cell of
// a volume, the sampling distance a renderer may take there, in base steps 1 … 2^lmax.
//
// The minimum oracle always answers 1, the worst case of the adaptive renderer. The data
// oracle is the paper's "distance to the nearest voxel that features a gradient magnitude
// of the opacity greater than some threshold": the classified opacity of every voxel, its
// central-difference gradient, the cells holding a voxel whose gradient magnitude passes
// the threshold, and the exact Euclidean distance transform of those cells
// (sampling/distance_transform.hpp). Beyond the paper, a voxel is a feature too when the
// opacity changes by more than the threshold over the values between it and a face
// neighbour (sampling/opacity_span.hpp): the trilinear field passes through them, so a
// TF band between two transparent materials (a label map's edges) is not stepped over
// though both voxels are transparent. A step no longer than that distance cannot pass over
// such a voxel. Also beyond the paper, the threshold tightens with the step: a step of m base
// steps keeps that distance from the voxels whose opacity changes by more than
// threshold * 2 / m (m = 2: the threshold itself; one distance transform per m), so the
// longest steps cross only the smoothest medium. The paper's single threshold let them pass
// the faint semi-transparent rim of a skull-stripped brain, whose small per-voxel changes
// add up along grazing rays: at equal samples (1/5.5 of plain slicing) 35.6 dB before, and
// 1/10.8 at 38.3 dB now (bench/README.md, "Adaptive"). The answer is stored at the cells'
// reduced resolution, as the power of two of base steps at most the distance from anywhere
// in the cell (so conservative by cell - 1/2 voxel diagonals), clamped to [1, 2^lmax]. Plain
// C++; recomputed when the transfer function changes.
//
// On request (OracleOptions::reach) the same answer also comes as a field meant to be read by
// trilinear interpolation, beside the volume's own values in one fetch (the raycaster's
// paired march, render/common/oracle_texture.hpp): per cell centre c, in base steps,
//   reach(c) = max( max_{m < 2^lmax} min(m, d_m(c)), d_{2^lmax}(c) ),
// d_m the distance from c to the nearest voxel whose change passes threshold * 2 / m, less
// (cell - 1) / 2 voxel diagonals, over the base step. Each term is 1-Lipschitz in base steps,
// so reach is, and its interpolation at a point p exceeds reach(p) by at most the weighted
// mean distance from p to the eight cell centres, which is at most half a cell's diagonal
// (sum w |c - p|^2 = sum over axes of f (1 - f) h^2 <= |h|^2 / 4). A step of
// L = floor(interpolated - reach_margin(...)) base steps, L <= 2^lmax, is therefore one the
// per-length rule allows at p: from a term m >= L, whose threshold is the stricter, or from
// the last one. Lengths need not be powers of two here.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include <volfuse/progress.hpp>
#include <volfuse/volume.hpp>

namespace volfuse::sampling {

enum class OracleKind { Minimum, Data };

struct OracleOptions {
    OracleKind kind = OracleKind::Data;
    int lmax = 3;            // sampling distances 1 … 2^lmax base steps
    double base_step = 0.5;  // the base step, in world units
    double threshold = 0.01; // data: opacity change per voxel that is a feature (steps of 2)
    int cell = 0;            // voxels per cell edge; 0: 1, doubled until <= 256 cells an axis
    bool reach = false;      // also the interpolable field (OracleField::reach)
};

struct OracleField {
    int cell = 1;                    // voxels per cell edge
    glm::ivec3 cells{0};             // cells per axis
    std::vector<std::uint8_t> steps; // per cell (x fastest): base steps, a power of two
    std::uint64_t features = 0;      // data: cells holding a feature voxel (at the threshold)
    // With OracleOptions::reach, per cell (x fastest): base steps, 0 … reach_limit(lmax); all
    // 0 for the minimum oracle.
    std::vector<float> reach;
};

// The largest value of OracleField::reach: any value this far past 2^lmax reads as 2^lmax
// after interpolation, whatever the margin.
inline float reach_limit(int lmax) {
    return 2.0f * float(1 << lmax);
}

// Voxels per cell edge when OracleOptions::cell is 0: 1, doubled until at most 256 cells an
// axis.
int default_oracle_cell(const glm::ivec3& dims);

// What a reader of OracleField::reach subtracts from its trilinear interpolation before
// rounding down: half a cell's diagonal (voxels spaced as world_from_index, compute_oracle's)
// in base steps.
double reach_margin(int cell, const glm::dmat4& world_from_index, double base_step);

// The oracle of `volume` (index i spacing from world_from_index) for classified opacity
// opacity(raw value) in [0, 1], which is called from every hardware thread (it must be
// safe to). `progress` (called from the calling thread) may be empty.
OracleField compute_oracle(const Volume& volume, const glm::dmat4& world_from_index,
                           const std::function<double(double)>& opacity,
                           const OracleOptions& options, const Progress& progress = {});

} // namespace volfuse::sampling
