// Pre-integration tables as a texture (see preintegration_texture.hpp).
#include "render/common/preintegration_texture.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include "render/common/bindings.hpp"
#include "transfer/preintegration.hpp"

namespace volfuse::render {

PreintegrationTexture make_preintegration_texture(const SceneVolume& sv,
                                                  const std::vector<double>& lengths) {
    const auto start = std::chrono::steady_clock::now();
    PreintegrationTexture t;
    t.layers = int(lengths.size());
    const std::vector<PreintegrationTable> tables =
        build_preintegration_tables(sv.tf, lengths, kPreintegrationSize);
    const int n = kPreintegrationSize;
    std::vector<float> texels;
    texels.reserve(std::size_t(n) * std::size_t(n) * 4 * tables.size());
    for (const PreintegrationTable& table : tables)
        for (const glm::dvec4& rgba : table.rgba)
            for (int c = 0; c < 4; ++c)
                texels.push_back(float(rgba[c]));
    t.texture = gl::create_texture(GL_TEXTURE_3D);
    glTextureStorage3D(t.texture.id(), 1, GL_RGBA32F, n, n, t.layers);
    glTextureSubImage3D(t.texture.id(), 0, 0, 0, 0, n, n, t.layers, GL_RGBA, GL_FLOAT,
                        texels.data());
    glTextureParameteri(t.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    t.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return t;
}

std::vector<std::string> preintegration_defines(const PreintegrationTexture& tables, bool uses) {
    return {std::string("PREINTEGRATED ") + (uses && tables.texture ? "1" : "0"),
            "PREINT_SIZE " + std::to_string(kPreintegrationSize),
            "PREINT_LAYERS " + std::to_string(std::max(tables.layers, 1))};
}

void bind_preintegration(const PreintegrationTexture& tables) {
    if (tables.texture)
        glBindTextureUnit(VF_UNIT_PREINT, tables.texture.id());
}

} // namespace volfuse::render
