// Procedural test volumes: deterministic scalar fields on a regular grid, made without files
// (docs/scene-format.md, "Procedural volumes", is the contract these implement).
//
// The grid has `size` voxels with `spacing` world units between centres; its box is centred on
// the origin: world_from_index = translate(-(size - 1) / 2 * spacing) * scale(spacing). Fields
// are evaluated at voxel centres, in world units relative to the box, so they are the same on
// every machine (no std:: random distributions, whose output is implementation-defined).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>

#include <volfuse/volume.hpp>

namespace volfuse::scene {

enum class ProceduralKind {
    Sphere, // value * max(0, 1 - r): r = distance from the box centre, 1 on the inscribed ellipsoid
    Ramp,   // value * i / (nx - 1): 0 at the first voxel centre along x, value at the last
    Constant, // value everywhere
    Blobs,    // value * min(1, sum of 12 Gaussian blobs placed by `seed`)
};

struct ProceduralSpec {
    ProceduralKind kind = ProceduralKind::Sphere;
    glm::ivec3 size{64};     // voxels, each >= 1
    glm::dvec3 spacing{1.0}; // world units between voxel centres, each > 0
    double value = 1.0;      // peak value
    std::uint64_t seed = 1;  // blobs only
};

inline constexpr int kProceduralBlobCount = 12;

std::optional<ProceduralKind> procedural_kind_from_name(std::string_view name);
const char* procedural_kind_name(ProceduralKind kind);

// A key equal for equal specs (to share one volume between scene entries).
std::string procedural_key(const ProceduralSpec& spec);

// The volume, with compute_range() done and source "procedural:KIND NXxNYxNZ".
Volume make_procedural(const ProceduralSpec& spec);

} // namespace volfuse::scene
