// The largest change of classified opacity between two voxel values: the trilinear field
// takes every value between two neighbouring voxels, so a transfer function band between
// them (a thin shell of another material where two transparent ones meet) is passed through
// even when both voxels are transparent. The sampling oracle (sampling/oracle.hpp) counts
// such an edge as a feature.
#pragma once

#include <cstddef>
#include <vector>

namespace volfuse::sampling {

// Range queries over a table of opacities, one per consecutive value (a sparse table of
// minima and maxima: O(n log n) to build, O(1) a query).
class OpacitySpan {
public:
    explicit OpacitySpan(std::vector<float> opacity);

    // max - min of the opacities of entries min(a, b) … max(a, b); both < size().
    float variation(std::size_t a, std::size_t b) const;
    std::size_t size() const { return lo_.empty() ? 0 : lo_[0].size(); }

private:
    std::vector<std::vector<float>> lo_, hi_; // level k: min / max of 2^k entries from i
};

} // namespace volfuse::sampling
