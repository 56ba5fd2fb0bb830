// save_scene() against load_scene(): a scene loaded, saved and loaded again is the same Scene
// (every value the Scene holds, compared exactly but for clip-plane normals), for procedural
// volumes, shapes, clip planes, an isosurface, the demo scene, edits made after loading and, with
// the fetched data, a scene of files (relative paths rewritten for another folder) and one with
// molecules.
#include <fstream>
#include <gtest/gtest.h>

#include <volfuse/error.hpp>
#include <volfuse/scene_loader.hpp>
#include <volfuse/scene_writer.hpp>

#include "testing.hpp"

namespace fs = std::filesystem;
using volfuse::Scene;

namespace {

void expect_same_shading(const volfuse::Shading& a, const volfuse::Shading& b) {
    EXPECT_EQ(a.enabled, b.enabled);
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.diffuse, b.diffuse);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.shininess, b.shininess);
}

void expect_same(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.camera.projection, b.camera.projection);
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.camera.target, b.camera.target);
    EXPECT_EQ(a.camera.up, b.camera.up);
    EXPECT_EQ(a.camera.fov_y_deg, b.camera.fov_y_deg);
    EXPECT_EQ(a.camera.height, b.camera.height);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.background, b.background);
    ASSERT_EQ(a.volumes.size(), b.volumes.size());
    for (std::size_t i = 0; i < a.volumes.size(); ++i) {
        SCOPED_TRACE("volume " + a.volumes[i].name);
        const volfuse::SceneVolume& u = a.volumes[i];
        const volfuse::SceneVolume& v = b.volumes[i];
        EXPECT_EQ(u.name, v.name);
        EXPECT_EQ(u.volume->dims, v.volume->dims);
        EXPECT_EQ(u.volume->world_from_index, v.volume->world_from_index);
        EXPECT_EQ(u.volume->min_value, v.volume->min_value);
        EXPECT_EQ(u.volume->max_value, v.volume->max_value);
        EXPECT_EQ(u.transform, v.transform);
        EXPECT_EQ(u.window_lo, v.window_lo);
        EXPECT_EQ(u.window_hi, v.window_hi);
        EXPECT_EQ(u.tf.opacity_unit(), v.tf.opacity_unit());
        ASSERT_EQ(u.tf.points().size(), v.tf.points().size());
        for (std::size_t k = 0; k < u.tf.points().size(); ++k) {
            EXPECT_EQ(u.tf.points()[k].s, v.tf.points()[k].s);
            EXPECT_EQ(u.tf.points()[k].rgba, v.tf.points()[k].rgba);
        }
        EXPECT_EQ(u.preintegrated, v.preintegrated);
        expect_same_shading(u.shading, v.shading);
        ASSERT_EQ(u.clip_planes.size(), v.clip_planes.size());
        for (std::size_t k = 0; k < u.clip_planes.size(); ++k) {
            EXPECT_EQ(u.clip_planes[k].point, v.clip_planes[k].point);
            // The loader normalises a plane's normal, and normalising a unit vector again may
            // move it by an ulp: the one value that is not read back bit for bit.
            EXPECT_LT(glm::length(u.clip_planes[k].normal - v.clip_planes[k].normal), 1e-15);
        }
    }
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t i = 0; i < a.meshes.size(); ++i) {
        SCOPED_TRACE("mesh " + a.meshes[i].name);
        const volfuse::SceneMesh& u = a.meshes[i];
        const volfuse::SceneMesh& v = b.meshes[i];
        EXPECT_EQ(u.name, v.name);
        EXPECT_EQ(u.mesh->positions, v.mesh->positions);
        EXPECT_EQ(u.mesh->triangles, v.mesh->triangles);
        EXPECT_EQ(u.transform, v.transform);
        EXPECT_EQ(u.color, v.color);
        EXPECT_EQ(u.opacity, v.opacity);
        expect_same_shading(u.shading, v.shading);
    }
    const volfuse::RenderSettings& r = a.render;
    const volfuse::RenderSettings& s = b.render;
    EXPECT_EQ(r.renderer, s.renderer);
    EXPECT_EQ(r.step, s.step);
    EXPECT_EQ(r.early_termination, s.early_termination);
    EXPECT_EQ(r.bsp, s.bsp);
    EXPECT_EQ(r.shaders, s.shaders);
    EXPECT_EQ(r.abuffer.arrays, s.abuffer.arrays);
    EXPECT_EQ(r.abuffer.paging, s.abuffer.paging);
    EXPECT_EQ(r.abuffer.initial_pool, s.abuffer.initial_pool);
    EXPECT_EQ(r.brick_size, s.brick_size);
    EXPECT_EQ(r.gradients, s.gradients);
    EXPECT_EQ(r.gpu_memory, s.gpu_memory);
    EXPECT_EQ(r.oracle, s.oracle);
    EXPECT_EQ(r.oracle_threshold, s.oracle_threshold);
    EXPECT_EQ(r.adaptive_lmax, s.adaptive_lmax);
}

