// Front-to-back traversal of the BSP tree into a render queue (see render_queue.hpp).
#include "fusion/render_queue.hpp"

namespace volfuse::fusion {

namespace {

// Visits the subtree at `n`, the eye's side of each plane first. `eye_in_front(plane)`
// says whether the eye is on the plane's front.
template <typename EyeInFront>
void traverse(const BspTree& tree, int n, const EyeInFront& eye_in_front,
              std::vector<QueueEntry>& out) {
    const BspNode& node = tree.nodes()[std::size_t(n)];
    if (node.is_leaf()) {
        if (!node.hull.empty())
            out.push_back({&node.hull, &node.objects, n});
        return;
    }
    const bool front_first = eye_in_front(node.plane);
    traverse(tree, front_first ? node.front : node.back, eye_in_front, out);
    traverse(tree, front_first ? node.back : node.front, eye_in_front, out);
}

} // namespace

std::vector<QueueEntry> render_queue_perspective(const BspTree& tree, const glm::dvec3& eye) {
    std::vector<QueueEntry> out;
    if (!tree.nodes().empty())
        traverse(
            tree, 0, [&](const Plane& p) { return p.distance(eye) > 0.0; }, out);
    return out;
}

std::vector<QueueEntry> render_queue_orthographic(const BspTree& tree,
                                                  const glm::dvec3& direction) {
    std::vector<QueueEntry> out;
    if (!tree.nodes().empty())
        traverse(
            tree, 0, [&](const Plane& p) { return glm::dot(p.normal, direction) < 0.0; }, out);
    return out;
}

} // namespace volfuse::fusion
