// Bricking and uploading a scene's volumes (see volume_atlas.hpp).
#include "render/common/volume_atlas.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <volfuse/error.hpp>
#include <volfuse/progress.hpp>

#include "gl/context.hpp"
#include "gl/errors.hpp"
#include "render/common/bindings.hpp"
#include "sampling/atlas_packing.hpp"
#include "sampling/residency.hpp"

namespace volfuse::render {
namespace {

enum class TexelFormat { R8, R16, R32F };
constexpr int kFormats = 3;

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
};
static_assert(sizeof(VolumeParams) == 224, "VolumeParams must match common/volumes.glsl");

// True when every value is an integer: values of an integer type, or floats that happen
// to be (converted files, procedural volumes).
bool all_integers(const Volume& v) {
    return v.values.visit([](auto voxels) {
        if constexpr (std::is_integral_v<typename decltype(voxels)::value_type>)
            return true;
        else
            return std::all_of(voxels.begin(), voxels.end(),
                               [](auto x) { return x == std::floor(x); });
    });
}

// How a volume is stored: its texel format, raw value = offset + texel * scale (texel in
// [0, 1] for the normalised formats), its brick layout and whether it gets gradient bricks.
struct Storage {
    TexelFormat format = TexelFormat::R32F;
    double offset = 0.0, scale = 1.0;
    sampling::BrickLayout layout;
    bool gradient = false;
};

// R8 for uint8 data (not on llvmpipe), R16 for integer data spanning at most 65535 steps
// (exact; the levels of integer data are integers too, downsample()), else R32F.
Storage storage_of(const SceneVolume& sv, const RenderSettings& settings, int max_size,
                   bool leveled);

int texel_bytes(TexelFormat f);

GLenum internal_format(TexelFormat f) {
    return f == TexelFormat::R8 ? GL_R8 : f == TexelFormat::R16 ? GL_R16 : GL_R32F;
}
int texel_bytes(TexelFormat f) {
    return f == TexelFormat::R8 ? 1 : f == TexelFormat::R16 ? 2 : 4;
}
const char* format_name(TexelFormat f) {
    return f == TexelFormat::R8 ? "R8" : f == TexelFormat::R16 ? "R16" : "R32F";
}

// Uploads brick b of `v` (cut by `layout`) at `origin` of `atlas`, converted to its format
// (raw value = offset + texel * scale).
void upload_brick(const Volume& v, const sampling::BrickLayout& layout, const VolumeBricks& vb,
                  TexelFormat format, const glm::ivec3& b, const glm::ivec3& origin, GLuint atlas) {
    const glm::ivec3 size = layout.stored();
    const std::size_t count = std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z);
    auto upload = [&](GLenum type, const void* data) {
        glTextureSubImage3D(atlas, 0, origin.x, origin.y, origin.z, size.x, size.y, size.z, GL_RED,
                            type, data);
    };
    if (format == TexelFormat::R32F) {
        std::vector<float> texels(count);
        sampling::for_each_brick_texel(v, layout, b,
                                       [&](std::size_t i, float x) { texels[i] = x; });
        upload(GL_FLOAT, texels.data());
    } else if (format == TexelFormat::R16) {
        std::vector<std::uint16_t> texels(count);
        const double offset = vb.value_offset, steps = 65535.0 / vb.value_scale;
        sampling::for_each_brick_texel(v, layout, b, [&](std::size_t i, float x) {
            texels[i] = std::uint16_t(std::lround((double(x) - offset) * steps));
        });
        upload(GL_UNSIGNED_SHORT, texels.data());
    } else {
        std::vector<std::uint8_t> texels(count);
        sampling::for_each_brick_texel(
            v, layout, b, [&](std::size_t i, float x) { texels[i] = std::uint8_t(x); });
        upload(GL_UNSIGNED_BYTE, texels.data());
    }
}

