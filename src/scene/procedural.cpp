// Procedural test volumes (see procedural.hpp and docs/scene-format.md), and the Coulomb
// potential of a molecule's atom charges on a grid around it.
#include "procedural.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <volfuse/error.hpp>
#include <volfuse/parallel.hpp>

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
                             ProceduralKind::Blobs, ProceduralKind::Potential})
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
    case ProceduralKind::Potential:
        return "potential";
    }
    return "?";
}

std::string procedural_key(const ProceduralSpec& spec) {
    std::ostringstream key;
    key.precision(17);
    key << "procedural:" << procedural_kind_name(spec.kind) << ' ' << spec.size.x << 'x'
        << spec.size.y << 'x' << spec.size.z << ' ' << spec.spacing.x << ',' << spec.spacing.y
        << ',' << spec.spacing.z << ' ' << spec.value << ' ' << spec.seed;
    if (spec.kind == ProceduralKind::Potential)
        key << ' ' << spec.margin << ' ' << spec.molecule;
    return key.str();
}

Volume make_procedural(const ProceduralSpec& spec) {
    assert(spec.size.x >= 1 && spec.size.y >= 1 && spec.size.z >= 1 &&
           "make_procedural(): size must be >= 1");
    assert(spec.spacing.x > 0 && spec.spacing.y > 0 && spec.spacing.z > 0 &&
           "make_procedural(): spacing must be > 0");
    assert(spec.kind != ProceduralKind::Potential && "make_procedural(): potential needs atoms");
    Volume v;
    v.dims = spec.size;
    v.source_type = VoxelType::F32;
    const glm::dvec3 n(spec.size);
    v.world_from_index = glm::translate(glm::dmat4(1.0), -(n - 1.0) * 0.5 * spec.spacing) *
                         glm::scale(glm::dmat4(1.0), spec.spacing);
    std::vector<float> values(v.voxel_count());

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
                case ProceduralKind::Potential:
                    break;
                }
                values[at] = float(spec.value * f);
            }
    v.values = std::move(values);
    v.compute_range();
    std::ostringstream source;
    source << "procedural:" << procedural_kind_name(spec.kind) << ' ' << spec.size.x << 'x'
           << spec.size.y << 'x' << spec.size.z;
    v.source = source.str();
    return v;
}

double atom_charge(const Atom& atom) {
    const std::string& r = atom.residue;
    const std::string& a = atom.name;
    if (a == "OXT")
        return -1.0;
    if (atom.hetero) {
        // Single-atom ions by element (the residue is named after the ion: "ZN", "CL").
        static const std::map<std::string, double> ions = {
            {"Zn", 2.0}, {"Mg", 2.0}, {"Ca", 2.0}, {"Fe", 2.0}, {"Mn", 2.0}, {"Cu", 2.0},
            {"Co", 2.0}, {"Ni", 2.0}, {"Cd", 2.0}, {"Na", 1.0}, {"K", 1.0},  {"Cl", -1.0}};
        const auto it = ions.find(atom.element);
        return it != ions.end() ? it->second : 0.0;
    }
    if (r == "ASP" && (a == "OD1" || a == "OD2"))
        return -0.5;
    if (r == "GLU" && (a == "OE1" || a == "OE2"))
        return -0.5;
    if (r == "LYS" && a == "NZ")
        return 1.0;
    if (r == "ARG" && (a == "NH1" || a == "NH2"))
        return 0.5;
    return 0.0; // HIS neutral, everything else
}

std::vector<double> atom_charges(const Molecule& molecule) {
    std::vector<double> q(molecule.atoms.size());
    // First non-HETATM residue number of each chain (by chain_id, file order).
    std::map<std::string, int> first_residue;
    for (const Atom& atom : molecule.atoms)
        if (!atom.hetero)
            first_residue.try_emplace(atom.chain_id, atom.residue_number);
    for (std::size_t i = 0; i < molecule.atoms.size(); ++i) {
        const Atom& atom = molecule.atoms[i];
        q[i] = atom_charge(atom);
        if (!atom.hetero && atom.name == "N" &&
            first_residue.at(atom.chain_id) == atom.residue_number)
            q[i] += 1.0;
    }
    return q;
}

Volume make_potential(const ProceduralSpec& spec, const Molecule& molecule) {
    assert(spec.kind == ProceduralKind::Potential && "make_potential(): kind must be potential");
    assert(spec.size.x >= 1 && spec.size.y >= 1 && spec.size.z >= 1 &&
           "make_potential(): size must be >= 1");
    if (molecule.atoms.empty())
        throw InputError(spec.molecule, "no atoms to make a potential from");
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const Atom& atom : molecule.atoms) {
        lo = glm::min(lo, atom.position);
        hi = glm::max(hi, atom.position);
    }
    lo -= spec.margin;
    hi += spec.margin;
    glm::dvec3 spacing(1.0);
    for (int a = 0; a < 3; ++a)
        if (spec.size[a] > 1 && hi[a] > lo[a])
            spacing[a] = (hi[a] - lo[a]) / double(spec.size[a] - 1);

    // Only charged atoms contribute: a plain sum over them (1hpv: 64 of 1631 atoms).
    struct Charge {
        glm::dvec3 position;
        double q;
    };
    std::vector<Charge> charges;
    const std::vector<double> q = atom_charges(molecule);
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q[i] != 0.0)
            charges.push_back({molecule.atoms[i].position, q[i]});

    Volume v;
    v.dims = spec.size;
    v.source_type = VoxelType::F32;
    v.world_from_index = glm::translate(glm::dmat4(1.0), lo) * glm::scale(glm::dmat4(1.0), spacing);
    std::vector<float> values(v.voxel_count());
    const std::size_t slice = std::size_t(spec.size.x) * std::size_t(spec.size.y);
    auto fill_slices = [&](int k0, int k1) { // z slices [k0, k1)
        for (int k = k0; k < k1; ++k) {
            std::size_t at = std::size_t(k) * slice;
            for (int j = 0; j < spec.size.y; ++j)
                for (int i = 0; i < spec.size.x; ++i, ++at) {
                    const glm::dvec3 p = lo + glm::dvec3(i, j, k) * spacing;
                    double sum = 0.0;
                    for (const Charge& c : charges)
                        sum += c.q / std::max(glm::length(p - c.position), 1.0);
                    values[at] = float(spec.value * sum);
                }
        }
    };
    const int threads = int(worker_count(0, std::size_t(std::clamp(spec.size.z, 1, 16))));
    run_on_threads(unsigned(threads), [&](unsigned t) {
        fill_slices(spec.size.z * int(t) / threads, spec.size.z * (int(t) + 1) / threads);
    });
    v.values = std::move(values);
    v.compute_range();
    std::ostringstream source;
    source << "procedural:potential " << spec.size.x << 'x' << spec.size.y << 'x' << spec.size.z;
    v.source = source.str();
    return v;
}

} // namespace volfuse::scene
