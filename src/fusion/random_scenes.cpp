// Random box scenes for the BSP tests and benchmarks (see random_scenes.hpp).
#include "fusion/random_scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numeric>

namespace volfuse::fusion {

namespace {

glm::dmat3 random_rotation(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    glm::dquat q(g(rng), g(rng), g(rng), g(rng));
    return glm::mat3_cast(glm::normalize(q));
}

// world_from_index of a box with `dims` voxels of `spacing`, rotated by `r`, centred at c.
glm::dmat4 box_matrix(const glm::dvec3& c, const glm::dmat3& r, const glm::dvec3& spacing,
                      const glm::ivec3& dims) {
    glm::dmat4 m(r);
    m[3] = glm::dvec4(c, 1.0);
    m = m * glm::scale(glm::dmat4(1.0), spacing);
    return m * glm::translate(glm::dmat4(1.0), -(glm::dvec3(dims) - 1.0) * 0.5);
}

} // namespace

std::vector<BoxDesc> random_boxes(std::mt19937_64& rng, int count, Density density,
                                  bool special_cases, double nudge) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> voxels(1, 8);
    const double spread = density == Density::dense ? 0.5 : 4.0;
    std::vector<BoxDesc> boxes;
    if (density == Density::enclosed && count > 0) {
        // 13^3 unit voxels centred at the origin: world [-6.5, 6.5]^3. A sparse box's
        // centre is within 4 of the origin on each axis and its half-diagonal at most
        // sqrt(3) * 8 * 0.3 / 2 < 2.1, so it lies inside.
        BoxDesc big;
        big.dims = glm::ivec3(13);
        big.world_from_index = glm::translate(glm::dmat4(1.0), glm::dvec3(-6.0));
        boxes.push_back(big);
    }
    while (int(boxes.size()) < count) {
        const double pick = special_cases && !boxes.empty() ? unit(rng) : 1.0;
        BoxDesc b;
        if (pick < 0.5) {
            const BoxDesc& old =
                boxes[std::uniform_int_distribution<std::size_t>(0, boxes.size() - 1)(rng)];
            b = old;
            const int axis = std::uniform_int_distribution<int>(0, 2)(rng);
            const glm::dvec3 step(old.world_from_index[axis]); // one voxel along `axis`
            if (pick < 0.1) {
                // identical copy
            } else if (pick < 0.2) { // abut: the neighbour across the +axis face
                b.world_from_index[3] += glm::dvec4(step * double(old.dims[axis]), 0.0);
            } else if (pick < 0.3) { // share the +axis face plane, shifted sideways
                const int side = (axis + 1) % 3;
                const glm::dvec3 across(old.world_from_index[side]);
                b.dims[axis] = std::max(1, old.dims[axis] / 2);
                b.world_from_index[3] += glm::dvec4(step * double(old.dims[axis] - b.dims[axis]) +
                                                        across * (0.5 * old.dims[side]),
                                                    0.0);
            } else if (pick < 0.4) { // nudged within the on-plane threshold
                b.world_from_index[3] +=
                    glm::dvec4(glm::normalize(step) * nudge * (unit(rng) - 0.5) * 2.0, 0.0);
            } else { // nested: half size about the same centre
                const glm::dvec3 centre(old.world_from_index *
                                        glm::dvec4((glm::dvec3(old.dims) - 1.0) * 0.5, 1.0));
                glm::dmat3 r(old.world_from_index);
                glm::dvec3 spacing(glm::length(r[0]), glm::length(r[1]), glm::length(r[2]));
                r[0] /= spacing.x;
                r[1] /= spacing.y;
                r[2] /= spacing.z;
                b.world_from_index = box_matrix(centre, r, spacing * 0.5, old.dims);
            }
        } else {
            b.dims = glm::ivec3(voxels(rng), voxels(rng), voxels(rng));
            const glm::dvec3 spacing(0.05 + 0.25 * unit(rng), 0.05 + 0.25 * unit(rng),
                                     0.05 + 0.25 * unit(rng));
            const glm::dvec3 c((unit(rng) * 2 - 1) * spread, (unit(rng) * 2 - 1) * spread,
                               (unit(rng) * 2 - 1) * spread);
            b.world_from_index = box_matrix(c, random_rotation(rng), spacing, b.dims);
        }
        boxes.push_back(b);
    }
    return boxes;
}

std::vector<ConvexPolyhedron> shapes_of(const std::vector<BoxDesc>& boxes) {
    std::vector<ConvexPolyhedron> shapes;
    for (const BoxDesc& b : boxes)
        shapes.push_back(ConvexPolyhedron::from_box(b.world_from_index, b.dims));
    return shapes;
}

std::vector<int> iota_ids(std::size_t n) {
    std::vector<int> ids(n);
    std::iota(ids.begin(), ids.end(), 0);
    return ids;
}

} // namespace volfuse::fusion
