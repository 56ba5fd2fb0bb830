// The reference's ray/triangle test and its BVH (see bvh.hpp for the exactness argument).
#include "reference/bvh.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace volfuse::reference {
namespace {

double max_abs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

bool all_finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Half the surface area of a box (the SAH's measure); 0 for an empty or flat-to-a-line box.
double half_area(const glm::dvec3& lo, const glm::dvec3& hi) {
    const glm::dvec3 d = glm::max(hi - lo, glm::dvec3(0.0));
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

constexpr int kBins = 16;
// Below this depth nodes split by binned SAH; from it on, at the centroid median, so
// that the depth stays under kMedianDepth + log2(triangles) and the traversal stack fits.
constexpr std::size_t kMedianDepth = 40;
constexpr std::size_t kStackSize = 128;
// SAH costs of one box test and one triangle test (relative).
constexpr double kTraversalCost = 1.0;
constexpr double kTriangleCost = 1.0;

} // namespace

[[gnu::noinline]] std::optional<double> crossing_t(const Ray& ray, const glm::dvec3& a,
                                                   const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(ray.dir, e2);
    const double det = glm::dot(e1, p);
    const double min_det = kMinRelativeDeterminant * max_abs(e1) * max_abs(e2) * max_abs(ray.dir);
    if (!std::isfinite(det) || !(std::abs(det) > min_det))
        return std::nullopt;
    const glm::dvec3 s = ray.origin - a;
    const double u = glm::dot(s, p) / det;
    if (!(u >= 0.0 && u <= 1.0))
        return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.dir, q) / det;
    if (!(v >= 0.0 && u + v <= 1.0))
        return std::nullopt;
    const double t = glm::dot(e2, q) / det;
    if (!(t > 0.0) || !std::isfinite(t))
        return std::nullopt;
    return t;
}

// The build's working state: one item per triangle kept, reordered in place as nodes split.
struct TriangleBvh::Build {
    struct Item {
        glm::dvec3 lo, hi, centre;
        std::uint32_t id;
    };
    std::vector<Item> items;
    TriangleBvh& bvh;

    // Makes the node over items[begin, end) and its subtree; returns its index.
    std::uint32_t node(std::size_t begin, std::size_t end, std::size_t level) {
        assert(end > begin && "TriangleBvh::Build::node(): empty range");
        const std::uint32_t index = std::uint32_t(bvh.nodes_.size());
        bvh.nodes_.emplace_back();
        bvh.depth_ = std::max(bvh.depth_, level + 1);
        glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
        glm::dvec3 clo = lo, chi = hi;
        for (std::size_t i = begin; i < end; ++i) {
            lo = glm::min(lo, items[i].lo);
            hi = glm::max(hi, items[i].hi);
            clo = glm::min(clo, items[i].centre);
            chi = glm::max(chi, items[i].centre);
        }
        bvh.nodes_[index].lo = lo;
        bvh.nodes_[index].hi = hi;
        const std::size_t n = end - begin;
        const glm::dvec3 extent = chi - clo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                         : extent.y >= extent.z                       ? 1
                                                                      : 2;
        std::size_t mid = begin + n / 2;
        if (n <= kMaxLeafTriangles && (n == 1 || extent[axis] == 0.0 || level >= kMedianDepth))
            return leaf(index, begin, end);
        if (extent[axis] == 0.0) {
            // All centroids coincide: any halving is as good as another.
        } else if (level >= kMedianDepth) {
            std::nth_element(
                items.begin() + std::ptrdiff_t(begin), items.begin() + std::ptrdiff_t(mid),
                items.begin() + std::ptrdiff_t(end),
                [axis](const Item& x, const Item& y) { return x.centre[axis] < y.centre[axis]; });
        } else {
            const auto [best_axis, best_bin, best_cost] = best_split(begin, end, clo, extent);
            const double leaf_cost = kTriangleCost * double(n) * half_area(lo, hi);
            if (n <= kMaxLeafTriangles &&
                leaf_cost <= kTraversalCost * half_area(lo, hi) + best_cost)
                return leaf(index, begin, end);
            const double scale = kBins / extent[best_axis];
            const auto split = std::partition(
                items.begin() + std::ptrdiff_t(begin), items.begin() + std::ptrdiff_t(end),
                [&](const Item& item) {
                    return bin(item.centre[best_axis], clo[best_axis], scale) < best_bin;
                });
            mid = std::size_t(split - items.begin());
            assert(mid > begin && mid < end && "TriangleBvh::Build::node(): one-sided split");
        }
        node(begin, mid, level + 1); // the first child follows its parent
        const std::uint32_t second = node(mid, end, level + 1);
        bvh.nodes_[index].index = second;
        return index;
    }

