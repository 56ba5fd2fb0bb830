// The reference integral along one ray; ray_integrator.hpp states the rules.
#include "reference/ray_integrator.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include <volfuse/shading.hpp>
#include <volfuse/volume.hpp>

#include "reference/ray_intervals.hpp"

namespace volfuse::reference {

PreparedVolume prepare_volume(const SceneVolume& volume) {
    assert(volume.volume && "reference::prepare_volume(): volume without data");
    PreparedVolume prepared;
    prepared.volume = &volume;
    const glm::dmat4 world_from_index = volume.world_from_index();
    prepared.index_from_world = glm::inverse(world_from_index);
    prepared.world_gradient_from_index = glm::transpose(glm::inverse(glm::dmat3(world_from_index)));
    return prepared;
}

double sample_s(const SceneVolume& volume, const glm::dvec3& index_pos) {
    return volume.normalize(sample_trilinear(*volume.volume, index_pos));
}

glm::dvec3 world_gradient(const PreparedVolume& volume, const glm::dvec3& index_pos) {
    const SceneVolume& v = *volume.volume;
    glm::dvec3 g_index;
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 e(0.0);
        e[a] = 1.0;
        g_index[a] = 0.5 * (sample_s(v, index_pos + e) - sample_s(v, index_pos - e));
    }
    return volume.world_gradient_from_index * g_index;
}

RayResult integrate_ray(const Ray& ray, const std::vector<PreparedVolume>& volumes,
                        const std::vector<PreparedMesh>& meshes, const RaySettings& settings) {
    assert(settings.max_step > 0.0 && "reference::integrate_ray(): max_step must be > 0");
    // The ray in each volume's index space (same t).
    std::vector<glm::dvec3> origin(volumes.size()), dir(volumes.size());
    std::vector<std::optional<BoxHit>> hits(volumes.size());
    for (std::size_t i = 0; i < volumes.size(); ++i) {
        origin[i] = glm::dvec3(volumes[i].index_from_world * glm::dvec4(ray.origin, 1.0));
        dir[i] = glm::dvec3(volumes[i].index_from_world * glm::dvec4(ray.dir, 0.0));
        hits[i] = intersect_box(origin[i], dir[i], volumes[i].volume->volume->dims);
        if (hits[i] && !volumes[i].volume->clip_planes.empty())
            hits[i] = clip_hit(*hits[i], ray, volumes[i].volume->clip_planes);
    }
    const std::vector<SurfaceHit> surfaces =
        meshes.empty() ? std::vector<SurfaceHit>() : intersect_surfaces(ray, meshes);
    const glm::dvec3 view_dir = -ray.dir;

    RayResult result;
    glm::dvec3 colour(0.0);
    double opacity = 0.0;
    const auto done = [&] {
        return settings.early_termination && opacity >= kEarlyTerminationAlpha;
    };
    // [t0, t1] with the volumes `active`, in equal sub-steps no longer than max_step.
    const auto integrate = [&](double t0, double t1, const std::vector<int>& active) {
        const double length = t1 - t0;
        if (!(length > 0.0))
            return;
        const std::uint64_t steps =
            std::max<std::uint64_t>(1, std::uint64_t(std::ceil(length / settings.max_step)));
        const double h = length / double(steps);
        for (std::uint64_t q = 0; q < steps && !done(); ++q) {
            const double t = t0 + (double(q) + 0.5) * h;
            double sum_sigma = 0.0;
            glm::dvec3 sum_emission(0.0);
            for (int i : active) {
                const PreparedVolume& pv = volumes[std::size_t(i)];
                const SceneVolume& v = *pv.volume;
                const glm::dvec3 p = origin[std::size_t(i)] + t * dir[std::size_t(i)];
                const glm::dvec4 tf = v.tf.sample(sample_s(v, p));
                if (tf.a <= 0.0)
                    continue; // contributes sigma * rgb = 0, shaded or not
                glm::dvec3 rgb(tf);
                if (v.shading.enabled)
                    rgb = shade(v.shading, rgb, world_gradient(pv, p), view_dir);
                sum_sigma += tf.a;
                sum_emission += tf.a * rgb;
            }
            result.samples += active.size();
            const double a = -std::expm1(-sum_sigma * h);
            const double f = sum_sigma > 0.0 ? a / sum_sigma : h;
            colour += (1.0 - opacity) * f * sum_emission;
            opacity += (1.0 - opacity) * a;
        }
    };
    std::size_t next_surface = 0;
    // Composites every crossing with t <= until that is not done yet.
    const auto surfaces_until = [&](double until) {
        for (; next_surface < surfaces.size() && surfaces[next_surface].t <= until && !done();
             ++next_surface) {
            const glm::dvec4& c = surfaces[next_surface].rgba;
            colour += (1.0 - opacity) * glm::dvec3(c);
            opacity += (1.0 - opacity) * c.a;
        }
    };
    for (const RayInterval& interval : split_into_intervals(hits)) {
        surfaces_until(interval.t0);
        double t = interval.t0;
        while (!done() && next_surface < surfaces.size() &&
               surfaces[next_surface].t < interval.t1) {
            integrate(t, surfaces[next_surface].t, interval.volumes);
            t = surfaces[next_surface].t;
            surfaces_until(t);
        }
        if (!done())
            integrate(t, interval.t1, interval.volumes);
        if (done())
            break;
    }
    surfaces_until(std::numeric_limits<double>::infinity());
    result.rgba = glm::dvec4(colour, opacity);
    return result;
}

} // namespace volfuse::reference