// Uploads brick b's gradient texels (of `v`, sv's volume or one of its levels, cut by
// `layout`) at `origin` of the gradient atlas: per voxel the central
// differences of s one voxel apart along each index axis (neighbours clamped to the
// volume), (s(+1) - s(-1)) / 2 in [-0.5, 0.5], stored doubled as RGBA16 snorm (a = 0).
void upload_gradient_brick(const SceneVolume& sv, const Volume& v,
                           const sampling::BrickLayout& layout, const glm::ivec3& b,
                           const glm::ivec3& origin, GLuint atlas) {
    const glm::ivec3 size = layout.stored();
    const glm::ivec3 last = v.dims - 1;
    std::vector<std::int16_t> texels(4 * std::size_t(size.x) * std::size_t(size.y) *
                                     std::size_t(size.z));
    auto snorm = [](double g) {
        return std::int16_t(std::lround(std::clamp(2.0 * g, -1.0, 1.0) * 32767.0));
    };
    const std::size_t nx = std::size_t(v.dims.x), nxy = nx * std::size_t(v.dims.y);
    v.values.visit([&](auto voxels) {
        auto s = [&](int i, int j, int k) {
            return sv.normalize(
                double(voxels[std::size_t(k) * nxy + std::size_t(j) * nx + std::size_t(i)]));
        };
        sampling::for_each_brick_voxel(layout, b, [&](std::size_t t, int i, int j, int k) {
            const double gx = s(std::min(i + 1, last.x), j, k) - s(std::max(i - 1, 0), j, k);
            const double gy = s(i, std::min(j + 1, last.y), k) - s(i, std::max(j - 1, 0), k);
            const double gz = s(i, j, std::min(k + 1, last.z)) - s(i, j, std::max(k - 1, 0));
            texels[4 * t] = snorm(0.5 * gx);
            texels[4 * t + 1] = snorm(0.5 * gy);
            texels[4 * t + 2] = snorm(0.5 * gz);
            texels[4 * t + 3] = 0;
        });
    });
    glTextureSubImage3D(atlas, 0, origin.x, origin.y, origin.z, size.x, size.y, size.z, GL_RGBA,
                        GL_SHORT, texels.data());
}

// A 3D texture of `extent` texels of `format` (`texel` bytes each, `label` as "R16"); `what`
// names it in the message of a GPU out of memory, which names the scene's render.gpu_memory.
gl::Texture create_atlas(GLenum format, const char* label, const glm::ivec3& extent,
                         std::int64_t texel, const std::string& what, const Scene& scene) {
    gl::Texture tex = gl::create_texture(GL_TEXTURE_3D);
    glTextureStorage3D(tex.id(), 1, format, extent.x, extent.y, extent.z);
    gl::check_allocation({scene.source, "render.gpu_memory",
                          what + " (" + label + ", " + std::to_string(extent.x) + "x" +
                              std::to_string(extent.y) + "x" + std::to_string(extent.z) + ")",
                          std::uint64_t(extent.x) * std::uint64_t(extent.y) *
                              std::uint64_t(extent.z) * std::uint64_t(texel),
                          "lower render.gpu_memory (now " +
                              std::to_string(gpu_memory_budget(scene.render) >> 20) +
                              " MiB): the volumes are then drawn from coarser levels"});
    glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(tex.id(), wrap, GL_CLAMP_TO_EDGE);
    return tex;
}

// Bytes a texel of a gradient atlas takes (RGBA16 snorm).
constexpr std::int64_t kGradientBytes = 8;

// The most bytes one atlas texture takes. GL has no query for it: llvmpipe (Mesa 22.3)
// refused a 3D texture of 2.12e9 bytes with GL_OUT_OF_MEMORY and took one of 2.04e9; GPUs
// take more, and this keeps one rule everywhere. VOLFUSE_MAX_ATLAS_BYTES (a developer
// switch, as VOLFUSE_SHADER_DIR) lowers it so that tests split small scenes into atlases.
constexpr std::int64_t kDefaultMaxAtlasBytes = (std::int64_t(1) << 31) - (std::int64_t(1) << 27);

std::int64_t max_atlas_bytes() { // read at each use: tests set it between renders
    const char* text = std::getenv("VOLFUSE_MAX_ATLAS_BYTES");
    const long long asked = text ? std::atoll(text) : 0;
    return asked > 0 ? std::min<std::int64_t>(asked, kDefaultMaxAtlasBytes) : kDefaultMaxAtlasBytes;
}

// A brick to upload: level `level` of a volume's pyramid (0: the volume), brick `brick` of
// that level's layout.
struct Upload {
    int level = 0;
    std::int64_t brick = 0;
    glm::ivec3 stored{0};
};