fs::path scratch(const std::string& name) {
    const fs::path dir = volfuse::testing::output_dir() / "scene_writer" / name;
    fs::create_directories(dir);
    return dir;
}

Scene save_and_load(const Scene& scene, const fs::path& file) {
    volfuse::save_scene(scene, file);
    return volfuse::load_scene(file);
}

const char* kProceduralScene = R"({
  "camera": { "projection": "orthographic", "eye": [3, -90, 20], "target": [1, 2, 3],
              "up": [0, 0, 1], "height": 80.5 },
  "image": { "size": [96, 64], "background": [0.1, 0.2, 0.3] },
  "clip_planes": [ { "point": [0, 0, 5], "normal": [0, 1, -1] } ],
  "volumes": [
    { "name": "blobs", "file": "procedural",
      "procedural": { "kind": "blobs", "size": [24, 20, 16], "spacing": [1, 1.5, 2], "seed": 3 },
      "transform": { "translate": [1, 2, 3], "rotate": { "axis": [1, 1, 0], "angle": 33.3 } },
      "transfer_function": { "preset": "ct-bone", "opacity_unit": 2.5, "preintegrated": true },
      "shading": { "enabled": true, "shininess": 12 },
      "clip_planes": [ { "point": [1, 0, 0], "normal": [1, 0, 0] } ] },
    { "file": "procedural", "procedural": { "kind": "sphere", "size": [16, 16, 16], "value": 7 },
      "window": [0.5, 6], "downsample": 2,
      "transfer_function": { "points": [[0, 0, 0, 0, 0], [0.3, 0.1, 0.2, 0.3, 0.01],
                                        [1, 1, 0.9, 0.8, 0.7]] } }
  ],
  "meshes": [
    { "name": "probe", "shape": { "kind": "cylinder", "radius": 2, "length": 30, "segments": 12 },
      "transform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1],
      "color": [0.9, 0.8, 0.3], "opacity": 0.4 },
    { "shape": { "kind": "box", "size": [3, 4, 5] }, "shading": { "enabled": false } },
    { "shape": { "kind": "sphere", "radius": 3, "subdivisions": 1 }, "opacity": 1 }
  ],
  "isosurfaces": [ { "volume": "blobs", "value": 0.4, "color": [0.2, 0.9, 0.2], "opacity": 0.3 } ],
  "render": { "renderer": "abuffer", "step": 0.25, "early_termination": false,
              "bsp": "minimum-complexity", "shaders": "per-count",
              "abuffer": { "arrays": [4, 12], "paging": false, "initial_pool": 1000 },
              "brick_size": 16, "gradients": "central-differences", "gpu_memory": 300.5,
              "oracle": "data", "oracle_threshold": 0.05, "adaptive": { "lmax": 2 } }
})";

} // namespace

TEST(SceneWriter, ProceduralSceneRoundTrips) {
    const fs::path dir = scratch("procedural");
    std::ofstream(dir / "in.json") << kProceduralScene;
    const Scene loaded = volfuse::load_scene(dir / "in.json");
    ASSERT_EQ(loaded.meshes.size(), 4u);
    const Scene again = save_and_load(loaded, dir / "out.json");
    expect_same(loaded, again);
}

