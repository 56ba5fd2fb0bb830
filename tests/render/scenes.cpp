// Procedural test scenes (see scenes.hpp).
#include "scenes.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

namespace volfuse::testing {

std::shared_ptr<Volume> blob_volume(glm::ivec3 dims, glm::dvec3 spacing, unsigned seed) {
    auto v = std::make_shared<Volume>();
    v->dims = dims;
    v->source_type = VoxelType::F32;
    v->source = "procedural:blobs";
    v->world_from_index = glm::scale(glm::dmat4(1.0), spacing);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    struct Blob {
        glm::dvec3 c;
        double r, a;
    };
    std::vector<Blob> blobs;
    for (int b = 0; b < 6; ++b)
        blobs.push_back({glm::dvec3(u(rng), u(rng), u(rng)) * 0.6 + 0.2, 0.12 + 0.15 * u(rng),
                         0.5 + 0.5 * u(rng)});
    std::vector<float> values(v->voxel_count());
    std::size_t n = 0;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(dims);
                double s = 0.0;
                for (const Blob& b : blobs) {
                    const glm::dvec3 d = (p - b.c) / b.r;
                    s += b.a * std::exp(-glm::dot(d, d));
                }
                values[n++] = float(std::min(s, 1.0));
            }
    v->values = std::move(values);
    v->compute_range();
    return v;
}

SceneVolume centred_volume(std::shared_ptr<const Volume> volume, glm::dvec3 axis, double angle_deg,
                           glm::dvec3 colour, double opacity) {
    SceneVolume sv;
    sv.name = volume->source;
    const Box3 b = world_bounds(volume->world_from_index, volume->dims);
    sv.transform = glm::rotate(glm::dmat4(1.0), glm::radians(angle_deg), glm::normalize(axis)) *
                   glm::translate(glm::dmat4(1.0), -0.5 * (b.lo + b.hi));
    sv.volume = std::move(volume);
    sv.window_lo = 0.0;
    sv.window_hi = 1.0;
    sv.tf = TransferFunction({{0.0, {colour, 0.0}},
                              {0.2, {colour, 0.0}},
                              {0.6, {glm::mix(colour, glm::dvec3(1.0), 0.3), opacity * 0.5}},
                              {1.0, {glm::dvec3(1.0), opacity}}},
                             1.0);
    return sv;
}

Scene test_scene(std::vector<SceneVolume> volumes, Projection projection) {
    Scene scene;
    scene.width = scene.height = 128;
    scene.camera.projection = projection;
    scene.camera.eye = {30.0, 45.0, 140.0};
    scene.camera.target = {0.0, 0.0, 0.0};
    scene.camera.up = {0.0, 1.0, 0.0};
    scene.camera.fov_y_deg = 35.0;
    scene.camera.height = 90.0;
    scene.background = {0.1, 0.1, 0.15, 1.0};
    scene.volumes = std::move(volumes);
    scene.render.step = 0.5;
    scene.render.early_termination = false;
    scene.source = "test";
    return scene;
}

Scene plateau_scene(int brick_size) {
    auto v = std::make_shared<Volume>();
    v->dims = {48, 48, 48};
    std::vector<float> values;
    for (int k = 0; k < 48; ++k)
        for (int j = 0; j < 48; ++j)
            for (int i = 0; i < 48; ++i) {
                const double r = glm::length(glm::dvec3(i, j, k) - 23.5);
                values.push_back(float(0.8 * std::clamp((18.0 - r) / 3.0, 0.0, 1.0)));
            }
    v->values = std::move(values);
    v->compute_range();
    v->source = "procedural:plateau";
    Scene scene = test_scene({centred_volume(v, {0, 1, 0}, 20.0, {0.3, 0.6, 0.9}, 0.08)});
    scene.camera.eye *= 0.45;
    scene.width = scene.height = 96;
    scene.render.brick_size = brick_size;
    return scene;
}

Scene thin_band_scene(int brick_size) {
    Scene scene = test_scene({centred_volume(blob_volume({40, 40, 40}, {1.0, 1.0, 1.0}, 7),
                                             {1, 0, 0}, 30.0, {0.9, 0.7, 0.3}, 0.5)});
    scene.width = scene.height = 96;
    scene.render.brick_size = brick_size;
    scene.volumes[0].tf = TransferFunction({{0.0, {0.0, 0.0, 0.0, 0.0}},
                                            {0.45, {0.9, 0.6, 0.2, 0.0}},
                                            {0.5, {1.0, 0.8, 0.3, 0.9}},
                                            {0.55, {0.9, 0.6, 0.2, 0.0}},
                                            {1.0, {0.0, 0.0, 0.0, 0.0}}},
                                           1.0);
    return scene;
}

Frame render(const std::string& renderer, const Scene& scene) {
    auto r = make_renderer(renderer);
    r->set_scene(scene);
    return r->render(scene.camera);
}

SceneMesh placed_mesh(TriangleMesh mesh, const glm::dmat4& transform, glm::dvec3 colour,
                      double opacity) {
    SceneMesh sm;
    sm.name = "mesh";
    sm.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
    sm.transform = transform;
    sm.color = colour;
    sm.opacity = opacity;
    return sm;
}

Scene three_skulls_scene(const Volume& head) {
    Scene scene = test_scene({});
    scene.width = scene.height = 80;
    scene.camera.eye = {-420.0, 380.0, 160.0};
    scene.camera.target = {20.0, -10.0, 10.0};
    scene.camera.up = {0.0, 0.0, 1.0};
    scene.camera.fov_y_deg = 38.0;
    scene.render.step = 1.0;
    const int factors[3] = {2, 3, 4};
    const glm::dvec3 colours[3] = {{1.0, 0.8, 0.6}, {0.5, 0.7, 1.0}, {0.6, 1.0, 0.6}};
    const glm::dvec3 offsets[3] = {{0, 0, 0}, {45, 20, 10}, {-20, 50, -15}};
    const glm::dvec3 axes[3] = {{0, 0, 1}, {0, 1, 1}, {1, 0, 1}};
    for (int i = 0; i < 3; ++i) {
        SceneVolume sv;
        sv.name = "colin27/" + std::to_string(factors[i]);
        sv.volume = std::make_shared<const Volume>(downsample(head, factors[i]));
        sv.transform = glm::translate(glm::dmat4(1.0), offsets[i]) *
                       glm::rotate(glm::dmat4(1.0), glm::radians(25.0 * i), axes[i]);
        sv.window_lo = 0.0;
        sv.window_hi = 255.0;
        sv.tf = TransferFunction({{0.0, {colours[i], 0.0}},
                                  {0.15, {colours[i], 0.0}},
                                  {0.4, {colours[i], 0.01}},
                                  {0.6, {glm::dvec3(1.0), 0.05}},
                                  {1.0, {glm::dvec3(1.0), 0.1}}},
                                 1.0);
        scene.volumes.push_back(std::move(sv));
    }
    return scene;
}

} // namespace volfuse::testing
