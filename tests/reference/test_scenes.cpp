// Procedural volumes and scenes for the reference tests (test_scenes.hpp).
#include "test_scenes.hpp"

namespace volfuse::testing {

std::shared_ptr<const Volume> make_volume(const glm::ivec3& dims,
                                          const std::function<double(int, int, int)>& value,
                                          const glm::dmat4& world_from_index) {
    auto v = std::make_shared<Volume>();
    v->dims = dims;
    std::vector<float> values(v->voxel_count());
    std::size_t n = 0;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i)
                values[n++] = float(value(i, j, k));
    v->values = std::move(values);
    v->world_from_index = world_from_index;
    v->source = "procedural:test";
    v->compute_range();
    return v;
}

TransferFunction constant_tf(const glm::dvec3& rgb, double alpha, double opacity_unit) {
    return TransferFunction({{0.0, glm::dvec4(rgb, alpha)}}, opacity_unit);
}

SceneVolume scene_volume(std::shared_ptr<const Volume> volume, TransferFunction tf, double lo,
                         double hi) {
    SceneVolume sv;
    sv.name = "test";
    sv.volume = std::move(volume);
    sv.window_lo = lo;
    sv.window_hi = hi;
    sv.tf = std::move(tf);
    return sv;
}

Camera ortho_camera(const glm::dvec3& eye, const glm::dvec3& target, double height) {
    Camera c;
    c.projection = Projection::Orthographic;
    c.eye = eye;
    c.target = target;
    c.up = {0.0, 1.0, 0.0};
    c.height = height;
    return c;
}

Scene base_scene(int width, int height, const glm::dvec4& bg) {
    Scene scene;
    scene.width = width;
    scene.height = height;
    scene.background = bg;
    scene.render.renderer = "reference";
    scene.render.step = 0.5;
    scene.render.early_termination = false;
    scene.source = "test";
    return scene;
}

} // namespace volfuse::testing
