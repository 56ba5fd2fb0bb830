// The CPU picture of a scene's BSP cells, translucent and outlined, coloured by object set
// (see include/volfuse/fusion.hpp). Rays are traced against each cell's hull as the
// intersection of its face planes, in render-queue order, rows shared among threads.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <volfuse/fusion.hpp>
#include <volfuse/parallel.hpp>

#include "fusion/cell_sets.hpp"

namespace volfuse {

namespace {

// A queue entry prepared for tracing: its face planes and a bounding sphere (world space).
struct TracedCell {
    std::vector<fusion::Plane> planes;
    glm::dvec3 centre{0.0};
    double radius = 0.0;
    glm::dvec3 color{0.0};
};

struct Hit {
    double t_in = -std::numeric_limits<double>::infinity();
    double t_out = std::numeric_limits<double>::infinity();
    int face_in = -1, face_out = -1;
};

// The ray's interval inside `cell`; false when it misses or the cell lies behind the origin.
bool trace(const TracedCell& cell, const Ray& ray, Hit& hit) {
    const glm::dvec3 oc = cell.centre - ray.origin;
    const double along = glm::dot(oc, ray.dir);
    if (glm::dot(oc, oc) - along * along > cell.radius * cell.radius || along + cell.radius < 0.0)
        return false;
    hit = Hit{};
    for (std::size_t f = 0; f < cell.planes.size(); ++f) {
        const fusion::Plane& p = cell.planes[f];
        const double denom = glm::dot(p.normal, ray.dir);
        const double dist = p.distance(ray.origin);
        if (std::abs(denom) < 1e-12) {
            if (dist > 0.0)
                return false;
            continue;
        }
        const double t = -dist / denom;
        if (denom < 0.0 && t > hit.t_in) {
            hit.t_in = t;
            hit.face_in = int(f);
        } else if (denom > 0.0 && t < hit.t_out) {
            hit.t_out = t;
            hit.face_out = int(f);
        }
    }
    return hit.face_out >= 0 && hit.t_in < hit.t_out && hit.t_out > 0.0;
}

// Distance (world units) between the ray and the nearest edge of face `f`, measured
// across the ray, for a ray point `p` on that face. The face polygon is its plane cut by
// every other face's half-space, so the nearest boundary line in the plane is the nearest
// of the lines f ∩ g; that in-plane distance is then foreshortened as seen along the ray.
double edge_distance(const TracedCell& cell, int f, const glm::dvec3& p, const glm::dvec3& dir) {
    const glm::dvec3 nf = cell.planes[std::size_t(f)].normal;
    const double across_f = glm::dot(dir, nf);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < cell.planes.size(); ++g) {
        if (int(g) == f)
            continue;
        const fusion::Plane& pg = cell.planes[g];
        const double c = glm::dot(nf, pg.normal);
        const double sine2 = 1.0 - c * c;
        if (sine2 < 1e-12)
            continue; // parallel faces meet in no edge
        const double sine = std::sqrt(sine2);
        const double in_plane = std::max(0.0, -pg.distance(p)) / sine;
        const glm::dvec3 u = (pg.normal - c * nf) / sine; // in f's plane, toward the line
        const double along_u = glm::dot(dir, u);
        const double den = std::sqrt(along_u * along_u + across_f * across_f);
        best = std::min(best, den > 1e-9 ? in_plane * std::abs(across_f) / den : in_plane);
    }
    return best;
}

void composite(glm::dvec4& acc, const glm::dvec3& rgb, double alpha) {
    const double w = (1.0 - acc.a) * alpha;
    acc += glm::dvec4(w * rgb, w);
}

} // namespace

Image render_cell_image(const Scene& scene, const Camera& camera, BspScheme scheme,
                        const CellImageOptions& o) {
    if (o.width < 1 || o.height < 1 || !(o.edge_width_px > 0.0))
        throw std::invalid_argument("render_cell_image(): size must be at least 1x1 and the "
                                    "edge width positive");
    const fusion::SceneCells cells =
        fusion::build_scene_cells(scene, {fusion::plane_scheme(scheme)});
    const fusion::CellSets sets = fusion::cell_sets(scene, cells);
    std::vector<TracedCell> queue;
    for (const fusion::QueueEntry& e : fusion::camera_queue(cells, camera)) {
        TracedCell t;
        for (const fusion::Face& f : e.hull->faces())
            t.planes.push_back(f.plane);
        t.centre = e.hull->centroid();
        for (const fusion::Face& f : e.hull->faces())
            for (const glm::dvec3& v : f.vertices)
                t.radius = std::max(t.radius, glm::length(v - t.centre));
        t.radius *= 1.0 + 1e-9;
        const int c = cells.cell_of[std::size_t(e.node)];
        t.color = glm::dvec3(sets.sets[std::size_t(sets.set_of_cell[std::size_t(c)])].color);
        queue.push_back(std::move(t));
    }

    // World size of one pixel at distance t along a ray: perspective k t, orthographic k.
    const bool perspective = camera.projection == Projection::Perspective;
    const double k = perspective ? 2.0 * std::tan(glm::radians(camera.fov_y_deg) * 0.5) / o.height
                                 : camera.height / o.height;
    const auto pixel_size = [&](double t) { return perspective ? k * std::max(t, 0.0) : k; };
    // Coverage of a line of the given width, with a one-pixel ramp for antialiasing.
    const auto edge_alpha = [&](double distance_px) {
        return double(o.edge_opacity) *
               std::clamp(0.5 * o.edge_width_px + 0.5 - distance_px, 0.0, 1.0);
    };
    const glm::dvec3 edge_rgb(o.edge_color);
    const glm::dvec4 bg(o.background);

    Image image(o.width, o.height);
    std::atomic<int> next_row{0};
    const auto work = [&] {
        for (int y = next_row++; y < o.height; y = next_row++)
            for (int x = 0; x < o.width; ++x) {
                const Ray ray = camera_ray(camera, o.width, o.height, x + 0.5, y + 0.5);
                glm::dvec4 acc(0.0);
                for (const TracedCell& cell : queue) {
                    Hit h;
                    if (!trace(cell, ray, h))
                        continue;
                    const bool enters = h.face_in >= 0 && h.t_in > 0.0;
                    if (enters) {
                        const glm::dvec3 p = ray.origin + h.t_in * ray.dir;
                        composite(acc, edge_rgb,
                                  edge_alpha(edge_distance(cell, h.face_in, p, ray.dir) /
                                             pixel_size(h.t_in)));
                    }
                    const glm::dvec3 n =
                        cell.planes[std::size_t(enters ? h.face_in : h.face_out)].normal;
                    const double shade = 0.6 + 0.4 * std::abs(glm::dot(n, ray.dir));
                    composite(acc, shade * cell.color, double(o.fill_opacity));
                    const glm::dvec3 q = ray.origin + h.t_out * ray.dir;
                    composite(acc, edge_rgb,
                              edge_alpha(edge_distance(cell, h.face_out, q, ray.dir) /
                                         pixel_size(h.t_out)));
                    if (acc.a >= 0.999)
                        break;
                }
                const glm::dvec3 rgb = glm::dvec3(acc) + (1.0 - acc.a) * glm::dvec3(bg);
                image.at(x, y) = glm::vec4(glm::dvec4(rgb, acc.a + (1.0 - acc.a) * bg.a));
            }
    };
    run_on_threads(worker_count(o.threads, std::size_t(std::max(o.height, 0))),
                   [&](unsigned) { work(); });
    return image;
}

} // namespace volfuse
