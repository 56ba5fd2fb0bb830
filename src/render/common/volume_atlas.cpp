// Bricking and uploading a scene's volumes (see volume_atlas.hpp).
#include "render/common/volume_atlas.hpp"

#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <volfuse/error.hpp>

#include "gl/context.hpp"
#include "render/common/bindings.hpp"
#include "sampling/atlas_packing.hpp"

namespace volfuse::render {
namespace {

enum class TexelFormat { R8, R16, R32F };
constexpr int kFormats = 3;
static_assert(kFormats == VF_MAX_ATLASES, "one atlas per texel format");

// VolumeParams of common/volumes.glsl, std140.
struct VolumeParams {
    float coord_from_world[16];
    float normal_from_index[12]; // mat3: three columns of vec4
    float coord_lo[4];
    float coord_hi[4];
    float texel[4];
    float value_map[4];     // xy: s = clamp(texel * x + y, 0, 1)
    float shading[4];       // ambient, diffuse, specular, shininess
    std::int32_t bricks[4]; // xyz: the brick grid; w: the first page-table entry
    float brick_scale[4];   // xyz: 1 / core voxels per brick
    float atlas_scale[4];   // xyz: 1 / the atlas' texels per axis
};
static_assert(sizeof(VolumeParams) == 240, "VolumeParams must match common/volumes.glsl");

bool all_integers(const Volume& v) {
    for (float x : v.values)
        if (x != std::floor(x))
            return false;
    return true;
}

TexelFormat texel_format(const Volume& v) {
    const bool integers = all_integers(v);
    if (v.source_type == VoxelType::U8 && v.min_value >= 0.0f && v.max_value <= 255.0f &&
        integers && !gl::GlContext::instance().llvmpipe())
        return TexelFormat::R8;
    if (double(v.max_value) - double(v.min_value) <= 65535.0 && integers)
        return TexelFormat::R16;
    return TexelFormat::R32F;
}

GLenum internal_format(TexelFormat f) {
    return f == TexelFormat::R8 ? GL_R8 : f == TexelFormat::R16 ? GL_R16 : GL_R32F;
}
int texel_bytes(TexelFormat f) {
    return f == TexelFormat::R8 ? 1 : f == TexelFormat::R16 ? 2 : 4;
}

// Uploads brick b of `v` at `origin` of `atlas`, converted to its format.
void upload_brick(const Volume& v, const VolumeBricks& vb, TexelFormat format, const glm::ivec3& b,
                  const glm::ivec3& origin, GLuint atlas) {
    const glm::ivec3 size = vb.layout.stored();
    const std::size_t count = std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z);
    auto upload = [&](GLenum type, const void* data) {
        glTextureSubImage3D(atlas, 0, origin.x, origin.y, origin.z, size.x, size.y, size.z, GL_RED,
                            type, data);
    };
    if (format == TexelFormat::R32F) {
        std::vector<float> texels(count);
        sampling::for_each_brick_texel(v, vb.layout, b,
                                       [&](std::size_t i, float x) { texels[i] = x; });
        upload(GL_FLOAT, texels.data());
    } else if (format == TexelFormat::R16) {
        std::vector<std::uint16_t> texels(count);
        const double offset = vb.value_offset;
        sampling::for_each_brick_texel(v, vb.layout, b, [&](std::size_t i, float x) {
            texels[i] = std::uint16_t(double(x) - offset);
        });
        upload(GL_UNSIGNED_SHORT, texels.data());
    } else {
        std::vector<std::uint8_t> texels(count);
        sampling::for_each_brick_texel(
            v, vb.layout, b, [&](std::size_t i, float x) { texels[i] = std::uint8_t(x); });
        upload(GL_UNSIGNED_BYTE, texels.data());
    }
}

void copy_matrix(const glm::mat4& m, float* out) {
    const float* p = glm::value_ptr(m);
    std::copy(p, p + 16, out);
}

std::string list(const std::vector<std::string>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i)
        s += (i ? ", " : "") + items[i];
    return s;
}

} // namespace

