// Procedural test volumes (see procedural.hpp and docs/scene-format.md).
#include "procedural.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>
#include <vector>

namespace volfuse::scene {

namespace {

// splitmix64 (Steele, Lea, Flood 2014): a fixed, portable sequence for a seed.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1) with 53 bits.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }

private:
    std::uint64_t state_;
};

struct Blob {
    glm::dvec3 centre; // world units relative to the box's low corner
    double sigma;      // world units
    double amplitude;
};

// Blob b draws, in this order: centre x, y, z as 0.2 + 0.6 u of the box extent on that axis,
// sigma as (0.06 + 0.10 u) of the smallest extent, amplitude as 0.5 + 0.5 u.
std::vector<Blob> make_blobs(std::uint64_t seed, const glm::dvec3& extent) {
    SplitMix64 rng(seed);
    const double min_extent = std::min({extent.x, extent.y, extent.z});
    std::vector<Blob> blobs;
    for (int b = 0; b < kProceduralBlobCount; ++b) {
        Blob blob;
        for (int a = 0; a < 3; ++a)
            blob.centre[a] = (0.2 + 0.6 * rng.uniform()) * extent[a];
        blob.sigma = (0.06 + 0.10 * rng.uniform()) * min_extent;
        blob.amplitude = 0.5 + 0.5 * rng.uniform();
        blobs.push_back(blob);
    }
    return blobs;
}

} // namespace

std::optional<ProceduralKind> procedural_kind_from_name(std::string_view name) {
    for (ProceduralKind k : {ProceduralKind::Sphere, ProceduralKind::Ramp, ProceduralKind::Constant,
                             ProceduralKind::Blobs})
        if (name == procedural_kind_name(k))
            return k;
    return std::nullopt;
}

const char* procedural_kind_name(ProceduralKind kind) {
    switch (kind) {
    case ProceduralKind::Sphere:
        return "sphere";
    case ProceduralKind::Ramp:
        return "ramp";
    case ProceduralKind::Constant:
        return "constant";
    case ProceduralKind::Blobs:
        return "blobs";
    }
    return "?";
}

std::string procedural_key(const ProceduralSpec& spec) {
    std::ostringstream key;
    key.precision(17);
    key << "procedural:" << procedural_kind_name(spec.kind) << ' ' << spec.size.x << 'x'
        << spec.size.y << 'x' << spec.size.z << ' ' << spec.spacing.x << ',' << spec.spacing.y
        << ',' << spec.spacing.z << ' ' << spec.value << ' ' << spec.seed;
    return key.str();
}

Volume make_procedural(const ProceduralSpec& spec) {
    assert(spec.size.x >= 1 && spec.size.y >= 1 && spec.size.z >= 1 &&
           "make_procedural(): size must be >= 1");
    assert(spec.spacing.x > 0 && spec.spacing.y > 0 && spec.spacing.z > 0 &&
           "make_procedural(): spacing must be > 0");
    Volume v;
    v.dims = spec.size;
    v.source_type = VoxelType::F32;
    const glm::dvec3 n(spec.size);
    v.world_from_index = glm::translate(glm::dmat4(1.0), -(n - 1.0) * 0.5 * spec.spacing) *
                         glm::scale(glm::dmat4(1.0), spec.spacing);
    v.values.resize(v.voxel_count());

    const glm::dvec3 extent = n * spec.spacing; // box size, world units
    const std::vector<Blob> blobs =
        spec.kind == ProceduralKind::Blobs ? make_blobs(spec.seed, extent) : std::vector<Blob>{};
    std::size_t at = 0;
    for (int k = 0; k < spec.size.z; ++k)
        for (int j = 0; j < spec.size.y; ++j)
            for (int i = 0; i < spec.size.x; ++i, ++at) {
                // Voxel centre relative to the box's low corner, world units.
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) * spec.spacing;
                double f = 0.0;
                switch (spec.kind) {
                case ProceduralKind::Sphere: {
                    const double r = glm::length((p - 0.5 * extent) / (0.5 * extent));
                    f = std::max(0.0, 1.0 - r);
                    break;
                }
                case ProceduralKind::Ramp:
                    f = spec.size.x > 1 ? double(i) / (n.x - 1.0) : 0.0;
                    break;
                case ProceduralKind::Constant:
                    f = 1.0;
                    break;
                case ProceduralKind::Blobs: {
                    double sum = 0.0;
                    for (const Blob& b : blobs) {
                        const glm::dvec3 d = p - b.centre;
                        sum += b.amplitude * std::exp(-glm::dot(d, d) / (2.0 * b.sigma * b.sigma));
                    }
                    f = std::min(1.0, sum);
                    break;
                }
                }
                v.values[at] = float(spec.value * f);
            }
    v.compute_range();
    std::ostringstream source;
    source << "procedural:" << procedural_kind_name(spec.kind) << ' ' << spec.size.x << 'x'
           << spec.size.y << 'x' << spec.size.z;
    v.source = source.str();
    return v;
}

} // namespace volfuse::scene
