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
//   bricked volume: coord_from_world maps to index space; the shader finds the brick of
//     the clamped index position and reads its page-table entry (a storage buffer of vec4
//     per brick: xyz added to the index position gives atlas texels, w the atlas, since a
//     bricked volume's bricks may fill several). A whole volume is never split.
// The raw voxel value is value_offset + texel * value_scale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <volfuse/scene.hpp>

#include "gl/objects.hpp"
#include "sampling/brick_layout.hpp"

namespace volfuse::render {

// Scene volumes a renderer takes: the Volumes block is 224 bytes a volume (and 128 for the
// atlases) and GL 4.5 guarantees 16 KiB per uniform block (llvmpipe and NVIDIA give 64 KiB).
inline constexpr int kMaxVolumes = 64;

struct VolumeBricks {
    sampling::BrickLayout layout;
    int atlas = 0; // the atlas (among the scene's) of its first brick: all of a whole volume
    double value_offset = 0.0; // raw value = offset + texel * scale
    double value_scale = 1.0;
    std::int64_t first_entry = 0; // its first brick in the page table
};

class VolumeAtlas {
public:
    VolumeAtlas() = default;
    // Bricks and uploads every volume of `scene`. Throws InputError naming the scene (and
    // `who`, the renderer) for more than kMaxVolumes volumes or bricks that do not fit the
    // driver's 3D texture limit.
    VolumeAtlas(const Scene& scene, const char* who);

    // The defines common/volumes.glsl needs: NUM_VOLUMES, ATLAS_COUNT, VOLUME_ATLAS,
    // VOLUME_BRICKED, VOLUME_SHADED, VOLUME_GRADIENTS, TF_SIZE, TERMINATION_ALPHA,
    // EARLY_TERMINATION.
    const std::vector<std::string>& defines() const { return defines_; }
    // The bytes `volume`'s bricks (and gradient bricks) take on the GPU under `settings`,
    // before packing: what the GPU memory budget counts.
    static std::int64_t estimate_bytes(const SceneVolume& volume, const RenderSettings& settings);

    // Binds the atlases, the parameter block and the page table at their bindings.
    void bind() const;

    const std::vector<VolumeBricks>& volumes() const { return volumes_; }
    std::int64_t bricks() const { return bricks_; }
    std::size_t atlases() const { return atlases_.size(); }
    std::int64_t bytes() const { return bytes_; } // texels of all atlases, in bytes

private:
    std::vector<VolumeBricks> volumes_;
    std::vector<gl::Texture> atlases_;
    std::vector<glm::vec4> atlas_scale_;        // per atlas: 1 / its texels per axis
    std::vector<gl::Texture> gradient_atlases_; // per atlas; empty when none of its volumes has one
    gl::Buffer params_, page_table_;
    std::vector<std::string> defines_;
    std::int64_t bricks_ = 0, bytes_ = 0;
};

} // namespace volfuse::render
