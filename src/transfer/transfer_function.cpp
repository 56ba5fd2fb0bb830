// TransferFunction: validation of the control points, baking of the (r, g, b, sigma)
// table and its evaluation (include/volfuse/transfer_function.hpp is the contract).
// Every renderer reads the TF through this table, so this file is the one place
// where alpha becomes extinction.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <volfuse/transfer_function.hpp>

namespace volfuse {
namespace {

bool in_unit_interval(double x) {
    return x >= 0.0 && x <= 1.0;
} // false for NaN

double clamp01(double x) {
    return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0;
} // NaN -> 0

void validate(const std::vector<ControlPoint>& points, double opacity_unit) {
    if (points.empty())
        throw std::invalid_argument("TransferFunction: needs at least one control point");
    if (!(opacity_unit > 0.0) || !std::isfinite(opacity_unit)) {
        std::ostringstream msg;
        msg << "TransferFunction: opacity_unit must be a positive number, got " << opacity_unit;
        throw std::invalid_argument(msg.str());
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ControlPoint& p = points[i];
        if (!in_unit_interval(p.s)) {
            std::ostringstream msg;
            msg << "TransferFunction: point " << i << ": s must be in [0, 1], got " << p.s;
            throw std::invalid_argument(msg.str());
        }
        for (int c = 0; c < 4; ++c) {
            if (!in_unit_interval(p.rgba[c])) {
                std::ostringstream msg;
                msg << "TransferFunction: point " << i << ": component "
                    << "rgba"[c] << " must be in [0, 1], got " << p.rgba[c];
                throw std::invalid_argument(msg.str());
            }
        }
    }
}

// The piecewise-linear RGBA of the sorted control points at s; end values hold outside.
// Where two points share an s, the later one holds from that s on (a step).
glm::dvec4 evaluate_points(const std::vector<ControlPoint>& points, double s) {
    auto upper = std::upper_bound(points.begin(), points.end(), s,
                                  [](double x, const ControlPoint& p) { return x < p.s; });
    if (upper == points.begin())
        return points.front().rgba;
    if (upper == points.end())
        return points.back().rgba;
    const ControlPoint& a = *(upper - 1);
    const ControlPoint& b = *upper;
    const double f = (s - a.s) / (b.s - a.s); // b.s > a.s: upper_bound skipped equal s
    return a.rgba + (b.rgba - a.rgba) * f;
}

} // namespace

TransferFunction::TransferFunction() : TransferFunction(preset("grayscale")) {}

TransferFunction::TransferFunction(std::vector<ControlPoint> points, double opacity_unit)
    : points_(std::move(points)), opacity_unit_(opacity_unit) {
    validate(points_, opacity_unit_);
    std::stable_sort(points_.begin(), points_.end(),
                     [](const ControlPoint& a, const ControlPoint& b) { return a.s < b.s; });
    table_.resize(kTableSize);
    for (int k = 0; k < kTableSize; ++k) {
        const double s = double(k) / double(kTableSize - 1);
        const glm::dvec4 rgba = evaluate_points(points_, s);
        const double alpha = std::min(rgba.a, kMaxAlpha);
        // -log1p(-alpha) = -ln(1 - alpha), accurate for small alpha.
        table_[k] = glm::dvec4(glm::dvec3(rgba), -std::log1p(-alpha) / opacity_unit_);
    }
    extinct_before_.assign(kTableSize + 1, 0);
    for (int k = 0; k < kTableSize; ++k)
        extinct_before_[k + 1] = extinct_before_[k] + (table_[k].a > 0.0 ? 1 : 0);
}

glm::dvec4 TransferFunction::sample(double s) const {
    assert(table_.size() == std::size_t(kTableSize) && "TransferFunction::sample(): no table");
    if (!(s > 0.0)) // also NaN
        return table_.front();
    if (s >= 1.0)
        return table_.back();
    const double x = s * double(kTableSize - 1);
    const int k = std::min(int(x), kTableSize - 2);
    const double f = x - double(k);
    return table_[k] + (table_[k + 1] - table_[k]) * f;
}

bool TransferFunction::any_extinction(double s0, double s1) const {
    assert(extinct_before_.size() == std::size_t(kTableSize) + 1 &&
           "TransferFunction::any_extinction(): no table");
    if (s1 < s0)
        std::swap(s0, s1);
    s0 = clamp01(s0);
    s1 = clamp01(s1);
    // The entries on both sides of s0 and of s1: every entry that interpolation in
    // [s0, s1] can touch.
    const int k0 = std::max(int(std::floor(s0 * double(kTableSize - 1))), 0);
    const int k1 = std::min(int(std::ceil(s1 * double(kTableSize - 1))), kTableSize - 1);
    return extinct_before_[k1 + 1] > extinct_before_[k0];
}

} // namespace volfuse
