// The reference integral along one ray; ray_integrator.hpp states the rules.
#include "reference/ray_integrator.hpp"

#include <cassert>
#include <cmath>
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
                        const RaySettings& settings) {
    assert(settings.max_step > 0.0 && "reference::integrate_ray(): max_step must be > 0");
    // The ray in each volume's index space (same t).
    std::vector<glm::dvec3> origin(volumes.size()), dir(volumes.size());
    std::vector<std::optional<BoxHit>> hits(volumes.size());
    for (std::size_t i = 0; i < volumes.size(); ++i) {
        origin[i] = glm::dvec3(volumes[i].index_from_world * glm::dvec4(ray.origin, 1.0));
        dir[i] = glm::dvec3(volumes[i].index_from_world * glm::dvec4(ray.dir, 0.0));
        hits[i] = intersect_box(origin[i], dir[i], volumes[i].volume->volume->dims);
    }
    const glm::dvec3 view_dir = -ray.dir;

    RayResult result;
    glm::dvec3 colour(0.0);
    double opacity = 0.0;
    for (const RayInterval& interval : split_into_intervals(hits)) {
        const double length = interval.t1 - interval.t0;
        const std::uint64_t steps =
            std::max<std::uint64_t>(1, std::uint64_t(std::ceil(length / settings.max_step)));
        const double h = length / double(steps);
        for (std::uint64_t q = 0; q < steps; ++q) {
            const double t = interval.t0 + (double(q) + 0.5) * h;
            double sum_sigma = 0.0;
            glm::dvec3 sum_emission(0.0);
            for (int i : interval.volumes) {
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
            result.samples += interval.volumes.size();
            const double a = -std::expm1(-sum_sigma * h);
            const double f = sum_sigma > 0.0 ? a / sum_sigma : h;
            colour += (1.0 - opacity) * f * sum_emission;
            opacity += (1.0 - opacity) * a;
            if (settings.early_termination && opacity >= kEarlyTerminationAlpha) {
                result.rgba = glm::dvec4(colour, opacity);
                return result;
            }
        }
    }
    result.rgba = glm::dvec4(colour, opacity);
    return result;
}

} // namespace volfuse::reference
