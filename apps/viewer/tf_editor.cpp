// The transfer-function editor (tf_editor.hpp).
#include "tf_editor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui.h>

#include <volfuse/transfer_function.hpp>

namespace volfuse::viewer {

namespace {

constexpr int kBins = 128;
constexpr float kPlotHeight = 140.0f;
constexpr float kPickRadius = 6.0f; // pixels

ImU32 colour_of(const glm::dvec4& rgba) {
    return ImGui::ColorConvertFloat4ToU32(
        ImVec4(float(rgba.r), float(rgba.g), float(rgba.b), 1.0f));
}

// The smallest of 0.01, 0.02, 0.05, ... 1 above the largest alpha (with some headroom).
double alpha_axis(const std::vector<ControlPoint>& points) {
    double top = 0.0;
    for (const ControlPoint& p : points)
        top = std::max(top, p.rgba.a);
    for (double m : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5})
        if (top * 1.1 <= m)
            return m;
    return 1.0;
}

glm::dvec4 interpolate(const std::vector<ControlPoint>& points, double s) {
    if (s <= points.front().s)
        return points.front().rgba;
    for (std::size_t i = 1; i < points.size(); ++i)
        if (s <= points[i].s) {
            const double t = (s - points[i - 1].s) / std::max(1e-12, points[i].s - points[i - 1].s);
            return points[i - 1].rgba + t * (points[i].rgba - points[i - 1].rgba);
        }
    return points.back().rgba;
}

struct EditorState {
    int selected = -1;
    bool dragging = false;
    double axis = 0.1; // alpha at the top of the plot, kept while dragging
};

} // namespace

