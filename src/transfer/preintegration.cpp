// Pre-integration: cumulative integrals of a TF's table, the segment integral built on
// them (preintegration.hpp states the method), and whole tables, built in parallel.
#include "transfer/preintegration.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include <volfuse/parallel.hpp>

namespace volfuse {
namespace {

constexpr int kEntries = TransferFunction::kTableSize;
constexpr double kPieceWidth = 1.0 / double(kEntries - 1); // s between table entries

// Parts of a segment: at most this optical depth and this span of s each.
constexpr double kMaxPartDepth = 0.5;
constexpr double kMaxPartSpan = 1.0 / 32.0;
// Light behind this transmittance is not integrated (its share of any pixel is below it).
constexpr double kInvisible = 1e-9;
// Below this |s_back - s_front| a segment is treated as having constant s.
constexpr double kConstantSpan = 1e-9;

double clamp01(double x) {
    return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0;
} // NaN -> 0

// The table piece holding s and the fraction of s across it.
struct Location {
    int piece;
    double fraction;
};
Location locate(double s) {
    const double x = clamp01(s) * double(kEntries - 1);
    const int p = std::min(int(x), kEntries - 2);
    return {p, x - double(p)};
}

// h(tau) = 12 (g - alpha tau / 2) / tau^3 with alpha = 1 - e^-tau and
// g = integral_0^tau x e^-x dx = 1 - e^-tau (1 + tau): a part whose colour is linear in
// optical depth x, c(x) = A + B (x - tau / 2), sends alpha A + h(tau) B tau^3 / 12 to
// the eye, and B tau^3 / 12 is the centred moment integral c(x) (x - tau / 2) dx.
double slope_weight(double tau, double e) {
    if (tau < 1e-2) // series; the closed form cancels here
        return -1.0 + tau * (0.5 + tau * (-0.15 + tau / 30.0));
    const double g = 1.0 - e * (1.0 + tau);
    return 12.0 * (g - 0.5 * (1.0 - e) * tau) / (tau * tau * tau);
}

} // namespace

SegmentIntegrator::SegmentIntegrator(const TransferFunction& tf)
    : table_(tf.table()), sums_(kEntries) {
    assert(table_.size() == std::size_t(kEntries) && "SegmentIntegrator: bad TF table");
    sums_[0] = Sums{};
    for (int p = 0; p + 1 < kEntries; ++p)
        sums_[p + 1] = piece_sums(p, 1.0);
}

SegmentIntegrator::Sums SegmentIntegrator::piece_sums(int p, double f) const {
    // In the piece's own coordinate u in [0, f]: sigma = s0 + ds u, c = c0 + dc u,
    // T = T_p + w (s0 u + ds u^2 / 2); all integrals below are exact polynomials.
    const glm::dvec3 c0(table_[p]), dc = glm::dvec3(table_[p + 1]) - c0;
    const double s0 = table_[p].a, ds = table_[p + 1].a - s0;
    const Sums& start = sums_[p];
    const double w = kPieceWidth;
    // sigma c = a0 + a1 u + a2 u^2, T = b0 + b1 u + b2 u^2.
    const glm::dvec3 a0 = s0 * c0, a1 = s0 * dc + ds * c0, a2 = ds * dc;
    const double b0 = start.t, b1 = w * s0, b2 = w * 0.5 * ds;
    const glm::dvec3 q0 = a0 * b0, q1 = a0 * b1 + a1 * b0, q2 = a0 * b2 + a1 * b1 + a2 * b0,
                     q3 = a1 * b2 + a2 * b1, q4 = a2 * b2;
    Sums out;
    out.t = start.t + w * f * (s0 + 0.5 * ds * f);
    out.k = start.k + w * f * (a0 + f * (a1 / 2.0 + f * (a2 / 3.0)));
    out.m =
        start.m + w * f * (q0 + f * (q1 / 2.0 + f * (q2 / 3.0 + f * (q3 / 4.0 + f * q4 / 5.0))));
    return out;
}

SegmentIntegrator::Sums SegmentIntegrator::sums_at(double s) const {
    const Location at = locate(s);
    return piece_sums(at.piece, at.fraction);
}

double SegmentIntegrator::s_at_cumulative_sigma(double target, bool forward) const {
    // T is non-decreasing in s. Forward: the smallest s with T(s) >= target; backward:
    // the largest s with T(s) <= target. Out of range, the end that bounds the search.
    if (target <= 0.0)
        return 0.0;
    if (target >= sums_.back().t)
        return 1.0;
    const auto less_t = [](const Sums& a, double t) { return a.t < t; };
    const auto t_less = [](double t, const Sums& a) { return t < a.t; };
    // Piece p with T(p) <= target <= T(p + 1).
    int p =
        forward
            ? int(std::upper_bound(sums_.begin(), sums_.end(), target, t_less) - sums_.begin()) - 1
            : int(std::lower_bound(sums_.begin(), sums_.end(), target, less_t) - sums_.begin()) - 1;
    p = std::clamp(p, 0, kEntries - 2);
    // Solve s0 f + ds f^2 / 2 = r for f in [0, 1] (the stable root of the quadratic).
    const double r = (target - sums_[p].t) / kPieceWidth;
    const double s0 = table_[p].a, ds = table_[p + 1].a - s0;
    const double denom = s0 + std::sqrt(std::max(s0 * s0 + 2.0 * ds * r, 0.0));
    const double f = denom > 0.0 ? std::clamp(2.0 * r / denom, 0.0, 1.0) : 0.0;
    return (double(p) + f) * kPieceWidth;
}

glm::dvec4 SegmentIntegrator::integrate(double s_front, double s_back, double length) const {
    assert(length >= 0.0 && "SegmentIntegrator::integrate(): negative length");
    s_front = clamp01(s_front);
    s_back = clamp01(s_back);
    const double span = std::abs(s_back - s_front);
    if (span < kConstantSpan) {
        const Location at = locate(0.5 * (s_front + s_back));
        const glm::dvec4 v =
            table_[at.piece] + (table_[at.piece + 1] - table_[at.piece]) * at.fraction;
        const double alpha = -std::expm1(-v.a * length);
        return glm::dvec4(glm::dvec3(v) * alpha, alpha);
    }
    const bool forward = s_back > s_front;
    const double k = length / span; // world units per unit of s
    Sums a = sums_at(s_front);
    const double depth = k * std::abs(sums_at(s_back).t - a.t);
    if (depth == 0.0)
        return glm::dvec4(0.0);

    glm::dvec3 colour(0.0);
    double transmittance = 1.0;
    double s_a = s_front;
    while (s_a != s_back && transmittance > kInvisible) {
        // The part ends after kMaxPartSpan of s, where its optical depth reaches
        // kMaxPartDepth, or at the segment's end, whichever comes first.
        const double s_span =
            forward ? std::min(s_a + kMaxPartSpan, s_back) : std::max(s_a - kMaxPartSpan, s_back);
        double s_b = s_span;
        Sums b = sums_at(s_b);
        if (k * std::abs(b.t - a.t) > kMaxPartDepth) {
            const double target = a.t + (forward ? 1.0 : -1.0) * kMaxPartDepth / k;
            const double s_depth = s_at_cumulative_sigma(target, forward);
            s_b = forward ? std::min(s_span, s_depth) : std::max(s_span, s_depth);
            if (s_b == s_a) // no progress in floating point: take the longer part
                s_b = s_span;
            b = sums_at(s_b);
        }
        const double dt = b.t - a.t; // same sign as dK and dM - T_a dK along the part
        if (dt != 0.0) {
            const double tau = k * std::abs(dt);
            const double e = std::exp(-tau);
            const double alpha = tau < 1e-2 ? -std::expm1(-tau) : 1.0 - e;
            // Moments of the colour over the part's optical depth x in [0, tau]:
            // integral c dx = tau * mean, integral c x dx = k^2 (dM - T_a dK).
            const glm::dvec3 mean = glm::clamp((b.k - a.k) / dt, glm::dvec3(0.0), glm::dvec3(1.0));
            const glm::dvec3 moment = k * k * ((b.m - a.m) - a.t * (b.k - a.k));
            const double bound = tau * tau / 8.0; // |centred moment| for colours in [0, 1]
            const glm::dvec3 centred =
                glm::clamp(moment - 0.5 * tau * tau * mean, glm::dvec3(-bound), glm::dvec3(bound));
            const glm::dvec3 part = glm::clamp(alpha * mean + slope_weight(tau, e) * centred,
                                               glm::dvec3(0.0), glm::dvec3(alpha));
            colour += transmittance * part;
            transmittance *= e;
        }
        s_a = s_b;
        a = b;
    }
    return glm::dvec4(colour, -std::expm1(-depth));
}

PreintegrationTable build_preintegration_table(const TransferFunction& tf, double length,
                                               int size) {
    return build_preintegration_tables(tf, {length}, size).front();
}

std::vector<PreintegrationTable> build_preintegration_tables(const TransferFunction& tf,
                                                             const std::vector<double>& lengths,
                                                             int size) {
    if (size < 2)
        throw std::invalid_argument("build_preintegration_tables(): size must be >= 2, got " +
                                    std::to_string(size));
    for (double d : lengths)
        if (!(d >= 0.0) || !std::isfinite(d))
            throw std::invalid_argument(
                "build_preintegration_tables(): lengths must be finite and >= 0, got " +
                std::to_string(d));
    const SegmentIntegrator integrator(tf);
    std::vector<PreintegrationTable> tables(lengths.size());
    for (std::size_t l = 0; l < lengths.size(); ++l) {
        tables[l].size = size;
        tables[l].length = lengths[l];
        tables[l].rgba.resize(std::size_t(size) * std::size_t(size));
    }
    // Rows (one back value of one table) are handed out to the threads one at a time.
    const int rows = int(lengths.size()) * size;
    std::atomic<int> next_row{0};
    const auto work = [&] {
        for (int row = next_row++; row < rows; row = next_row++) {
            PreintegrationTable& table = tables[std::size_t(row / size)];
            const int back = row % size;
            for (int front = 0; front < size; ++front)
                table.rgba[std::size_t(back) * std::size_t(size) + std::size_t(front)] =
                    integrator.integrate(double(front) / double(size - 1),
                                         double(back) / double(size - 1), table.length);
        }
    };
    run_on_threads(worker_count(0, std::size_t(rows)), [&](unsigned) { work(); });
    return tables;
}

std::vector<double> doubling_lengths(double base, int max_level) {
    std::vector<double> lengths;
    for (int l = 0; l <= max_level; ++l)
        lengths.push_back(std::ldexp(base, l));
    return lengths;
}

} // namespace volfuse
