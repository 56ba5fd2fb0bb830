// Shelf packing of bricks into an atlas (see atlas_packing.hpp).
#include "sampling/atlas_packing.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace volfuse::sampling {
namespace {

// Packs `order` into an atlas `width` x `height` texels; the depth used, or -1 when a
// layer would pass max_depth.
int pack_layers(const std::vector<glm::ivec3>& sizes, const std::vector<std::size_t>& order,
                int width, int height, int max_depth, std::vector<glm::ivec3>& origins) {
    int layer_z = 0, layer_depth = 0; // the open layer
    int row_y = 0, row_height = 0;    // the open row of that layer
    int x = 0;
    for (const std::size_t i : order) {
        const glm::ivec3 s = sizes[i];
        if (layer_depth > 0 && x + s.x > width) { // next row
            row_y += row_height;
            row_height = 0;
            x = 0;
        }
        if (layer_depth > 0 && row_y + s.y > height) { // next layer
            layer_z += layer_depth;
            layer_depth = 0;
            row_y = row_height = x = 0;
        }
        if (layer_depth == 0)
            layer_depth = s.z;
        if (layer_z + layer_depth > max_depth)
            return -1;
        row_height = std::max(row_height, s.y);
        origins[i] = {x, row_y, layer_z};
        x += s.x;
    }
    return layer_z + layer_depth;
}

} // namespace

std::optional<AtlasPlacement> pack_boxes(const std::vector<glm::ivec3>& sizes, int max_size) {
    AtlasPlacement placement;
    placement.origins.assign(sizes.size(), glm::ivec3(0));
    if (sizes.empty())
        return placement;
    glm::ivec3 largest(0);
    double total = 0.0;
    for (const glm::ivec3& s : sizes) {
        assert(glm::all(glm::greaterThanEqual(s, glm::ivec3(1))) &&
               glm::all(glm::lessThanEqual(s, glm::ivec3(max_size))) &&
               "pack_boxes(): box outside the texture limit");
        largest = glm::max(largest, s);
        total += double(s.x) * s.y * s.z;
    }
    std::vector<std::size_t> order(sizes.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return sizes[a].z != sizes[b].z ? sizes[a].z > sizes[b].z : sizes[a].y > sizes[b].y;
    });
    const int side = int(std::ceil(std::cbrt(total)));
    int width = std::min(max_size, std::max(side, largest.x));
    int height = std::min(max_size, std::max(side, largest.y));
    for (;;) {
        const int depth = pack_layers(sizes, order, width, height, max_size, placement.origins);
        if (depth > 0) {
            int used_x = 0, used_y = 0;
            for (std::size_t i = 0; i < sizes.size(); ++i) {
                used_x = std::max(used_x, placement.origins[i].x + sizes[i].x);
                used_y = std::max(used_y, placement.origins[i].y + sizes[i].y);
            }
            placement.extent = {used_x, used_y, depth};
            return placement;
        }
        if (width == max_size && height == max_size)
            return std::nullopt;
        width = std::min(max_size, 2 * width);
        height = std::min(max_size, 2 * height);
    }
}

} // namespace volfuse::sampling
