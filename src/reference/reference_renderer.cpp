// The reference renderer: scene preparation, threads over rows, background, statistics.
#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <volfuse/error.hpp>
#include <volfuse/parallel.hpp>

#include "reference/ray_integrator.hpp"

namespace volfuse {

double default_max_step(const Scene& scene) {
    double spacing = std::numeric_limits<double>::infinity();
    bool shaded = false;
    for (const SceneVolume& v : scene.volumes) {
        const glm::dmat3 m(v.world_from_index());
        for (int a = 0; a < 3; ++a)
            spacing = std::min(spacing, glm::length(m[a]));
        shaded = shaded || v.shading.enabled;
    }
    return std::min(scene.render.step / 8.0, spacing / (shaded ? 64.0 : 16.0));
}

ReferenceRenderer::ReferenceRenderer(ReferenceOptions options) : options_(std::move(options)) {
    if (!(options_.max_step >= 0.0) || !std::isfinite(options_.max_step))
        throw std::invalid_argument("ReferenceRenderer: max_step must be finite and >= 0, got " +
                                    std::to_string(options_.max_step));
}

ReferenceRenderer::~ReferenceRenderer() = default;

void ReferenceRenderer::set_scene(const Scene& scene, std::shared_ptr<SceneResources>) {
    std::vector<reference::PreparedVolume> volumes;
    for (std::size_t i = 0; i < scene.volumes.size(); ++i) {
        const SceneVolume& v = scene.volumes[i];
        if (!v.volume)
            throw std::invalid_argument("ReferenceRenderer::set_scene(): volumes[" +
                                        std::to_string(i) + "] has no data");
        const glm::dmat4 m = v.world_from_index();
        const double det = glm::determinant(glm::dmat3(m));
        bool finite = std::isfinite(det);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                finite = finite && std::isfinite(m[c][r]);
        if (!finite || det == 0.0)
            throw InputError(scene.source, "volumes[" + std::to_string(i) + "] (" + v.name +
                                               "): world_from_index is singular or not finite");
        volumes.push_back(reference::prepare_volume(v));
    }
    const double step = options_.max_step > 0.0 ? options_.max_step : default_max_step(scene);
    if (!(step > 0.0) || !std::isfinite(step))
        throw InputError(scene.source, "render.step: must be a positive number, got " +
                                           std::to_string(scene.render.step));
    std::vector<reference::PreparedMesh> meshes;
    for (const SceneMesh& m : scene.meshes)
        meshes.push_back(reference::prepare_mesh(m));
    scene_ = &scene;
    volumes_ = std::move(volumes);
    meshes_ = std::move(meshes);
    max_step_ = step;
}

Frame ReferenceRenderer::render(const Camera& camera) {
    if (!scene_)
        throw std::logic_error("ReferenceRenderer::render(): no scene set");
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = *scene_;
    const int width = scene.width, height = scene.height;
    Frame frame;
    frame.image = Image(width, height);
    const reference::RaySettings settings{max_step_, scene.render.early_termination};
    const glm::dvec4 bg = scene.background;

    std::atomic<int> next_row{0};
    std::atomic<int> rows_done{0};
    std::atomic<std::uint64_t> samples{0};
    // Takes rows until none are left; `report` only on the calling thread.
    const auto work = [&](bool report) {
        std::uint64_t local_samples = 0;
        for (int y = next_row++; y < height; y = next_row++) {
            for (int x = 0; x < width; ++x) {
                const Ray ray = camera_ray(camera, width, height, x + 0.5, y + 0.5);
                const reference::RayResult r =
                    reference::integrate_ray(ray, volumes_, meshes_, settings);
                local_samples += r.samples;
                const glm::dvec3 rgb = glm::dvec3(r.rgba) + (1.0 - r.rgba.a) * glm::dvec3(bg);
                const double a = r.rgba.a + (1.0 - r.rgba.a) * bg.a;
                frame.image.at(x, y) = glm::vec4(glm::dvec4(rgb, a));
            }
            const int done = ++rows_done;
            if (report && options_.progress)
                options_.progress(double(done) / double(height));
        }
        samples += local_samples;
    };
    run_on_threads(worker_count(options_.threads, std::size_t(std::max(height, 0))),
                   [&](unsigned i) { work(i == 0); }); // the calling thread reports progress
    if (options_.progress)
        options_.progress(1.0);

    frame.stats.rays = std::uint64_t(width) * std::uint64_t(height);
    frame.stats.samples = samples;
    frame.stats.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return frame;
}

std::unique_ptr<Renderer> make_reference_renderer(ReferenceOptions options) {
    return std::make_unique<ReferenceRenderer>(std::move(options));
}

} // namespace volfuse
