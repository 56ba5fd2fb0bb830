// Transfer functions: s in [0, 1] -> colour and extinction (DESIGN.md §1).
//
// A transfer function is given by piecewise-linear RGBA control points, where
// alpha is the opacity of a slab `opacity_unit` world units thick. It is baked
// into a table of kTableSize entries; entry k sits at s = k / (kTableSize - 1)
// and holds (r, g, b, sigma) with sigma = -ln(1 - alpha) / opacity_unit in
// 1/world units (alpha clamped to kMaxAlpha). Every renderer, the CPU reference
// included, evaluates the TF as linear interpolation between table entries.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace volfuse {

struct ControlPoint {
    double s = 0.0;       // position in [0, 1]
    glm::dvec4 rgba{0.0}; // colour in [0, 1], alpha = opacity per opacity_unit
};

class TransferFunction {
public:
    static constexpr int kTableSize = 4096;
    static constexpr double kMaxAlpha = 1.0 - 1e-6;

    TransferFunction(); // grayscale ramp, opacity_unit 1
    // Points are sorted by s; outside the first/last point the end values hold.
    // Throws std::invalid_argument when empty, s outside [0,1], components outside [0,1]
    // or opacity_unit <= 0.
    TransferFunction(std::vector<ControlPoint> points, double opacity_unit);

    // Named presets: "ct-bone", "ct-soft-tissue", "mri-brain", "grayscale", "viridis".
    // Throws std::invalid_argument naming the known presets for an unknown name.
    static TransferFunction preset(std::string_view name, double opacity_unit = 1.0);
    static std::vector<std::string> preset_names();

    const std::vector<ControlPoint>& points() const { return points_; }
    double opacity_unit() const { return opacity_unit_; }

    // The baked table, kTableSize entries of (r, g, b, sigma).
    const std::vector<glm::dvec4>& table() const { return table_; }
    // Linear interpolation in the table at s (clamped to [0, 1]): (r, g, b, sigma).
    glm::dvec4 sample(double s) const;
    // Whether any table entry that interpolation in [s0, s1] can touch (s0 and s1 in
    // either order, clamped to [0, 1]) has sigma > 0; where not, every sample has zero
    // extinction (empty-space skipping). Constant time.
    bool any_extinction(double s0, double s1) const;

private:
    std::vector<ControlPoint> points_;
    double opacity_unit_ = 1.0;
    std::vector<glm::dvec4> table_;
    std::vector<int> extinct_before_; // entry k: the entries before k with sigma > 0
};

} // namespace volfuse