// An atlas being planned: its texel format, whether a gradient atlas goes beside it, the
// bricks it holds (volume, its upload) and where they go.
struct AtlasPlan {
    TexelFormat format;
    bool gradients = false;
    std::vector<std::pair<std::size_t, std::size_t>> bricks;
    sampling::AtlasPlacement placement;
};

// Bytes per texel of the plan's largest texture.
std::int64_t plan_texel_bytes(const AtlasPlan& plan) {
    return std::max<std::int64_t>(texel_bytes(plan.format), plan.gradients ? kGradientBytes : 0);
}

// Packs the plan's bricks; false when they do not fit one texture of `max_size` texels per
// axis and max_atlas_bytes() per texture.
bool place(AtlasPlan& plan, const std::vector<std::vector<Upload>>& uploads, int max_size) {
    std::vector<glm::ivec3> boxes;
    boxes.reserve(plan.bricks.size());
    for (const auto& [i, k] : plan.bricks)
        boxes.push_back(uploads[i][k].stored);
    auto placed = sampling::pack_boxes(boxes, max_size);
    if (!placed)
        return false;
    const glm::ivec3 e = placed->extent;
    if (std::int64_t(e.x) * e.y * e.z * plan_texel_bytes(plan) > max_atlas_bytes())
        return false;
    plan.placement = std::move(*placed);
    return true;
}

// The plan with uploads [first, first + count) of volume i added.
AtlasPlan with_bricks(AtlasPlan plan, std::size_t i, std::size_t first, std::size_t count,
                      bool gradient) {
    for (std::size_t k = first; k < first + count; ++k)
        plan.bricks.emplace_back(i, k);
    plan.gradients = plan.gradients || gradient;
    return plan;
}