    std::uint32_t leaf(std::uint32_t index, std::size_t begin, std::size_t end) {
        bvh.nodes_[index].index = std::uint32_t(begin);
        bvh.nodes_[index].count = std::uint32_t(end - begin);
        bvh.largest_leaf_ = std::max(bvh.largest_leaf_, end - begin);
        return index;
    }

    static int bin(double centre, double lo, double scale) {
        return std::clamp(int((centre - lo) * scale), 0, kBins - 1);
    }

    struct Split {
        int axis = 0;
        int bin = 0;                                           // items in bins < bin go first
        double cost = std::numeric_limits<double>::infinity(); // sum of half area * count
    };

    // The cheapest split between bins over the axes the centroids spread along; one
    // exists since some axis has extent > 0 (its lowest and highest centroids fall in
    // bins 0 and kBins - 1).
    Split best_split(std::size_t begin, std::size_t end, const glm::dvec3& clo,
                     const glm::dvec3& extent) const {
        Split best;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(extent[axis] > 0.0))
                continue;
            const double scale = kBins / extent[axis];
            std::array<std::size_t, kBins> count{};
            std::array<glm::dvec3, kBins> blo, bhi;
            blo.fill(glm::dvec3(std::numeric_limits<double>::infinity()));
            bhi.fill(glm::dvec3(-std::numeric_limits<double>::infinity()));
            for (std::size_t i = begin; i < end; ++i) {
                const int b = bin(items[i].centre[axis], clo[axis], scale);
                ++count[std::size_t(b)];
                blo[std::size_t(b)] = glm::min(blo[std::size_t(b)], items[i].lo);
                bhi[std::size_t(b)] = glm::max(bhi[std::size_t(b)], items[i].hi);
            }
            // right_cost[k]: bins >= k.
            std::array<double, kBins> right_cost{};
            glm::dvec3 lo = blo.back(), hi = bhi.back();
            std::size_t right = 0;
            for (int k = kBins - 1; k >= 1; --k) {
                lo = glm::min(lo, blo[std::size_t(k)]);
                hi = glm::max(hi, bhi[std::size_t(k)]);
                right += count[std::size_t(k)];
                right_cost[std::size_t(k)] = right ? half_area(lo, hi) * double(right) : -1.0;
            }
            lo = blo.front();
            hi = bhi.front();
            std::size_t left = 0;
            for (int k = 1; k < kBins; ++k) {
                lo = glm::min(lo, blo[std::size_t(k - 1)]);
                hi = glm::max(hi, bhi[std::size_t(k - 1)]);
                left += count[std::size_t(k - 1)];
                if (left == 0 || right_cost[std::size_t(k)] < 0.0)
                    continue;
                const double cost =
                    kTriangleCost * (half_area(lo, hi) * double(left) + right_cost[std::size_t(k)]);
                if (cost < best.cost)
                    best = {axis, k, cost};
            }
        }
        assert(best.cost < std::numeric_limits<double>::infinity() &&
               "TriangleBvh::Build::best_split(): no split");
        return best;
    }
};