VolumeAtlas::VolumeAtlas(const Scene& scene, const char* who) {
    const std::size_t n = scene.volumes.size();
    if (n > std::size_t(kMaxVolumes))
        throw InputError(scene.source, "volumes: the " + std::string(who) +
                                           " renderer takes at most " +
                                           std::to_string(kMaxVolumes) +
                                           " volumes, the scene has " + std::to_string(n) +
                                           "; merge volumes on one grid or "
                                           "render the scene in parts");
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);

    // Layouts, formats, and the boxes each format's atlas must hold.
    std::vector<TexelFormat> formats(n);
    std::array<std::vector<glm::ivec3>, kFormats> boxes;
    std::array<std::vector<std::pair<std::size_t, std::int64_t>>, kFormats> owners;
    volumes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Volume& v = *scene.volumes[i].volume;
        VolumeBricks& vb = volumes_[i];
        vb.layout = sampling::make_brick_layout(v.dims, scene.render.brick_size, max_size);
        formats[i] = texel_format(v);
        if (formats[i] == TexelFormat::R8) {
            vb.value_scale = 255.0;
        } else if (formats[i] == TexelFormat::R16) {
            vb.value_offset = v.min_value;
            vb.value_scale = 65535.0;
        }
        vb.first_entry = bricks_;
        bricks_ += vb.layout.brick_count();
        for (std::int64_t b = 0; b < vb.layout.brick_count(); ++b) {
            boxes[int(formats[i])].push_back(vb.layout.stored());
            owners[int(formats[i])].emplace_back(i, b);
        }
    }

    // One atlas per format present; the page table in scene order.
    std::vector<glm::vec4> entries(static_cast<std::size_t>(bricks_));
    std::array<glm::vec3, kFormats> atlas_scale{};
    std::array<int, kFormats> atlas_index{-1, -1, -1};
    for (int f = 0; f < kFormats; ++f) {
        if (boxes[f].empty())
            continue;
        const auto placement = sampling::pack_boxes(boxes[f], max_size);
        if (!placement)
            throw InputError(scene.source, "volumes: the " + std::string(who) +
                                               " renderer cannot fit the scene's volumes in one "
                                               "3D texture of at most " +
                                               std::to_string(max_size) +
                                               " texels per axis; downsample the volumes "
                                               "(\"downsample\": 2)");
        const TexelFormat format = TexelFormat(f);
        atlas_index[f] = int(atlases_.size());
        gl::Texture tex = gl::create_texture(GL_TEXTURE_3D);
        const glm::ivec3 e = placement->extent;
        glTextureStorage3D(tex.id(), 1, internal_format(format), e.x, e.y, e.z);
        glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            glTextureParameteri(tex.id(), wrap, GL_CLAMP_TO_EDGE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        bytes_ += std::int64_t(e.x) * e.y * e.z * texel_bytes(format);
        atlas_scale[f] = glm::vec3(1.0f) / glm::vec3(e);
        for (std::size_t k = 0; k < boxes[f].size(); ++k) {
            const auto [i, b] = owners[f][k];
            const VolumeBricks& vb = volumes_[i];
            const glm::ivec3 pos = vb.layout.position(b);
            const glm::ivec3 origin = placement->origins[k];
            upload_brick(*scene.volumes[i].volume, vb, format, pos, origin, tex.id());
            // Index position q of a voxel in this brick lies at texel q + entry.xyz.
            entries[std::size_t(vb.first_entry + b)] =
                glm::vec4(glm::vec3(origin - vb.layout.first_voxel(pos)) + 0.5f, 0.0f);
        }
        atlases_.push_back(std::move(tex));
    }

    // The parameter block.
    std::vector<VolumeParams> params(n);
    std::vector<std::string> atlas_of, bricked, shaded;
    for (std::size_t i = 0; i < n; ++i) {
        const SceneVolume& sv = scene.volumes[i];
        VolumeBricks& vb = volumes_[i];
        const int f = int(formats[i]);
        vb.atlas = atlas_index[f];
        VolumeParams& p = params[i];
        const glm::dmat4 index_from_world = glm::inverse(sv.world_from_index());
        const glm::vec3 scale = atlas_scale[f];
        if (vb.layout.whole()) {
            // Voxel q of the one brick at texel q + entry.xyz, in texture coordinates.
            const glm::dvec3 entry(entries[std::size_t(vb.first_entry)]);
            const glm::dmat4 atlas_from_index = glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
                                                glm::translate(glm::dmat4(1.0), entry);
            copy_matrix(glm::mat4(atlas_from_index * index_from_world), p.coord_from_world);
            const glm::vec3 lo = glm::vec3(entry) * scale;
            const glm::vec3 hi = (glm::vec3(entry) + glm::vec3(vb.layout.dims - 1)) * scale;
            std::copy(&lo.x, &lo.x + 3, p.coord_lo);
            std::copy(&hi.x, &hi.x + 3, p.coord_hi);
            std::copy(&scale.x, &scale.x + 3, p.texel);
        } else {
            copy_matrix(glm::mat4(index_from_world), p.coord_from_world);
            const glm::vec3 hi(vb.layout.dims - 1);
            std::copy(&hi.x, &hi.x + 3, p.coord_hi);
            p.texel[0] = p.texel[1] = p.texel[2] = 1.0f;
        }
        // g_index = (s(+1 voxel) - s(-1 voxel)) / 2 per index axis; the world gradient is
        // the inverse transpose of world_from_index's linear part applied to it.
        const glm::mat3 normal(glm::transpose(glm::inverse(glm::dmat3(sv.world_from_index()))));
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                p.normal_from_index[4 * c + r] = normal[c][r];
        const double width = sv.window_hi - sv.window_lo;
        p.value_map[0] = float(vb.value_scale / width);
        p.value_map[1] = float((vb.value_offset - sv.window_lo) / width);
        p.shading[0] = float(sv.shading.ambient);
        p.shading[1] = float(sv.shading.diffuse);
        p.shading[2] = float(sv.shading.specular);
        p.shading[3] = float(sv.shading.shininess);
        p.bricks[0] = vb.layout.grid.x;
        p.bricks[1] = vb.layout.grid.y;
        p.bricks[2] = vb.layout.grid.z;
        p.bricks[3] = int(vb.first_entry);
        for (int a = 0; a < 3; ++a) {
            p.brick_scale[a] = 1.0f / float(vb.layout.core[a]);
            p.atlas_scale[a] = scale[a];
        }
        atlas_of.push_back(std::to_string(vb.atlas));
        bricked.push_back(vb.layout.whole() ? "false" : "true");
        shaded.push_back(sv.shading.enabled ? "true" : "false");
    }
    if (n > 0) {
        params_ = gl::create_buffer();
        glNamedBufferStorage(params_.id(), GLsizeiptr(params.size() * sizeof(VolumeParams)),
                             params.data(), 0);
        page_table_ = gl::create_buffer();
        glNamedBufferStorage(page_table_.id(), GLsizeiptr(entries.size() * sizeof(glm::vec4)),
                             entries.data(), 0);
    }
    defines_ = {"NUM_VOLUMES " + std::to_string(n),
                "ATLAS_COUNT " + std::to_string(atlases_.size()),
                "VOLUME_ATLAS " + list(atlas_of),
                "VOLUME_BRICKED " + list(bricked),
                "VOLUME_SHADED " + list(shaded),
                "TF_SIZE " + std::to_string(TransferFunction::kTableSize),
                "TERMINATION_ALPHA " + std::to_string(kEarlyTerminationAlpha),
                std::string("EARLY_TERMINATION ") + (scene.render.early_termination ? "1" : "0")};
}

void VolumeAtlas::bind() const {
    for (std::size_t a = 0; a < atlases_.size(); ++a)
        glBindTextureUnit(GLuint(VF_UNIT_ATLAS + int(a)), atlases_[a].id());
    if (params_) {
        glBindBufferBase(GL_UNIFORM_BUFFER, VF_UBO_VOLUMES, params_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_BRICKS, page_table_.id());
    }
}

} // namespace volfuse::render