// With `leveled` (the volume drawn from its pyramid, ResidentScene) the format holds every
// level: integers only for an integer type, whose levels are integers too; and the volume
// is always cut into bricks (of kDefaultBrickSize unless the scene names a size).
Storage storage_of(const SceneVolume& sv, const RenderSettings& settings, int max_size,
                   bool leveled) {
    const Volume& v = *sv.volume;
    Storage st;
    const bool integers = leveled ? integer_voxel_type(v.values.type()) : all_integers(v);
    const double range = double(v.max_value) - double(v.min_value);
    if (v.values.type() == VoxelType::U8 && !gl::GlContext::instance().llvmpipe()) {
        st.format = TexelFormat::R8;
        st.scale = 255.0;
    } else if (integers && range <= 65535.0) {
        st.format = TexelFormat::R16;
        st.offset = v.min_value;
        st.scale = 65535.0;
    }
    st.gradient = sv.shading.enabled && settings.gradients == GradientMode::Precomputed;
    if (leveled) {
        st.layout = sampling::make_brick_layout(
            v.dims, settings.brick_size ? settings.brick_size : sampling::kDefaultBrickSize,
            max_size);
        return st;
    }
    st.layout = sampling::make_brick_layout(v.dims, settings.brick_size, max_size);
    const glm::ivec3 stored = st.layout.stored();
    const std::int64_t whole_bytes =
        std::int64_t(stored.x) * stored.y * stored.z *
        std::max<std::int64_t>(texel_bytes(st.format), st.gradient ? kGradientBytes : 0);
    if (settings.brick_size == 0 && st.layout.whole() && whole_bytes > max_atlas_bytes())
        st.layout = sampling::make_brick_layout(v.dims, sampling::kDefaultBrickSize, max_size);
    return st;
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

VolumeAtlas::VolumeAtlas(const Scene& scene, const ResidentScene& resident, const char* who) {
    const std::size_t n = scene.volumes.size();
    const std::string renderer = "the " + std::string(who) + " renderer";
    if (n > std::size_t(kMaxVolumes))
        throw InputError(scene.source, "volumes: " + renderer + " takes at most " +
                                           std::to_string(kMaxVolumes) +
                                           " volumes, the scene has " + std::to_string(n) +
                                           "; merge volumes on one grid or "
                                           "render the scene in parts");
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);

    // Layouts and formats; which volumes get gradient bricks; the bricks to upload: every
    // brick of a volume drawn as it is, the resident bricks of every level of a planned one.
    std::vector<TexelFormat> formats(n);
    std::vector<bool> gradient(n);
    std::vector<std::vector<Upload>> uploads(n);
    std::int64_t entry_count = 0;
    volumes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const VolumeLevels* levels = resident.levels_of(i);
        const Storage st = storage_of(scene.volumes[i], scene.render, max_size, levels);
        VolumeBricks& vb = volumes_[i];
        formats[i] = st.format;
        gradient[i] = st.gradient;
        vb.layout = st.layout;
        vb.paged = levels || !st.layout.whole();
        vb.value_offset = st.offset;
        vb.value_scale = st.scale;
        vb.first_entry = entry_count;
        entry_count += vb.layout.brick_count();
        if (levels) {
            // A volume with slots packs every brick in a slot of level 0's size, and its
            // spare slots (level -1) with them.
            const bool slotted = levels->slot_bytes > 0;
            for (std::size_t l = 0; l < levels->resident.size(); ++l)
                for (std::int64_t b : levels->resident[l])
                    uploads[i].push_back(
                        {int(l), b,
                         slotted ? vb.layout.stored() : levels->level_layouts[l].stored()});
            while (slotted && std::int64_t(uploads[i].size()) < levels->slots)
                uploads[i].push_back({-1, -1, vb.layout.stored()});
        } else {
            for (std::int64_t b = 0; b < vb.layout.brick_count(); ++b)
                uploads[i].push_back({0, b, vb.layout.stored()});
        }
        for (const Upload& u : uploads[i])
            bricks_ += u.level >= 0;
    }

    // Bricks of one format share an atlas while its texture stays within max_atlas_bytes() (a
    // shaded volume's gradient bricks with them, 8 bytes a texel), in scene order; a bricked
    // volume's bricks may go on in the next atlas. A whole volume that alone would pass the
    // limit with its gradients samples central differences instead.
    std::vector<AtlasPlan> plans;
    for (int f = 0; f < kFormats; ++f) {
        AtlasPlan open{TexelFormat(f), false, {}, {}};
        for (std::size_t i = 0; i < n; ++i) {
            if (int(formats[i]) != f)
                continue;
            const std::size_t count = uploads[i].size();
            for (std::size_t next = 0; next < count;) {
                // The most of the volume's remaining bricks the open atlas takes.
                auto fits = [&](std::size_t m) {
                    AtlasPlan grown = with_bricks(open, i, next, m, gradient[i]);
                    return place(grown, uploads, max_size);
                };
                std::size_t lo = 0, hi = count - next; // fits(lo); the answer is in [lo, hi]
                if (!fits(hi))
                    while (hi - lo > 1) {
                        const std::size_t mid = (lo + hi) / 2;
                        (fits(mid) ? lo : hi) = mid;
                    }
                else
                    lo = hi;
                if (lo > 0) {
                    open = with_bricks(std::move(open), i, next, lo, gradient[i]);
                    place(open, uploads, max_size);
                    next += lo;
                    continue;
                }
                if (open.bricks.empty()) { // one brick alone does not fit
                    gradient[i] = false;
                    AtlasPlan alone = with_bricks(open, i, next, 1, false);
                    if (!place(alone, uploads, max_size)) {
                        const SceneVolume& sv = scene.volumes[i];
                        const glm::ivec3 d = sv.volume->dims;
                        throw InputError(scene.source,
                                         "volumes: \"" + sv.name + "\" (" + std::to_string(d.x) +
                                             "x" + std::to_string(d.y) + "x" + std::to_string(d.z) +
                                             ") needs more than " +
                                             std::to_string(max_atlas_bytes() >> 20) +
                                             " MiB in one brick for " + renderer +
                                             "; set render.brick_size, or 0 (auto)");
                    }
                    continue;
                }
                plans.push_back(std::move(open));
                open = AtlasPlan{TexelFormat(f), false, {}, {}};
            }
        }
        if (!open.bricks.empty())
            plans.push_back(std::move(open));
    }
    if (plans.empty() && n > 0) // every brick empty: one texel keeps the samplers defined
        plans.push_back(AtlasPlan{TexelFormat::R32F, false, {}, {glm::ivec3(1), {}}});
    if (plans.size() > std::size_t(VF_MAX_ATLASES))
        throw InputError(scene.source,
                         "volumes: " + renderer + " needs " + std::to_string(plans.size()) +
                             " atlases of up to " + std::to_string(max_atlas_bytes() >> 20) +
                             " MiB for the scene's volumes, at most " +
                             std::to_string(VF_MAX_ATLASES) + " are bound; downsample the volumes");

    // The atlases and their bricks; a bar on stderr (a terminal) for more than 2^26 voxels,
    // about a second of work. slots_[i][k]: where upload k of volume i went.
    for (TexelFormat f : formats)
        formats_.push_back(int(f));
    gradient_ = gradient;
    slots_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        slots_[i].resize(uploads[i].size());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::int64_t texels_to_upload = 0, uploaded = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (const Upload& u : uploads[i])
            texels_to_upload += std::int64_t(u.stored.x) * u.stored.y * u.stored.z;
    const Progress progress = texels_to_upload > (std::int64_t(1) << 26)
                                  ? terminal_progress(std::string(who) + ": bricks")
                                  : Progress();
    for (const AtlasPlan& plan : plans) {
        const glm::ivec3 e = plan.placement.extent;
        const std::int64_t texels = std::int64_t(e.x) * e.y * e.z;
        const float atlas = float(atlases_.size());
        const std::string name = renderer + "'s volume atlas " + std::to_string(atlases_.size());
        gl::Texture tex = create_atlas(internal_format(plan.format), format_name(plan.format), e,
                                       texel_bytes(plan.format), name, scene);
        bytes_ += texels * texel_bytes(plan.format);
        gl::Texture gradients;
        if (plan.gradients) {
            gradients = create_atlas(GL_RGBA16_SNORM, "RGBA16", e, kGradientBytes,
                                     name + "'s gradients", scene);
            bytes_ += texels * kGradientBytes;
        }
        for (std::size_t k = 0; k < plan.bricks.size(); ++k) {
            const auto [i, u] = plan.bricks[k];
            const Upload& up = uploads[i][u];
            VolumeBricks& vb = volumes_[i];
            if (u == 0)
                vb.atlas = int(atlases_.size());
            slots_[i][u] = {plan.placement.origins[k], int(atlas), up.level, up.brick, 0};
            if (up.level >= 0)
                upload_slot(i, slots_[i][u], tex.id(), gradient[i] ? gradients.id() : 0, resident);
            if (progress) {
                uploaded += std::int64_t(up.stored.x) * up.stored.y * up.stored.z;
                progress(double(uploaded) / double(texels_to_upload));
            }
        }
        atlas_scale_.push_back(glm::vec4(glm::vec3(1.0f) / glm::vec3(e), 0.0f));
        atlases_.push_back(std::move(tex));
        gradient_atlases_.push_back(std::move(gradients));
    }

    entries_.resize(2 * std::size_t(entry_count));
    for (std::size_t i = 0; i < n; ++i)
        write_entries(i, resident);

    // The parameter block.
    std::vector<VolumeParams> params(n);
    std::vector<std::string> atlas_of, bricked, shaded, gradients;
    for (std::size_t i = 0; i < n; ++i) {
        const SceneVolume& sv = scene.volumes[i];
        VolumeBricks& vb = volumes_[i];
        VolumeParams& p = params[i];
        const glm::dmat4 index_from_world = glm::inverse(sv.world_from_index());
        if (!vb.paged) {
            const glm::vec3 scale(atlas_scale_[std::size_t(vb.atlas)]);
            // Voxel q of the one brick at texel q + entry.xyz, in texture coordinates.
            const glm::dvec3 entry(entries_[2 * std::size_t(vb.first_entry)]);
            const glm::dmat4 atlas_from_index = glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
                                                glm::translate(glm::dmat4(1.0), entry);
            copy_matrix(glm::mat4(atlas_from_index * index_from_world), p.coord_from_world);
            vb.index_scale = 1.0 / glm::dvec3(scale);
            vb.index_offset = -entry;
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
        for (int a = 0; a < 3; ++a)
            p.brick_scale[a] = 1.0f / float(vb.layout.core[a]);
        atlas_of.push_back(std::to_string(vb.atlas));
        bricked.push_back(vb.paged ? "true" : "false");
        shaded.push_back(sv.shading.enabled ? "true" : "false");
        gradients.push_back(gradient[i] ? "true" : "false");
    }
    if (n > 0) {
        // The Volumes block: the volumes' parameters, then every atlas' 1 / extent.
        std::vector<std::uint8_t> block(n * sizeof(VolumeParams) +
                                        VF_MAX_ATLASES * sizeof(glm::vec4));
        std::memcpy(block.data(), params.data(), n * sizeof(VolumeParams));
        std::memcpy(block.data() + n * sizeof(VolumeParams), atlas_scale_.data(),
                    atlas_scale_.size() * sizeof(glm::vec4));
        params_ = gl::create_buffer();
        glNamedBufferStorage(params_.id(), GLsizeiptr(block.size()), block.data(), 0);
        page_table_ = gl::create_buffer();
        glNamedBufferStorage(page_table_.id(), GLsizeiptr(entries_.size() * sizeof(glm::vec4)),
                             entries_.data(), GL_DYNAMIC_STORAGE_BIT);
    }
    defines_ = {"NUM_VOLUMES " + std::to_string(n),
                "ATLAS_COUNT " + std::to_string(atlases_.size()),
                "VOLUME_ATLAS " + list(atlas_of),
                "VOLUME_BRICKED " + list(bricked),
                "VOLUME_SHADED " + list(shaded),
                "VOLUME_GRADIENTS " + list(gradients),
                "TF_SIZE " + std::to_string(TransferFunction::kTableSize),
                "TERMINATION_ALPHA " + std::to_string(kEarlyTerminationAlpha),
                std::string("EARLY_TERMINATION ") + (scene.render.early_termination ? "1" : "0")};
}

