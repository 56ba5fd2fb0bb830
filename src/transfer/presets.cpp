// The named transfer-function presets (TransferFunction::preset). Each preset says
// which range of s it is made for; s comes from the volume's value window, so a
// preset is only as good as the window the scene gives it (docs/scene-format.md).
// Opacities are per `opacity_unit` world units (1 mm by default for medical data).
#include <array>
#include <stdexcept>
#include <string>

#include <volfuse/transfer_function.hpp>

namespace volfuse {
namespace {

// Shorthand for a control point: s, then r, g, b, alpha.
ControlPoint point(double s, double r, double g, double b, double a) {
    return ControlPoint{s, glm::dvec4(r, g, b, a)};
}

// CT presets assume the window maps Hounsfield units [-1000, 2000] to s in [0, 1]:
// s = (HU + 1000) / 3000, so air is s = 0, fat (-100 HU) s = 0.30, water (0 HU)
// s = 0.333, muscle and organs (40..80 HU) s = 0.35, cancellous bone (300 HU)
// s = 0.43, cortical bone (1000+ HU) s >= 0.67.

// Bone: everything below ~200 HU (s 0.40: air, fat, soft tissue, blood) is
// transparent; opacity rises through cancellous bone to dense cortical bone, which
// is nearly opaque within a few millimetres. Colour: ivory to white.
std::vector<ControlPoint> ct_bone() {
    return {point(0.000, 0.00, 0.00, 0.00, 0.00), point(0.400, 0.75, 0.55, 0.40, 0.00),
            point(0.470, 0.90, 0.78, 0.62, 0.25), point(0.670, 1.00, 0.96, 0.88, 0.80),
            point(1.000, 1.00, 1.00, 1.00, 0.95)};
}

// Soft tissue: air and lung (below -200 HU, s < 0.27) transparent; fat (s ~0.30)
// a faint yellow veil; water/fluid (s ~0.333) almost clear so fat and muscle
// separate; muscle and organs (s 0.34..0.37) red and semi-transparent; contrast-
// enhanced vessels (~200 HU, s 0.40) brighter; bone (s >= 0.45) a white frame that
// stays semi-transparent so the soft tissue behind it remains visible.
std::vector<ControlPoint> ct_soft_tissue() {
    return {point(0.000, 0.00, 0.00, 0.00, 0.000), point(0.270, 0.60, 0.40, 0.25, 0.000),
            point(0.300, 0.90, 0.75, 0.45, 0.020), point(0.330, 0.80, 0.40, 0.30, 0.005),
            point(0.350, 0.85, 0.30, 0.25, 0.080), point(0.370, 0.90, 0.35, 0.30, 0.100),
            point(0.400, 0.95, 0.60, 0.50, 0.120), point(0.450, 1.00, 0.95, 0.90, 0.200),
            point(1.000, 1.00, 1.00, 1.00, 0.300)};
}

// MRI brain, for a T1 uint8 head such as Colin27 (mricron ch2.nii.gz) with the
// window at the data range 0..255. Measured on ch2: background is exactly 0, CSF in
// the ventricles ~25..45 (s 0.10..0.18), grey matter ~70..95 (s 0.28..0.37), white
// matter ~100..118 (s 0.39..0.46), scalp fat and marrow 120..250 (s > 0.47).
// Background, CSF and skull (dark in T1) are transparent; grey matter is a faint
// rose veil, white matter a brighter, more opaque cream; the bright scalp fat above
// s 0.52 is transparent again so it does not hide the brain. Skin of grey-matter
// intensity cannot be told apart by a 1D TF and stays as faint as grey matter.
std::vector<ControlPoint> mri_brain() {
    return {point(0.000, 0.00, 0.00, 0.00, 0.000), point(0.180, 0.30, 0.20, 0.20, 0.000),
            point(0.280, 0.75, 0.50, 0.48, 0.020), point(0.370, 0.90, 0.72, 0.66, 0.040),
            point(0.440, 1.00, 0.95, 0.88, 0.080), point(0.480, 1.00, 0.95, 0.88, 0.060),
            point(0.520, 1.00, 0.90, 0.70, 0.000), point(1.000, 1.00, 0.90, 0.70, 0.000)};
}

// Grayscale: the neutral default for any data. Grey level s and opacity s per
// opacity_unit over the whole range, so the brightest values dominate and s = 0 is
// empty; scale the overall opacity with opacity_unit.
std::vector<ControlPoint> grayscale() {
    return {point(0.0, 0.0, 0.0, 0.0, 0.0), point(1.0, 1.0, 1.0, 1.0, 1.0)};
}

// Viridis, the perceptually uniform map of matplotlib, for scientific fields (whole
// range of s): its ten standard anchor colours (#440154 ... #FDE725) at s = k / 9.
// Opacity a ramp from 0 at s = 0 to 0.5 at s = 1 so high values stand out and low
// values do not hide them.
std::vector<ControlPoint> viridis() {
    constexpr std::array<unsigned, 10> kAnchors = {0x440154, 0x482878, 0x3E4A89, 0x31688E,
                                                   0x26828E, 0x1F9E89, 0x35B779, 0x6DCD59,
                                                   0xB4DE2C, 0xFDE725};
    std::vector<ControlPoint> points;
    for (std::size_t k = 0; k < kAnchors.size(); ++k) {
        const double s = double(k) / double(kAnchors.size() - 1);
        const unsigned c = kAnchors[k];
        points.push_back(point(s, double((c >> 16) & 0xFF) / 255.0, double((c >> 8) & 0xFF) / 255.0,
                               double(c & 0xFF) / 255.0, 0.5 * s));
    }
    return points;
}

struct Preset {
    const char* name;
    std::vector<ControlPoint> (*points)();
};

constexpr std::array<Preset, 5> kPresets = {{{"ct-bone", ct_bone},
                                             {"ct-soft-tissue", ct_soft_tissue},
                                             {"mri-brain", mri_brain},
                                             {"grayscale", grayscale},
                                             {"viridis", viridis}}};

} // namespace

TransferFunction TransferFunction::preset(std::string_view name, double opacity_unit) {
    for (const Preset& p : kPresets)
        if (name == p.name)
            return TransferFunction(p.points(), opacity_unit);
    std::string known;
    for (const Preset& p : kPresets)
        known += (known.empty() ? "" : ", ") + std::string(p.name);
    throw std::invalid_argument("unknown transfer function preset \"" + std::string(name) +
                                "\" (known: " + known + ")");
}

std::vector<std::string> TransferFunction::preset_names() {
    std::vector<std::string> names;
    for (const Preset& p : kPresets)
        names.emplace_back(p.name);
    return names;
}

} // namespace volfuse
