// Shared set-up of the cell renderers (see cell_programs.hpp).
#include "render/common/cell_programs.hpp"

#include <cstdio>
#include <glm/gtc/type_ptr.hpp>

#include <volfuse/error.hpp>

#include "render/common/bindings.hpp"

namespace volfuse::render {

namespace {

// "name[i]" in a fixed buffer (string concatenation here trips GCC 12's -Wrestrict).
struct indexed {
    indexed(const char* name, int i) { std::snprintf(text, sizeof(text), "%s[%d]", name, i); }
    operator const char*() const { return text; }
    char text[64];
};

const Scene& checked(const Scene& scene) {
    if (scene.volumes.empty() && scene.meshes.empty())
        throw InputError(scene.source, "the scene has no volumes and no meshes");
    return scene;
}

} // namespace

CellScene::CellScene(const Scene& scene, std::shared_ptr<SceneResources> shared, const char* who)
    : scene_(&checked(scene)), resources_(take_resources(scene, std::move(shared), who)),
      cells_(&resources_->cells()) {
    if (!scene.volumes.empty()) {
        tf_ = upload_transfer_functions(scene.volumes);
        tf_step_ = upload_step_transfer_functions(scene);
    }
}

std::vector<std::string> CellScene::cell_defines(const fusion::Cell& cell,
                                                 const std::vector<std::string>& extra) const {
    const Scene& scene = this->scene();
    std::vector<std::string> d = volumes().defines();
    d.push_back("NUM_MESHES " + std::to_string(scene.meshes.size()));
    d.push_back("CELL_VOLUMES " + std::to_string(cell.volumes.size()));
    if (scene.render.shaders == ShaderScheme::PerCombination && !cell.volumes.empty()) {
        std::string slots;
        for (std::size_t s = 0; s < cell.volumes.size(); ++s)
            slots += (s ? ", " : "") + std::to_string(cell.volumes[s]);
        d.push_back("CELL_VOLUME_LIST " + slots);
    }
    d.insert(d.end(), extra.begin(), extra.end());
    return d;
}

void CellScene::bind_textures() const {
    if (scene().volumes.empty())
        return;
    glBindTextureUnit(VF_UNIT_TF, tf_.id());
    glBindTextureUnit(VF_UNIT_TF_STEP, tf_step_.id());
    volumes().bind();
}

bool CellScene::prepare_program(GLuint program) {
    if (!prepared_.insert(program).second)
        return false;
    const Scene& scene = this->scene();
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

void CellScene::set_cell_uniforms(GLuint program, const fusion::Cell& cell) const {
    if (scene().render.shaders == ShaderScheme::PerCombination)
        return; // the variant's slots are constants
    glProgramUniform1iv(program, glGetUniformLocation(program, "u_cell_volume"),
                        GLsizei(cell.volumes.size()), cell.volumes.data());
}

} // namespace volfuse::render