VolumeAtlas::Paired VolumeAtlas::paired(std::size_t i, const std::vector<float>& second,
                                        float range, const std::string& source) const {
    const VolumeBricks& vb = volumes_[i];
    assert(!vb.paged && slots_[i].size() == 1 && "VolumeAtlas::paired(): a whole volume only");
    const glm::ivec3 dims = vb.layout.dims;
    assert(second.size() == std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z));
    const glm::ivec3 size = vb.layout.stored(), origin = slots_[i][0].origin;
    const glm::ivec3 first = vb.layout.first_voxel(glm::ivec3(0));
    const std::size_t count = std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z);
    const TexelFormat format = TexelFormat(formats_[i]);
    const GLuint atlas = atlases_[std::size_t(vb.atlas)].id();
    Paired p;
    p.texture = gl::create_texture(GL_TEXTURE_3D);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Red read back from the atlas (its texels exactly), green beside it, uploaded as RG.
    auto pair = [&]<class T>(GLenum type, GLenum internal, auto green_of) {
        std::vector<T> red(count), rg(2 * count);
        glGetTextureSubImage(atlas, 0, origin.x, origin.y, origin.z, size.x, size.y, size.z, GL_RED,
                             type, GLsizei(count * sizeof(T)), red.data());
        // Each stored texel beside the voxel nearest it: the apron repeats the edge voxels.
        std::size_t t = 0;
        for (int z = 0; z < size.z; ++z)
            for (int y = 0; y < size.y; ++y)
                for (int x = 0; x < size.x; ++x, ++t) {
                    const glm::ivec3 v =
                        glm::clamp(first + glm::ivec3(x, y, z), glm::ivec3(0), dims - 1);
                    const std::size_t voxel =
                        (std::size_t(v.z) * std::size_t(dims.y) + std::size_t(v.y)) *
                            std::size_t(dims.x) +
                        std::size_t(v.x);
                    rg[2 * t] = red[t];
                    rg[2 * t + 1] = green_of(second[voxel] / range);
                }
        glTextureStorage3D(p.texture.id(), 1, internal, size.x, size.y, size.z);
        gl::check_allocation({source, "render.oracle",
                              "the paired copy of a volume and its oracle (" +
                                  std::to_string(size.x) + "x" + std::to_string(size.y) + "x" +
                                  std::to_string(size.z) + ")",
                              std::uint64_t(rg.size() * sizeof(T)),
                              "set render.oracle to none, or a render.brick_size that bricks "
                              "the volume"});
        glTextureSubImage3D(p.texture.id(), 0, 0, 0, 0, size.x, size.y, size.z, GL_RG, type,
                            rg.data());
    };
    auto unorm = [](double steps) {
        return [steps](float g) { return std::floor(std::clamp(double(g), 0.0, 1.0) * steps); };
    };
    if (format == TexelFormat::R8)
        pair.operator()<std::uint8_t>(GL_UNSIGNED_BYTE, GL_RG8, unorm(255.0));
    else if (format == TexelFormat::R16)
        pair.operator()<std::uint16_t>(GL_UNSIGNED_SHORT, GL_RG16, unorm(65535.0));
    else
        pair.operator()<float>(GL_FLOAT, GL_RG32F, [](float g) { return g; });
    for (GLenum filter : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
        glTextureParameteri(p.texture.id(), filter, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(p.texture.id(), wrap, GL_CLAMP_TO_EDGE);
    // Atlas texel = volume coordinates / atlas scale; its paired texel = that - origin.
    const glm::vec3 extent = 1.0f / glm::vec3(atlas_scale_[std::size_t(vb.atlas)]);
    p.scale = extent / glm::vec3(size);
    p.offset = -glm::vec3(origin) / glm::vec3(size);
    return p;
}

void VolumeAtlas::upload_slot(std::size_t i, const Slot& slot, GLuint atlas, GLuint gradients,
                              const ResidentScene& resident) {
    const VolumeBricks& vb = volumes_[i];
    const VolumeLevels* levels = resident.levels_of(i);
    const SceneVolume& sv = resident.scene().volumes[i];
    const Volume& v = levels ? *levels->pyramid[std::size_t(slot.level)] : *sv.volume;
    const sampling::BrickLayout& layout =
        levels ? levels->level_layouts[std::size_t(slot.level)] : vb.layout;
    const glm::ivec3 pos = layout.position(slot.brick);
    upload_brick(v, layout, vb, TexelFormat(formats_[i]), pos, slot.origin, atlas);
    if (gradients)
        upload_gradient_brick(sv, v, layout, pos, slot.origin, gradients);
}

void VolumeAtlas::write_entries(std::size_t i, const ResidentScene& resident) {
    const VolumeBricks& vb = volumes_[i];
    glm::vec4* entry = entries_.data() + 2 * vb.first_entry;
    const VolumeLevels* levels = resident.levels_of(i);
    // Index position q of slot k's brick lies at texel q * f + place, place = origin -
    // first voxel of the brick (in its level's index) + 0.5 texel + the level's shift.
    auto place = [&](const Slot& slot, const glm::vec3& f) {
        const sampling::BrickLayout& layout =
            levels ? levels->level_layouts[std::size_t(slot.level)] : vb.layout;
        const glm::ivec3 first = layout.first_voxel(layout.position(slot.brick));
        return glm::vec4(glm::vec3(slot.origin - first) + 0.5f * f, float(slot.atlas));
    };
    if (!levels) {
        for (std::size_t k = 0; k < slots_[i].size(); ++k) {
            entry[2 * k] = place(slots_[i][k], glm::vec3(1.0f));
            entry[2 * k + 1] = glm::vec4(1.0f, 1.0f, 1.0f, 0.0f);
        }
        return;
    }
    // The slot of each level's resident bricks, and each level's scale per axis.
    std::vector<std::vector<std::size_t>> slot_of(levels->level_layouts.size());
    for (std::size_t l = 0; l < slot_of.size(); ++l)
        slot_of[l].assign(std::size_t(levels->level_layouts[l].brick_count()), 0);
    for (std::size_t k = 0; k < slots_[i].size(); ++k)
        if (slots_[i][k].level >= 0)
            slot_of[std::size_t(slots_[i][k].level)][std::size_t(slots_[i][k].brick)] = k;
    std::vector<glm::vec3> inv_factor{glm::vec3(1.0f)};
    for (std::size_t l = 1; l < levels->pyramid.size(); ++l) // downsample()'s min(2, n)
        inv_factor.push_back(
            glm::mix(glm::vec3(1.0f), glm::vec3(0.5f),
                     glm::greaterThan(levels->pyramid[l - 1]->dims, glm::ivec3(1))) *
            inv_factor.back());
    for (std::int64_t b = 0; b < vb.layout.brick_count(); ++b) {
        const int l = levels->brick_level[std::size_t(b)];
        if (l == sampling::kEmptyBrick) {
            // Sampled nowhere: every fetch in it reads its smallest value.
            const float texel = float(
                (double(levels->brick_min[std::size_t(b)]) - vb.value_offset) / vb.value_scale);
            entry[2 * b] = glm::vec4(0.0f, 0.0f, 0.0f, -1.0f);
            entry[2 * b + 1] = glm::vec4(1.0f, 1.0f, 1.0f, texel);
            continue;
        }
        const sampling::BrickLayout& at = levels->level_layouts[std::size_t(l)];
        const std::size_t k = slot_of[std::size_t(l)][std::size_t(
            at.index(sampling::parent_brick(vb.layout.position(b), l, at.grid)))];
        const glm::vec3 f = inv_factor[std::size_t(l)];
        entry[2 * b] = place(slots_[i][k], f);
        entry[2 * b + 1] = glm::vec4(f, 0.0f);
    }
}

std::uint64_t VolumeAtlas::follow_camera(ResidentScene& resident, const Camera& camera) {
    if (!resident.follow(camera.eye))
        return 0;
    ++frame_;
    std::uint64_t uploads = 0;
    for (std::size_t i = 0; i < volumes_.size(); ++i) {
        const VolumeLevels* levels = resident.levels_of(i);
        if (!levels || levels->slot_bytes == 0)
            continue;
        // The bricks the plan draws from; those already in a slot are used this frame.
        std::vector<std::vector<std::uint8_t>> needed(levels->level_layouts.size());
        for (std::size_t l = 0; l < needed.size(); ++l)
            needed[l].assign(std::size_t(levels->level_layouts[l].brick_count()), 0);
        for (std::size_t l = 0; l < levels->resident.size(); ++l)
            for (std::int64_t b : levels->resident[l])
                needed[l][std::size_t(b)] = 1;
        for (Slot& slot : slots_[i])
            if (slot.level >= 0 && needed[std::size_t(slot.level)][std::size_t(slot.brick)]) {
                needed[std::size_t(slot.level)][std::size_t(slot.brick)] = 2; // in place
                slot.used = frame_;
            }
        // Each missing brick takes a free slot, else the least recently used one that the
        // plan does not draw from (there is always one: the plan fits the slots).
        for (std::size_t l = 0; l < needed.size(); ++l)
            for (std::size_t b = 0; b < needed[l].size(); ++b) {
                if (needed[l][b] != 1)
                    continue;
                Slot* victim = nullptr;
                for (Slot& slot : slots_[i])
                    if (slot.used != frame_ && (!victim || slot.level < 0 ||
                                                (victim->level >= 0 && slot.used < victim->used)))
                        victim = &slot;
                assert(victim && "VolumeAtlas::follow_camera(): no slot for a planned brick");
                *victim = {victim->origin, victim->atlas, int(l), std::int64_t(b), frame_};
                upload_slot(i, *victim, atlases_[std::size_t(victim->atlas)].id(),
                            gradient_[i] ? gradient_atlases_[std::size_t(victim->atlas)].id() : 0,
                            resident);
                ++uploads;
            }
        write_entries(i, resident);
        glNamedBufferSubData(page_table_.id(),
                             GLintptr(2 * volumes_[i].first_entry * GLintptr(sizeof(glm::vec4))),
                             GLsizeiptr(2 * volumes_[i].layout.brick_count() * sizeof(glm::vec4)),
                             entries_.data() + 2 * volumes_[i].first_entry);
    }
    bricks_ = 0;
    for (const auto& slots : slots_)
        for (const Slot& slot : slots)
            bricks_ += slot.level >= 0;
    return uploads;
}

BrickStorage VolumeAtlas::storage(const SceneVolume& volume, const RenderSettings& settings,
                                  bool leveled) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
    const Storage st = storage_of(volume, settings, max_size, leveled);
    return {st.layout, texel_bytes(st.format) + (st.gradient ? int(kGradientBytes) : 0)};
}

void VolumeAtlas::bind() const {
    for (std::size_t a = 0; a < atlases_.size(); ++a) {
        glBindTextureUnit(GLuint(VF_UNIT_ATLAS + int(a)), atlases_[a].id());
        glBindTextureUnit(GLuint(VF_UNIT_GRADIENTS + int(a)), gradient_atlases_[a].id());
    }
    if (params_) {
        glBindBufferBase(GL_UNIFORM_BUFFER, VF_UBO_VOLUMES, params_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, VF_SSBO_BRICKS, page_table_.id());
    }
}

} // namespace volfuse::render
