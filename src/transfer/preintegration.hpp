// Pre-integrated segments (seed 000, adaptive sampling; Engel et al.'s pre-integration):
// the premultiplied RGBA of a ray segment of length d along which the scalar s varies
// linearly from s_front to s_back, under the emission-absorption model of DESIGN.md §1
// with the TF's table (extinction sigma(s), colour c(s), emission c * sigma):
//   alpha = 1 - exp(-integral_0^d sigma(s(x)) dx)
//   rgb   = integral_0^d c(s(x)) sigma(s(x)) exp(-integral_0^x sigma) dx
// Renderers composite it front to back like any premultiplied sample.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include <volfuse/transfer_function.hpp>

namespace volfuse {

// Cumulative integrals over s of a TF's table (sigma and sigma * c, exact for the
// linear interpolation between table entries), from which any segment is integrated
// in a small, bounded number of operations. Holds no reference to the TF.
class SegmentIntegrator {
public:
    explicit SegmentIntegrator(const TransferFunction& tf);

    // Premultiplied (r, g, b, alpha) of a segment `length` world units long (>= 0) along
    // which s goes linearly from s_front to s_back (both clamped to [0, 1]).
    //
    // Method: with k = length / |s_back - s_front| the world length per unit of s, the
    // optical depth of any part [a, b] of the segment is k |T(b) - T(a)| with
    // T(s) = integral_0^s sigma, so alpha is exact. In terms of the optical depth x
    // reached along the segment, rgb = integral c(x) e^-x dx. The segment is cut into
    // parts of optical depth at most 0.5 (found by inverting T) and s-span at most 1/32,
    // composited front to back until the transmittance is below 1e-9. Within a part, the
    // colour's zeroth and first moments over x are exact from the cumulative integrals
    // K(s) = integral_0^s sigma c and M(s) = integral_0^s sigma c T; the part sends the
    // integral of the linear c(x) with those moments against e^-x to the eye (exact when
    // the colour is linear in optical depth within the part; for constant colour this is
    // c alpha). Cost: O(parts * log kTableSize), parts <= 43 + 32 |s_back - s_front|.
    // The unit test states the error this leaves against direct integration.
    glm::dvec4 integrate(double s_front, double s_back, double length) const;

private:
    // T(s) = integral_0^s sigma, K(s) = integral_0^s sigma c, M(s) = integral_0^s sigma c T:
    // the optical depth per unit k, and the colour's zeroth and first moments.
    struct Sums {
        double t = 0.0;
        glm::dvec3 k{0.0};
        glm::dvec3 m{0.0};
    };
    Sums sums_at(double s) const;
    // sums_ at the start of table piece `piece` plus the integrals over its first `fraction`.
    Sums piece_sums(int piece, double fraction) const;
    // The s where T(s) = target, on the side `forward` (toward larger s) or not.
    double s_at_cumulative_sigma(double target, bool forward) const;

    std::vector<glm::dvec4> table_; // the TF's table: (r, g, b, sigma)
    std::vector<Sums> sums_;        // at each table entry
};

// One N x N table for one segment length. Entry (front, back) holds the segment from
// s = front / (N - 1) to s = back / (N - 1); stored row by row with `back` as the row,
// so a 2D texture of width N has s_front along x and s_back along y.
struct PreintegrationTable {
    int size = 0;                 // N >= 2
    double length = 0.0;          // segment length in world units
    std::vector<glm::dvec4> rgba; // N * N premultiplied (r, g, b, alpha)

    const glm::dvec4& at(int front, int back) const {
        return rgba[std::size_t(back) * std::size_t(size) + std::size_t(front)];
    }
};

// Throws std::invalid_argument when size < 2 or length is negative or not finite.
PreintegrationTable build_preintegration_table(const TransferFunction& tf, double length,
                                               int size = 256);
// One table per length, in the order given (same checks).
std::vector<PreintegrationTable> build_preintegration_tables(const TransferFunction& tf,
                                                             const std::vector<double>& lengths,
                                                             int size = 256);
// base * 2^l for l = 0..max_level: the segment lengths of adaptive sampling levels.
std::vector<double> doubling_lengths(double base, int max_level);

} // namespace volfuse
