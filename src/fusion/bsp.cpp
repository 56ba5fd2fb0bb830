// BSP build (thesis 002 Algorithms 2 and 3) and point location (see bsp.hpp).
#include "fusion/bsp.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <optional>

#include "fusion/split.hpp"

namespace volfuse::fusion {

namespace {

// True when some vertex of `shape` is more than epsilon in front of `plane`.
bool reaches_front(const ConvexPolyhedron& shape, const Plane& plane, double epsilon) {
    for (const Face& f : shape.faces())
        for (const auto& v : f.vertices)
            if (plane.distance(v) > epsilon)
                return true;
    return false;
}

// Algorithm 3, fast scheme: the first open face B_ik of F_i with some F_j (j != i)
// reaching in front of it. The thesis loops over i < j only; we try both orders so a
// fragment nested inside another is still separated by its own faces.
std::optional<Plane> find_plane_fast(const std::vector<Fragment>& frags, double epsilon) {
    for (std::size_t i = 0; i < frags.size(); ++i)
        for (std::size_t j = 0; j < frags.size(); ++j) {
            if (i == j)
                continue;
            for (const Face& face : frags[i].shape.faces())
                if (face.open && reaches_front(frags[j].shape, face.plane, epsilon))
                    return face.plane;
        }
    return std::nullopt;
}

// Algorithm 3, minimum-complexity scheme (§3.1.3): among all open face planes that
// separate their owner from another fragment, the one that splits the fewest
// fragments and, among those, leaves the most fragments wholly in front (separated
// from the owner behind it).
std::optional<Plane> find_plane_min_complexity(const std::vector<Fragment>& frags, double epsilon) {
    std::optional<Plane> best;
    std::size_t best_split = 0, best_front = 0;
    for (std::size_t i = 0; i < frags.size(); ++i)
        for (const Face& face : frags[i].shape.faces()) {
            if (!face.open)
                continue;
            std::size_t n_split = 0, n_front = 0;
            for (std::size_t j = 0; j < frags.size(); ++j) {
                if (j == i)
                    continue;
                const Side side = classify(frags[j].shape, face.plane, epsilon);
                n_split += side == Side::spanning;
                n_front += side == Side::front;
            }
            if (n_split + n_front == 0)
                continue; // separates nothing
            if (!best || n_split < best_split || (n_split == best_split && n_front > best_front)) {
                best = face.plane;
                best_split = n_split;
                best_front = n_front;
            }
        }
    return best;
}

// Closes every open face of `shape` lying on `plane` (it now bounds the cell).
void close_faces_on(ConvexPolyhedron& shape, const Plane& plane, double epsilon) {
    for (Face& f : shape.faces())
        if (f.open && face_on_plane(f, plane, epsilon))
            f.open = false;
}

struct Work {
    int node;
    std::vector<Fragment> fragments;
    int depth;
};

} // namespace

BspTree BspTree::build(const std::vector<ConvexPolyhedron>& shapes, const std::vector<int>& ids,
                       const BspOptions& options) {
    assert(shapes.size() == ids.size() && "BspTree::build(): one id per shape");
    const auto start = std::chrono::steady_clock::now();
    BspTree tree;
    double extent = 0.0;
    std::vector<Fragment> root;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        assert(!shapes[i].empty() && "BspTree::build(): empty shape");
        const Bounds3 b = shapes[i].bounds();
        const glm::dvec3 size = b.hi - b.lo;
        extent = std::max({extent, size.x, size.y, size.z, glm::length(b.hi), glm::length(b.lo)});
        Fragment f{ids[i], shapes[i]};
        for (Face& face : f.shape.faces())
            face.open = true;
        root.push_back(std::move(f));
    }
    tree.epsilon_ = options.relative_epsilon * std::max(extent, 1e-300);
    const double eps = tree.epsilon_;

    tree.nodes_.emplace_back();
    std::vector<Work> stack;
    stack.push_back({0, std::move(root), 0});
    while (!stack.empty()) {
        Work work = std::move(stack.back());
        stack.pop_back();
        assert(work.depth < 10000 && "BspTree::build(): runaway recursion");
        tree.stats_.fragments += long(work.fragments.size());
        for (const Fragment& f : work.fragments)
            tree.stats_.polygons += long(f.shape.faces().size());

        const std::optional<Plane> plane = options.scheme == PlaneScheme::fast
                                               ? find_plane_fast(work.fragments, eps)
                                               : find_plane_min_complexity(work.fragments, eps);
        if (!plane) { // complete: every fragment fills the same cell
            BspNode& leaf = tree.nodes_[std::size_t(work.node)];
            for (const Fragment& f : work.fragments)
                leaf.objects.push_back(f.object);
            std::sort(leaf.objects.begin(), leaf.objects.end());
            leaf.objects.erase(std::unique(leaf.objects.begin(), leaf.objects.end()),
                               leaf.objects.end());
            if (!work.fragments.empty()) {
                leaf.hull = std::move(work.fragments.front().shape);
                for (Face& face : leaf.hull.faces())
                    face.open = false;
                ++tree.stats_.leaves;
            }
            continue;
        }
        std::vector<Fragment> front, back;
        for (Fragment& f : work.fragments) {
            SplitResult parts = split(std::move(f.shape), *plane, eps);
            close_faces_on(parts.front, *plane, eps);
            close_faces_on(parts.back, *plane, eps);
            if (!parts.front.empty())
                front.push_back({f.object, std::move(parts.front)});
            if (!parts.back.empty())
                back.push_back({f.object, std::move(parts.back)});
        }
        assert(!front.empty() && !back.empty() && "BspTree::build(): plane separates nothing");
        const int front_node = int(tree.nodes_.size());
        const int back_node = front_node + 1;
        tree.nodes_.emplace_back();
        tree.nodes_.emplace_back();
        BspNode& node = tree.nodes_[std::size_t(work.node)];
        node.plane = *plane;
        node.front = front_node;
        node.back = back_node;
        stack.push_back({back_node, std::move(back), work.depth + 1});
        stack.push_back({front_node, std::move(front), work.depth + 1});
    }
    tree.stats_.nodes = int(tree.nodes_.size());
    tree.stats_.build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return tree;
}

int BspTree::locate(const glm::dvec3& p) const {
    if (nodes_.empty())
        return -1;
    int n = 0;
    while (!nodes_[std::size_t(n)].is_leaf()) {
        const BspNode& node = nodes_[std::size_t(n)];
        n = node.plane.distance(p) > 0.0 ? node.front : node.back;
    }
    return n;
}

} // namespace volfuse::fusion
