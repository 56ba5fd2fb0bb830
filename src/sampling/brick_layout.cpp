// Cutting volumes into bricks (see brick_layout.hpp).
#include "sampling/brick_layout.hpp"

#include <algorithm>
#include <cassert>

namespace volfuse::sampling {

glm::ivec3 BrickLayout::position(std::int64_t index) const {
    const std::int64_t plane = std::int64_t(grid.x) * grid.y;
    return {int(index % grid.x), int((index % plane) / grid.x), int(index / plane)};
}

BrickLayout make_brick_layout(const glm::ivec3& dims, int brick_size, int max_texture_size) {
    assert(glm::all(glm::greaterThanEqual(dims, glm::ivec3(1))) &&
           "make_brick_layout(): empty volume");
    const int apron = kApronLow + kApronHigh;
    assert(max_texture_size > apron && "make_brick_layout(): texture limit below the apron");
    const int largest = max_texture_size - apron;
    BrickLayout layout;
    layout.dims = dims;
    const int max_dim = std::max({dims.x, dims.y, dims.z});
    int size = brick_size;
    if (size == 0)
        size = max_dim <= largest ? max_dim : kDefaultBrickSize;
    size = std::min(size, largest);
    layout.core = glm::min(glm::ivec3(size), dims);
    layout.grid = (dims + layout.core - 1) / layout.core;
    return layout;
}

} // namespace volfuse::sampling
