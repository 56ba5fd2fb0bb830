// Shared set-up of the cell renderers (see cell_programs.hpp).
#include "render/common/cell_programs.hpp"

#include <cstdio>
#include <glm/gtc/type_ptr.hpp>

#include <volfuse/error.hpp>

namespace volfuse::render {

namespace {

// "name[i]" in a fixed buffer (string concatenation here trips GCC 12's -Wrestrict).
struct indexed {
    indexed(const char* name, int i) { std::snprintf(text, sizeof(text), "%s[%d]", name, i); }
    operator const char*() const { return text; }
    char text[64];
};

fusion::BspOptions bsp_options(const Scene& scene) {
    fusion::BspOptions o;
    o.scheme = scene.render.bsp == BspScheme::Fast ? fusion::PlaneScheme::fast
                                                   : fusion::PlaneScheme::minimum_complexity;
    return o;
}

const Scene& checked(const Scene& scene) {
    if (scene.volumes.empty() && scene.meshes.empty())
        throw InputError(scene.source, "the scene has no volumes and no meshes");
    if (int(scene.volumes.size()) > kMaxCellVolumes)
        throw InputError(scene.source,
                         "the cell renderers take at most " + std::to_string(kMaxCellVolumes) +
                             " volumes, the scene has " + std::to_string(scene.volumes.size()));
    return scene;
}

} // namespace

CellScene::CellScene(const Scene& scene)
    : scene_(&checked(scene)), cells_(fusion::build_scene_cells(scene, bsp_options(scene))) {
    for (const SceneVolume& sv : scene.volumes)
        volumes_.push_back(upload_volume(*sv.volume));
    if (!scene.volumes.empty()) {
        tf_ = upload_transfer_functions(scene.volumes);
        tf_step_ = upload_step_transfer_functions(scene.volumes, scene.render.step);
    }
}

std::vector<std::string> CellScene::cell_defines(const fusion::Cell& cell,
                                                 const std::vector<std::string>& extra) const {
    const Scene& scene = *scene_;
    std::vector<std::string> d = {"NUM_MESHES " + std::to_string(scene.meshes.size()),
                                  "TF_SIZE " + std::to_string(TransferFunction::kTableSize),
                                  "CELL_VOLUMES " + std::to_string(cell.volumes.size())};
    if (scene.render.shaders == ShaderScheme::PerCombination && !cell.volumes.empty()) {
        std::string layers;
        unsigned shaded = 0;
        for (std::size_t s = 0; s < cell.volumes.size(); ++s) {
            layers += (s ? ", " : "") + std::to_string(cell.volumes[s]) + ".0";
            if (scene.volumes[std::size_t(cell.volumes[s])].shading.enabled)
                shaded |= 1u << s;
        }
        d.push_back("CELL_TF_LAYERS " + layers);
        d.push_back("CELL_SHADED_MASK " + std::to_string(shaded));
    }
    d.insert(d.end(), extra.begin(), extra.end());
    return d;
}

void CellScene::bind_textures() const {
    if (volumes_.empty())
        return;
    glBindTextureUnit(0, tf_.id());
    glBindTextureUnit(1, tf_step_.id());
}

bool CellScene::prepare_program(GLuint program) {
    if (!prepared_.insert(program).second)
        return false;
    const Scene& scene = *scene_;
    auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
    for (std::size_t n = 0; n < scene.meshes.size(); ++n) {
        const int j = int(n);
        const SceneMesh& m = scene.meshes[n];
        glProgramUniform4f(program, loc(indexed("u_mesh_material", j)), float(m.color.r),
                           float(m.color.g), float(m.color.b), float(m.opacity));
        glProgramUniform4f(program, loc(indexed("u_mesh_shading", j)), float(m.shading.ambient),
                           float(m.shading.diffuse), float(m.shading.specular),
                           float(m.shading.shininess));
        glProgramUniform1i(program, loc(indexed("u_mesh_shaded", j)), m.shading.enabled ? 1 : 0);
    }
    return true;
}

void CellScene::set_cell_uniforms(GLuint program, const fusion::Cell& cell, bool first_use) const {
    const Scene& scene = *scene_;
    for (std::size_t s = 0; s < cell.volumes.size(); ++s)
        glBindTextureUnit(GLuint(kFirstCellVolumeUnit + int(s)),
                          volumes_[std::size_t(cell.volumes[s])].texture.id());
    if (scene.render.shaders == ShaderScheme::PerCombination && !first_use)
        return; // this variant serves this set only: its slots are set already
    auto loc = [&](const char* name) { return glGetUniformLocation(program, name); };
    GLint shaded = 0;
    for (std::size_t n = 0; n < cell.volumes.size(); ++n) {
        const int s = int(n);
        const int v = cell.volumes[n];
        const SceneVolume& sv = scene.volumes[std::size_t(v)];
        const GpuVolume& gv = volumes_[std::size_t(v)];
        if (sv.shading.enabled)
            shaded |= GLint(1) << s;
        set_volume_uniforms(program, s, sv, gv, -1); // units are fixed by binding
        glProgramUniform1f(program, loc(indexed("u_tf_layer", s)), float(v)); // per-count only
    }
    if (scene.render.shaders == ShaderScheme::PerCount)
        glProgramUniform1i(program, loc("u_cell_shaded_mask"), shaded);
}

} // namespace volfuse::render
