// Ray/box intersection and the splitting of a ray into intervals (ray_intervals.hpp).
#include "reference/ray_intervals.hpp"

#include <algorithm>
#include <limits>

namespace volfuse::reference {

std::optional<BoxHit> intersect_box(const glm::dvec3& origin_index, const glm::dvec3& dir_index,
                                    const glm::ivec3& dims) {
    double t_enter = 0.0;
    double t_exit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const double lo = -0.5, hi = double(dims[a]) - 0.5;
        if (dir_index[a] == 0.0) {
            if (origin_index[a] < lo || origin_index[a] > hi)
                return std::nullopt;
            continue;
        }
        double ta = (lo - origin_index[a]) / dir_index[a];
        double tb = (hi - origin_index[a]) / dir_index[a];
        if (ta > tb)
            std::swap(ta, tb);
        t_enter = std::max(t_enter, ta);
        t_exit = std::min(t_exit, tb);
    }
    if (!(t_exit > t_enter))
        return std::nullopt;
    return BoxHit{t_enter, t_exit};
}

std::optional<BoxHit> clip_hit(const BoxHit& hit, const Ray& ray,
                               const std::vector<ClipPlane>& planes) {
    double t0 = hit.t_enter, t1 = hit.t_exit;
    for (const ClipPlane& c : planes) {
        // distance(origin + t dir) = d0 + t dd, kept where >= 0.
        const double d0 = c.distance(ray.origin), dd = glm::dot(ray.dir, c.normal);
        if (dd == 0.0) {
            if (d0 < 0.0)
                return std::nullopt;
        } else if (dd > 0.0) {
            t0 = std::max(t0, -d0 / dd);
        } else {
            t1 = std::min(t1, -d0 / dd);
        }
    }
    if (!(t1 > t0))
        return std::nullopt;
    return BoxHit{t0, t1};
}

std::vector<RayInterval> split_into_intervals(const std::vector<std::optional<BoxHit>>& hits) {
    std::vector<double> events;
    for (const std::optional<BoxHit>& h : hits) {
        if (h) {
            events.push_back(h->t_enter);
            events.push_back(h->t_exit);
        }
    }
    std::sort(events.begin(), events.end());
    events.erase(std::unique(events.begin(), events.end()), events.end());
    std::vector<RayInterval> intervals;
    for (std::size_t e = 0; e + 1 < events.size(); ++e) {
        RayInterval interval;
        interval.t0 = events[e];
        interval.t1 = events[e + 1];
        // Events are the boxes' own bounds, so a box covers the whole interval or none of it.
        for (std::size_t v = 0; v < hits.size(); ++v)
            if (hits[v] && hits[v]->t_enter <= interval.t0 && hits[v]->t_exit >= interval.t1)
                interval.volumes.push_back(int(v));
        if (!interval.volumes.empty())
            intervals.push_back(std::move(interval));
    }
    return intervals;
}

} // namespace volfuse::reference