TriangleBvh::TriangleBvh(const std::vector<glm::dvec3>& corners) {
    assert(corners.size() % 3 == 0 && "TriangleBvh::TriangleBvh(): corners not 3 per triangle");
    Build build{{}, *this};
    const std::size_t triangles = corners.size() / 3;
    build.items.reserve(triangles);
    for (std::size_t i = 0; i < triangles; ++i) {
        const glm::dvec3 &a = corners[3 * i], &b = corners[3 * i + 1], &c = corners[3 * i + 2];
        const glm::dvec3 e1 = b - a, e2 = c - a;
        // crossing_t() rejects these for every ray (its determinant is 0 or not finite).
        if (!all_finite(a) || !all_finite(b) || !all_finite(c) || !all_finite(e1) ||
            !all_finite(e2) || e1 == glm::dvec3(0.0) || e2 == glm::dvec3(0.0))
            continue;
        const glm::dvec3 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
        build.items.push_back({lo, hi, 0.5 * lo + 0.5 * hi, std::uint32_t(i)});
        largest_coordinate_ = std::max({largest_coordinate_, max_abs(lo), max_abs(hi)});
    }
    if (build.items.empty())
        return;
    nodes_.reserve(2 * build.items.size());
    build.node(0, build.items.size(), 0);
    assert(depth_ < kStackSize && "TriangleBvh::TriangleBvh(): tree too deep for the stack");
    corners_.reserve(3 * build.items.size());
    ids_.reserve(build.items.size());
    for (const Build::Item& item : build.items) {
        ids_.push_back(item.id);
        corners_.insert(corners_.end(),
                        {corners[3 * std::size_t(item.id)], corners[3 * std::size_t(item.id) + 1],
                         corners[3 * std::size_t(item.id) + 2]});
    }
}

void TriangleBvh::intersect_all(const Ray& ray, std::vector<TriangleCrossing>& out) const {
    out.clear();
    // crossing_t() accepts nothing for a ray with a non-finite origin or direction.
    if (nodes_.empty() || !all_finite(ray.origin) || !all_finite(ray.dir))
        return;
    const double pad = kBoxPad * (max_abs(ray.origin) + largest_coordinate_);
    // Per axis: the origin moved to the padded boxes' low and high faces, 1 / dir, and
    // whether dir is (as good as) parallel to the axis' slabs.
    const glm::dvec3 origin_lo = ray.origin + pad, origin_hi = ray.origin - pad;
    glm::dvec3 inv;
    bool parallel[3];
    for (int i = 0; i < 3; ++i) {
        inv[i] = 1.0 / ray.dir[i];
        parallel[i] = !std::isfinite(inv[i]);
    }
    const auto box_hit = [&](const Node& node) {
        double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 3; ++i) {
            const double lo = node.lo[i] - origin_lo[i], hi = node.hi[i] - origin_hi[i];
            if (parallel[i]) {
                if (lo > 0.0 || hi < 0.0)
                    return false;
                continue;
            }
            const double t0 = lo * inv[i], t1 = hi * inv[i];
            t_near = std::max(t_near, std::min(t0, t1));
            t_far = std::min(t_far, std::max(t0, t1));
        }
        return t_near <= t_far;
    };
    std::uint32_t stack[kStackSize];
    std::size_t size = 0;
    stack[size++] = 0;
    while (size > 0) {
        const std::uint32_t index = stack[--size];
        const Node& node = nodes_[index];
        if (!box_hit(node))
            continue;
        if (node.count > 0) {
            for (std::uint32_t k = node.index; k < node.index + node.count; ++k)
                if (const std::optional<double> t =
                        crossing_t(ray, corners_[3 * k], corners_[3 * k + 1], corners_[3 * k + 2]))
                    out.push_back({*t, ids_[k]});
            continue;
        }
        stack[size++] = node.index;
        stack[size++] = index + 1;
    }
    std::sort(out.begin(), out.end(), [](const TriangleCrossing& x, const TriangleCrossing& y) {
        return x.t < y.t || (x.t == y.t && x.triangle < y.triangle);
    });
}

std::vector<TriangleCrossing> TriangleBvh::intersect_all(const Ray& ray) const {
    std::vector<TriangleCrossing> out;
    intersect_all(ray, out);
    return out;
}

} // namespace volfuse::reference