TEST(SceneWriter, DemoSceneRoundTrips) {
    const Scene demo = volfuse::demo_scene();
    expect_same(demo, save_and_load(demo, scratch("demo") / "demo.json"));
}

TEST(SceneWriter, EditsAreSaved) {
    Scene scene = volfuse::demo_scene();
    scene.camera = volfuse::orbit(scene.camera, 37.0);
    scene.volumes[0].window_hi = 0.8;
    scene.volumes[1].tf = volfuse::TransferFunction::preset("viridis", 3.0);
    scene.volumes.erase(scene.volumes.begin()); // hidden in the viewer
    scene.render.renderer = "cell-slice";
    expect_same(scene, save_and_load(scene, scratch("edits") / "edited.json"));
}

TEST(SceneWriter, IsosurfaceWithoutItsVolumeIsAnError) {
    const fs::path dir = scratch("iso");
    std::ofstream(dir / "in.json") << kProceduralScene;
    Scene scene = volfuse::load_scene(dir / "in.json");
    scene.volumes.erase(scene.volumes.begin());
    try {
        volfuse::scene_json(scene, dir);
        FAIL() << "no error";
    } catch (const volfuse::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("\"blobs\", which the scene no longer has"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SceneWriter, VolumesGivenInMemoryAreAnError) {
    volfuse::SceneOverrides overrides;
    overrides.volumes["given"] = volfuse::demo_scene().volumes[0].volume;
    const Scene scene =
        volfuse::parse_scene(R"({"volumes": [{"file": "given"}]})", {}, "t.json", {}, overrides);
    EXPECT_TRUE(scene.volumes[0].origin.empty());
    EXPECT_THROW(volfuse::scene_json(scene, {}), volfuse::InputError);
}

TEST(SceneWriter, LinesGivenInMemoryAreRefusedByName) {
    volfuse::SceneOverrides overrides;
    overrides.lines["given"] = std::make_shared<const volfuse::LineSet>(
        volfuse::LineSet{{{{0, 0, 0}, {10, 0, 0}}, {{0, 5, 0}, {10, 5, 2}, {20, 5, 0}}}});
    const Scene scene =
        volfuse::parse_scene(R"({"lines": [{"file": "given", "name": "arcuate", "max_lines": 1}]})",
                             {}, "t.json", {}, overrides);
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_FALSE(scene.meshes[0].mesh->triangles.empty());
    EXPECT_TRUE(scene.meshes[0].origin.empty());
    try {
        volfuse::scene_json(scene, {});
        FAIL() << "saved a scene whose lines exist only in memory";
    } catch (const volfuse::InputError& e) {
        EXPECT_NE(
            std::string(e.what()).find("mesh \"arcuate\" was made in code or given in memory"),
            std::string::npos)
            << e.what();
    }
}

TEST(SceneWriter, MadeInCodeIsAnError) {
    Scene scene = volfuse::demo_scene();
    scene.volumes[0].origin.clear();
    EXPECT_THROW(volfuse::scene_json(scene, {}), volfuse::InputError);
}

TEST(SceneWriter, FilesAreRelativeToTheSavedScene) {
    const fs::path skulls = fs::path(VOLFUSE_SOURCE_DIR) / "scenes" / "three-skulls.json";
    VOLFUSE_REQUIRE_DATA(volfuse::testing::data_path("mricron/ch2.nii.gz"));
    const Scene loaded = volfuse::load_scene(skulls);
    const fs::path dir = scratch("files") / "deeper";
    fs::create_directories(dir);
    const std::string text = volfuse::scene_json(loaded, dir);
    EXPECT_EQ(text.find("\"file\": \"/"), std::string::npos) << text.substr(0, 2000);
    expect_same(loaded, save_and_load(loaded, dir / "skulls.json"));
}

TEST(SceneWriter, MoleculesRoundTrip) {
    const fs::path protein =
        fs::path(VOLFUSE_SOURCE_DIR) / "bench" / "scenes" / "table1-protein.json";
    VOLFUSE_REQUIRE_DATA(volfuse::testing::data_path("pymol/tut/1hpv.pdb"));
    const Scene loaded = volfuse::load_scene(protein);
    expect_same(loaded, save_and_load(loaded, scratch("protein") / "protein.json"));
}
