// Protein backbone ribbons (see ribbon.hpp).
#include "geometry/ribbon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/tubes.hpp"

namespace volfuse::geometry {

namespace {

glm::dvec3 catmull_rom(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                       const glm::dvec3& p3, double t) {
    const double t2 = t * t, t3 = t2 * t;
    return 0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                  (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t3);
}

} // namespace

std::vector<Secondary> guess_secondary(const std::vector<glm::dvec3>& ca) {
    const std::size_t n = ca.size();
    std::vector<Secondary> out(n, Secondary::Coil);
    auto mark_runs = [&](const std::vector<bool>& starts, std::size_t span, std::size_t min_run,
                         Secondary kind) {
        for (std::size_t i = 0; i < n;) {
            std::size_t j = i;
            while (j < starts.size() && starts[j])
                ++j;
            if (j - i >= min_run)
                for (std::size_t k = i; k < std::min(n, j + span); ++k)
                    if (out[k] == Secondary::Coil)
                        out[k] = kind;
            i = j + 1;
        }
    };
    std::vector<bool> helix(n, false), sheet(n, false);
    for (std::size_t i = 0; i + 3 < n; ++i) {
        const double d = glm::distance(ca[i], ca[i + 3]);
        helix[i] = d >= 4.5 && d <= 6.2;
    }
    for (std::size_t i = 0; i + 2 < n; ++i)
        sheet[i] = glm::distance(ca[i], ca[i + 2]) > 6.4;
    mark_runs(helix, 3, 4, Secondary::Helix);
    mark_runs(sheet, 2, 3, Secondary::Sheet);
    return out;
}

TriangleMesh make_ribbon(const std::vector<BackboneResidue>& chain, const RibbonStyle& style) {
    TriangleMesh mesh;
    if (chain.size() < 2)
        return mesh;
    const std::size_t n = chain.size();
    const int per = std::max(1, style.samples_per_residue);
    // The curve, the residue each point belongs to, and the peptide-plane direction there.
    std::vector<glm::dvec3> curve;
    std::vector<std::size_t> owner;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const glm::dvec3& p0 = chain[i == 0 ? 0 : i - 1].ca;
        const glm::dvec3& p3 = chain[std::min(n - 1, i + 2)].ca;
        for (int s = 0; s < per; ++s) {
            const double t = double(s) / double(per);
            curve.push_back(catmull_rom(p0, chain[i].ca, chain[i + 1].ca, p3, t));
            owner.push_back(t < 0.5 ? i : i + 1);
        }
    }
    curve.push_back(chain[n - 1].ca);
    owner.push_back(n - 1);
    std::vector<LineFrame> frames = transport_frames(curve);
    if (frames.size() != curve.size())
        return mesh; // degenerate chain (repeated points): nothing sensible to draw
    // Turn each frame's normal towards the residue's carbonyl (the flat side's normal),
    // keeping the sign consistent along the chain so the ribbon does not flip.
    glm::dvec3 previous(0.0);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const BackboneResidue& r = chain[owner[k]];
        LineFrame& f = frames[k];
        if (r.o) {
            glm::dvec3 d = *r.o - r.ca;
            d -= glm::dot(d, f.tangent) * f.tangent;
            if (glm::length(d) > 1e-6) {
                d = glm::normalize(d);
                if (glm::dot(d, previous) < 0.0)
                    d = -d;
                f.normal = d;
            }
        }
        previous = f.normal;
    }
    const int sides = std::max(3, style.sides);
    auto half_axes = [&](std::size_t k) {
        switch (chain[owner[k]].secondary) {
        case Secondary::Helix:
            return glm::dvec2(0.5 * style.thickness, 0.5 * style.helix_width);
        case Secondary::Sheet:
            return glm::dvec2(0.5 * style.thickness, 0.5 * style.sheet_width);
        case Secondary::Coil:
            break;
        }
        return glm::dvec2(style.coil_radius);
    };
    // Rings: an ellipse with semi-axis a along the normal, b along the binormal.
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const LineFrame& f = frames[k];
        const glm::dvec3 binormal = glm::cross(f.tangent, f.normal);
        const glm::dvec2 ab = half_axes(k);
        for (int s = 0; s < sides; ++s) {
            const double phi = 2.0 * std::numbers::pi * double(s) / double(sides);
            const double c = std::cos(phi), sn = std::sin(phi);
            mesh.positions.push_back(f.point + ab.x * c * f.normal + ab.y * sn * binormal);
            // The ellipse's outward normal: gradient of (x/a)^2 + (y/b)^2.
            mesh.normals.push_back(glm::normalize((c / ab.x) * f.normal + (sn / ab.y) * binormal));
        }
    }
    const auto ring = [&](std::size_t k, int s) {
        return unsigned(k * std::size_t(sides) + std::size_t((s + sides) % sides));
    };
    for (std::size_t k = 0; k + 1 < frames.size(); ++k)
        for (int s = 0; s < sides; ++s) {
            const unsigned a = ring(k, s), b = ring(k, s + 1), c = ring(k + 1, s + 1),
                           d = ring(k + 1, s);
            mesh.triangles.emplace_back(a, b, c);
            mesh.triangles.emplace_back(a, c, d);
        }
    // Caps: a centre vertex at each end, fanned to the end rings.
    for (int end = 0; end < 2; ++end) {
        const std::size_t k = end == 0 ? 0 : frames.size() - 1;
        const unsigned centre = unsigned(mesh.positions.size());
        mesh.positions.push_back(frames[k].point);
        mesh.normals.push_back(end == 0 ? -frames[k].tangent : frames[k].tangent);
        for (int s = 0; s < sides; ++s) {
            if (end == 0)
                mesh.triangles.emplace_back(centre, ring(k, s + 1), ring(k, s));
            else
                mesh.triangles.emplace_back(centre, ring(k, s), ring(k, s + 1));
        }
    }
    return mesh;
}

} // namespace volfuse::geometry
