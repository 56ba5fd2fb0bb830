// The depth complexity histogram (DCH, seed 003 §3.1) of an A-buffer frame, its ppAO groups,
// and the two figures `volfuse dch` writes: the depth complexity image with a colour bar
// (the paper's Figure 3, left) and the histogram plot with the ppAO thresholds (Figures 3
// and 5, right).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <volfuse/image.hpp>
#include <volfuse/scene.hpp>

namespace volfuse::cli {

// histogram[d] = pixels with d fragments, d = 0 .. the largest count in `depth` (at least
// one entry, so an empty frame gives {pixels}).
std::vector<std::uint64_t> depth_histogram(const std::vector<std::uint32_t>& depth);

// A ppAO group: the pixels of depth first..last (inclusive). The A-buffer puts a pixel with
// fragments in the first group whose array holds them; `beyond` is the group past the largest
// array (paged by ppDP, or cut when paging is off); its `last` is the frame's largest depth,
// or `first` when no pixel reaches it.
struct DepthGroup {
    std::uint32_t first = 1;
    std::uint32_t last = 1;
    std::uint64_t pixels = 0;
    bool beyond = false;
};
std::vector<DepthGroup> ppao_groups(const std::vector<std::uint64_t>& histogram,
                                    const ABufferSettings& settings);
// "1-8", "33-64", "65+" (beyond), "1" for a group of one depth.
std::string group_label(const DepthGroup& group);

// The depth complexity image of `width` x `height` pixels (row 0 at the top) coloured by
// log2 of the fragment count on viridis (0 fragments black), with a colour bar and its
// labels in a panel on the right: width + depth_panel_width(height) by height pixels.
Image depth_complexity_figure(const std::vector<std::uint32_t>& depth, int width, int height);
int depth_panel_width(int height);

// The DCH as a bar plot: pixels on a log scale against depth, bars coloured by ppAO group,
// the thresholds (settings.arrays) as dashed lines, a legend of the groups, and `title`.
// The figure is kHistogramWidth x kHistogramHeight, the legend in its right kLegendWidth.
inline constexpr int kHistogramWidth = 1200;
inline constexpr int kHistogramHeight = 540;
inline constexpr int kLegendWidth = 370;
Image histogram_figure(const std::vector<std::uint64_t>& histogram,
                       const std::vector<DepthGroup>& groups, const ABufferSettings& settings,
                       const std::string& title);

} // namespace volfuse::cli