bool transfer_function_editor(const char* id, VolumeEdit& edit, const Volume& volume,
                              Histogram& histogram) {
    static EditorState state; // one editor is open at a time
    bool changed = false;
    ImGui::PushID(id);

    // Presets and the window.
    if (ImGui::BeginCombo("preset", "choose...")) {
        for (const std::string& name : TransferFunction::preset_names())
            if (ImGui::Selectable(name.c_str())) {
                edit.points = TransferFunction::preset(name, edit.opacity_unit).points();
                state.selected = -1;
                changed = true;
            }
        ImGui::EndCombo();
    }
    float lo = float(edit.window_lo), hi = float(edit.window_hi);
    const float range = std::max(1e-6f, volume.max_value - volume.min_value);
    if (ImGui::DragFloatRange2("window", &lo, &hi, range / 300.0f, volume.min_value - range,
                               volume.max_value + range, "%.4g")) {
        edit.window_lo = lo;
        edit.window_hi = std::max(hi, lo + range * 1e-4f);
        changed = true;
    }
    float unit = float(edit.opacity_unit);
    if (ImGui::DragFloat("opacity unit", &unit, 0.01f, 1e-3f, 1e3f, "%.3g",
                         ImGuiSliderFlags_Logarithmic)) {
        edit.opacity_unit = std::max(1e-3f, unit);
        changed = true;
    }
    if (histogram.counts.empty() || histogram.lo != edit.window_lo ||
        histogram.hi != edit.window_hi) {
        histogram.lo = edit.window_lo;
        histogram.hi = edit.window_hi;
        histogram.counts = value_histogram(volume, edit.window_lo, edit.window_hi, kBins);
    }

    // The plot: histogram (log), opacity curve, points.
    const float width = ImGui::GetContentRegionAvail().x;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("plot", ImVec2(width, kPlotHeight),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(origin.x + width, origin.y + kPlotHeight);
    draw->AddRectFilled(origin, end, IM_COL32(25, 25, 28, 255));
    double top_count = 0.0;
    for (double c : histogram.counts)
        top_count = std::max(top_count, c);
    for (int b = 0; b < int(histogram.counts.size()); ++b) {
        const double h = top_count > 0
                             ? std::log1p(histogram.counts[std::size_t(b)]) / std::log1p(top_count)
                             : 0.0;
        const float x0 = origin.x + width * float(b) / kBins;
        const float x1 = origin.x + width * float(b + 1) / kBins;
        draw->AddRectFilled(ImVec2(x0, end.y - float(h) * kPlotHeight), ImVec2(x1, end.y),
                            IM_COL32(90, 90, 100, 255));
    }
    if (!state.dragging)
        state.axis = alpha_axis(edit.points);
    auto to_screen = [&](const ControlPoint& p) {
        return ImVec2(origin.x + float(p.s) * width,
                      end.y - float(std::min(1.0, p.rgba.a / state.axis)) * kPlotHeight);
    };
    for (std::size_t i = 1; i < edit.points.size(); ++i)
        draw->AddLine(to_screen(edit.points[i - 1]), to_screen(edit.points[i]),
                      IM_COL32(240, 240, 240, 255), 1.5f);
    for (std::size_t i = 0; i < edit.points.size(); ++i) {
        const ImVec2 c = to_screen(edit.points[i]);
        draw->AddCircleFilled(c, 4.5f, colour_of(edit.points[i].rgba));
        draw->AddCircle(c, 5.0f,
                        int(i) == state.selected ? IM_COL32(255, 220, 0, 255)
                                                 : IM_COL32(255, 255, 255, 255));
    }
    char label[64];
    std::snprintf(label, sizeof label, "alpha %.3g", state.axis);
    draw->AddText(ImVec2(origin.x + 4, origin.y + 2), IM_COL32(200, 200, 200, 255), label);

    // Interaction.
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    int near = -1;
    for (std::size_t i = 0; i < edit.points.size(); ++i) {
        const ImVec2 c = to_screen(edit.points[i]);
        if (std::hypot(c.x - mouse.x, c.y - mouse.y) <= kPickRadius)
            near = int(i);
    }
    const double s_at = std::clamp(double((mouse.x - origin.x) / width), 0.0, 1.0);
    const double a_at = std::clamp(double((end.y - mouse.y) / kPlotHeight), 0.0, 1.0) * state.axis;
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && near < 0) {
        ControlPoint p{s_at, interpolate(edit.points, s_at)};
        p.rgba.a = a_at;
        edit.points.push_back(p);
        std::stable_sort(edit.points.begin(), edit.points.end(),
                         [](const ControlPoint& a, const ControlPoint& b) { return a.s < b.s; });
        state.selected = int(std::find_if(edit.points.begin(), edit.points.end(),
                                          [&](const ControlPoint& q) { return q.s == s_at; }) -
                             edit.points.begin());
        changed = true;
    } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        state.selected = near;
        state.dragging = near >= 0;
    } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && near >= 0 &&
               edit.points.size() > 1) {
        edit.points.erase(edit.points.begin() + near);
        state.selected = -1;
        changed = true;
    }
    if (state.dragging && ImGui::IsMouseDown(ImGuiMouseButton_Left) && state.selected >= 0 &&
        state.selected < int(edit.points.size())) {
        const std::size_t i = std::size_t(state.selected);
        const double lo_s = i > 0 ? edit.points[i - 1].s : 0.0;
        const double hi_s = i + 1 < edit.points.size() ? edit.points[i + 1].s : 1.0;
        edit.points[i].s = std::clamp(s_at, lo_s, hi_s);
        edit.points[i].rgba.a = a_at;
        changed = true;
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left))
        state.dragging = false;

    // The colour strip.
    const float strip = 10.0f;
    const ImVec2 strip_origin = ImGui::GetCursorScreenPos();
    for (int x = 0; x < int(width); x += 2) {
        const glm::dvec4 c = interpolate(edit.points, double(x) / width);
        draw->AddRectFilled(ImVec2(strip_origin.x + float(x), strip_origin.y),
                            ImVec2(strip_origin.x + float(x) + 2.0f, strip_origin.y + strip),
                            colour_of(c));
    }
    ImGui::Dummy(ImVec2(width, strip));

    // The selected point.
    if (state.selected >= 0 && state.selected < int(edit.points.size())) {
        ControlPoint& p = edit.points[std::size_t(state.selected)];
        float rgb[3] = {float(p.rgba.r), float(p.rgba.g), float(p.rgba.b)};
        if (ImGui::ColorEdit3("colour", rgb)) {
            p.rgba = glm::dvec4(rgb[0], rgb[1], rgb[2], p.rgba.a);
            changed = true;
        }
        float values[2] = {float(p.s), float(p.rgba.a)};
        if (ImGui::DragFloat2("s, alpha", values, 0.002f, 0.0f, 1.0f, "%.4f")) {
            p.s = std::clamp(double(values[0]), 0.0, 1.0);
            p.rgba.a = std::clamp(double(values[1]), 0.0, 1.0);
            std::stable_sort(
                edit.points.begin(), edit.points.end(),
                [](const ControlPoint& a, const ControlPoint& b) { return a.s < b.s; });
            changed = true;
        }
    } else {
        ImGui::TextDisabled("click a point to edit it; double-click adds, right-click removes");
    }
    ImGui::PopID();
    return changed;
}

} // namespace volfuse::viewer
