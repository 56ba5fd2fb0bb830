// demo_scene(): the built-in scene `volfuse render --demo` shows, made procedurally (no files).
//
// Two overlapping volumes of different resolution, orientation and transfer function:
//   "tissue": blobs, 96^3 voxels of 1 unit (a 96-unit cube), axis-aligned, a warm
//             soft-tissue-like transfer function;
//   "capsule": an ellipsoid ("sphere" kind) on a 64x48x40 grid with anisotropic spacing
//             (0.75, 1, 2.5), i.e. a 48x48x100 box, rotated 50 degrees about (0.3, 1, 0) and
//             shifted so that it cuts through the tissue, with a blue shell and a yellow core.
// The camera looks at both from the front-right-above at 512x512; step 0.5 units (about 200
// samples per ray through the ~100-unit scene, ~26 M samples a frame) keeps llvmpipe at
// seconds per frame.
#include <glm/gtc/matrix_transform.hpp>

#include <volfuse/scene_loader.hpp>

#include "scene_desc.hpp"

namespace volfuse {

namespace {

scene::VolumeDesc tissue_volume() {
    scene::VolumeDesc v;
    v.path = "demo.volumes[0]";
    v.name = "tissue";
    v.file = "procedural";
    scene::ProceduralSpec spec;
    spec.kind = scene::ProceduralKind::Blobs;
    spec.size = glm::ivec3(96);
    spec.spacing = glm::dvec3(1.0);
    spec.seed = 7;
    v.procedural = spec;
    v.window = glm::dvec2(0.0, 1.0);
    v.transfer.path = v.path + ".transfer_function";
    // s: transparent below 0.2; a faint red haze, then denser flesh tones toward the blob cores.
    v.transfer.points = {
        {0.00, {0.0, 0.0, 0.0, 0.0}},   {0.15, {0.6, 0.1, 0.1, 0.0}},
        {0.35, {0.8, 0.25, 0.2, 0.03}}, {0.65, {0.95, 0.55, 0.45, 0.1}},
        {1.00, {1.0, 0.9, 0.8, 0.35}},
    };
    v.transfer.opacity_unit = 1.0;
    v.shading.enabled = true;
    return v;
}

scene::VolumeDesc capsule_volume() {
    scene::VolumeDesc v;
    v.path = "demo.volumes[1]";
    v.name = "capsule";
    v.file = "procedural";
    scene::ProceduralSpec spec;
    spec.kind = scene::ProceduralKind::Sphere;
    spec.size = glm::ivec3(64, 48, 40);
    spec.spacing = glm::dvec3(0.75, 1.0, 2.5);
    v.procedural = spec;
    v.window = glm::dvec2(0.0, 1.0);
    v.transform =
        glm::translate(glm::dmat4(1.0), glm::dvec3(28.0, -10.0, 12.0)) *
        glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::normalize(glm::dvec3(0.3, 1.0, 0.0)));
    v.transfer.path = v.path + ".transfer_function";
    // s = 1 - r (r = 1 on the ellipsoid): a thin blue shell near r = 0.75, a yellow core inside
    // r = 0.25.
    v.transfer.points = {
        {0.00, {0.1, 0.3, 0.9, 0.0}}, {0.18, {0.1, 0.4, 1.0, 0.0}}, {0.25, {0.2, 0.6, 1.0, 0.12}},
        {0.32, {0.1, 0.4, 1.0, 0.0}}, {0.65, {1.0, 0.8, 0.2, 0.0}}, {0.80, {1.0, 0.85, 0.3, 0.3}},
        {1.00, {1.0, 1.0, 0.6, 0.6}},
    };
    v.transfer.opacity_unit = 1.0;
    return v;
}

} // namespace

Scene demo_scene() {
    scene::SceneDesc desc;
    desc.source = "demo";
    desc.width = 512;
    desc.height = 512;
    desc.background = glm::dvec4(0.02, 0.02, 0.05, 1.0);
    desc.camera.target = glm::dvec3(14.0, -6.0, 6.0);
    desc.camera.eye = *desc.camera.target + glm::dvec3(105.0, -205.0, 88.0);
    desc.camera.up = glm::dvec3(0.0, 0.0, 1.0);
    desc.camera.fov_y_deg = 30.0;
    desc.volumes = {tissue_volume(), capsule_volume()};
    desc.render.step = 0.5;
    return scene::build_scene(desc, {}, {}, {});
}

} // namespace volfuse
