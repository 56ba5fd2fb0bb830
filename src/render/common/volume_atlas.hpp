// A scene's volumes on the GPU as bricks in atlases, sampled by shaders/common/volumes.glsl.
//
// Each volume is cut into bricks (sampling/brick_layout.hpp, Scene::render.brick_size);
// the bricks of volumes that share a texel format are packed into one 3D texture of that
// format (sampling/atlas_packing.hpp) while it stays under 1920 MiB, else into
// the next: R8 for uint8 data, R16 for integer data spanning at most 65535 steps, R32F
// otherwise, so the atlas is exact for integer data (on llvmpipe uint8 data goes to R16:
// its R8 trilinear path filters with 8-bit weights and is slower, docs/llvmpipe.md). A
// scene binds at most VF_MAX_ATLASES (8) volume samplers however many volumes it has; each
// volume lives in one atlas, whose index is a constant of the shader variant. With
// Scene::render.gradients Precomputed, a shaded volume's bricks get gradient bricks at the same
// place in an RGBA16 snorm atlas of the same extent (render.gradients in docs/scene-format.md).
//
// Per volume, a uniform block entry (VolumeParams, std140) holds how to reach its texels:
//   whole volume (one brick): coord_from_world maps world points straight to atlas texture
//     coordinates; the shaders clamp to [coord_lo, coord_hi], the centres of the edge
//     voxels, which is the clamp-to-edge reconstruction of DESIGN.md §1;
//   paged volume (bricked, or drawn from its pyramid): coord_from_world maps to index
//     space; the shader finds the level-0 brick of the clamped index position and reads its
//     page-table entry (a storage buffer of two vec4 per brick, place and level): index
//     position q lies at atlas texel q * level.xyz + place.xyz of atlas place.w, since a
//     volume's bricks may fill several; level.xyz is 2^-l per axis for a brick drawn from
//     pyramid level l (ResidentScene), whose texels are level l's. A brick that no sample
//     can see has place.w = -1 and reads level.w everywhere. A whole volume is never split.
// The raw voxel value is value_offset + texel * value_scale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <volfuse/scene.hpp>

#include "gl/objects.hpp"
#include "render/common/resident_scene.hpp"
#include "sampling/brick_layout.hpp"

namespace volfuse::render {

// Scene volumes a renderer takes: the Volumes block is 224 bytes a volume (and 128 for the
// atlases) and GL 4.5 guarantees 16 KiB per uniform block (llvmpipe and NVIDIA give 64 KiB).
inline constexpr int kMaxVolumes = 64;

// How a volume's bricks take GPU memory: their layout and bytes per texel (value and
// gradient).
struct BrickStorage {
    sampling::BrickLayout layout;
    int texel_bytes = 0;
};

struct VolumeBricks {
    sampling::BrickLayout layout; // level 0's
    bool paged = false;           // reached through the page table
    int atlas = 0; // the atlas (among the scene's) of its first brick: all of a whole volume
    double value_offset = 0.0; // raw value = offset + texel * scale
    double value_scale = 1.0;
    std::int64_t first_entry = 0; // its first brick in the page table
    // Index position = volume coordinates * index_scale + index_offset (per axis).
    glm::dvec3 index_scale{1.0};
    glm::dvec3 index_offset{0.0};
};

class VolumeAtlas {
public:
    VolumeAtlas() = default;
    // Bricks and uploads every volume of `scene`, as `resident` (made from the same scene)
    // plans. Throws InputError naming the scene (and `who`, the renderer) for more than
    // kMaxVolumes volumes or bricks that do not fit the driver's 3D texture limit.
    VolumeAtlas(const Scene& scene, const ResidentScene& resident, const char* who);

    // The defines common/volumes.glsl needs: NUM_VOLUMES, ATLAS_COUNT, VOLUME_ATLAS,
    // VOLUME_BRICKED, VOLUME_SHADED, VOLUME_GRADIENTS, TF_SIZE, TERMINATION_ALPHA,
    // EARLY_TERMINATION.
    const std::vector<std::string>& defines() const { return defines_; }
    // How `volume`'s bricks (and gradient bricks) are laid out and take GPU memory under
    // `settings`, before packing: what the GPU memory budget counts; `leveled`: drawn from
    // its pyramid (ResidentScene's plan).
    static BrickStorage storage(const SceneVolume& volume, const RenderSettings& settings,
                                bool leveled);

    // Binds the atlases, the parameter block and the page table at their bindings.
    void bind() const;

    // Before a frame through `camera`: plans the bricks of volumes with slots again for its
    // eye (ResidentScene::follow) and uploads the bricks the plan draws from that no slot
    // holds, each into a free slot or the one used least recently; rewrites their page
    // table. Returns the bricks uploaded.
    std::uint64_t follow_camera(ResidentScene& resident, const Camera& camera);

    // Whole (unpaged) volume `volume`'s texels with a second channel beside each: a
    // two-channel texture (RG of its atlas format) of its brick's stored extent, red exactly
    // its atlas texels, green second[v] / range for the voxel v nearest each texel (second:
    // one value per voxel, x fastest; rounded down to the format's steps, never up), filtered
    // linearly, clamped to its edge; and the map to it from the volume's coordinates in the
    // shaders: paired coordinates = volume coordinates * scale + offset. Throws GpuMemoryError
    // naming `source` (the scene file) and render.oracle when it does not fit.
    struct Paired {
        gl::Texture texture;
        glm::vec3 scale{1.0f}, offset{0.0f};
    };
    Paired paired(std::size_t volume, const std::vector<float>& second, float range,
                  const std::string& source) const;

    const std::vector<VolumeBricks>& volumes() const { return volumes_; }
    std::int64_t bricks() const { return bricks_; } // uploaded
    std::size_t atlases() const { return atlases_.size(); }
    std::int64_t bytes() const { return bytes_; } // texels of all atlases, in bytes

private:
    // Where an uploaded brick lies: its atlas texel and atlas, its level (-1: a free slot)
    // and brick there, and the frame it was last drawn from.
    struct Slot {
        glm::ivec3 origin{0};
        int atlas = 0;
        int level = 0;
        std::int64_t brick = 0;
        std::uint64_t used = 0;
    };
    void upload_slot(std::size_t volume, const Slot& slot, GLuint atlas, GLuint gradients,
                     const ResidentScene& resident);
    void write_entries(std::size_t volume, const ResidentScene& resident);

    std::vector<VolumeBricks> volumes_;
    std::vector<std::vector<Slot>> slots_; // per volume
    std::vector<int> formats_;             // per volume, its texel format
    std::vector<bool> gradient_;           // per volume: it has gradient bricks
    std::vector<glm::vec4> entries_;       // the page table
    std::uint64_t frame_ = 0;
    std::vector<gl::Texture> atlases_;
    std::vector<glm::vec4> atlas_scale_;        // per atlas: 1 / its texels per axis
    std::vector<gl::Texture> gradient_atlases_; // per atlas; empty when none of its volumes has one
    gl::Buffer params_, page_table_;
    std::vector<std::string> defines_;
    std::int64_t bricks_ = 0, bytes_ = 0;
};

} // namespace volfuse::render
