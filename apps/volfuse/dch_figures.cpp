// The DCH, its ppAO groups and the two figures of `volfuse dch` (see dch_figures.hpp).
// The figures are drawn with plot.hpp's primitives at integer pixels; text scales with the
// image (font pixels of 2x2 image pixels from 360 rows up, else 1x1).
#include "dch_figures.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>

#include <volfuse/plot.hpp>

namespace volfuse::cli {

namespace {

const glm::vec4 kBlack(0.0f, 0.0f, 0.0f, 1.0f);
const glm::vec4 kWhite(1.0f, 1.0f, 1.0f, 1.0f);
const glm::vec4 kLightText(0.88f, 0.88f, 0.88f, 1.0f);
const glm::vec4 kInk(0.1f, 0.1f, 0.1f, 1.0f);
const glm::vec4 kOutline(0.55f, 0.55f, 0.55f, 1.0f);
const glm::vec4 kGrid(0.9f, 0.9f, 0.9f, 1.0f);
const glm::vec4 kThreshold(0.3f, 0.3f, 0.3f, 1.0f);
const glm::vec4 kBackgroundBar(0.72f, 0.72f, 0.72f, 1.0f);

glm::vec4 hex(std::uint32_t v) {
    return glm::vec4(float(v >> 16 & 0xff) / 255.0f, float(v >> 8 & 0xff) / 255.0f,
                     float(v & 0xff) / 255.0f, 1.0f);
}

// Group g's bar colour: a qualitative palette, repeating after eight groups.
glm::vec4 group_colour(std::size_t g) {
    static constexpr std::array<std::uint32_t, 8> kPalette = {
        0x4e79a7, 0xf28e2b, 0x59a14f, 0xe15759, 0xb07aa1, 0x9c755f, 0x76b7b2, 0xedc948};
    return hex(kPalette[g % kPalette.size()]);
}

int text_scale(int height) {
    return height >= 360 ? 2 : 1;
}

// "1,234,567".
std::string with_commas(std::uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0)
            out += ',';
        out += digits[i];
    }
    return out;
}

// A power of ten as a tick label: "1", "10", "100", "1k", ..., "100M", "1G".
std::string decade_label(int k) {
    static const char* const kSuffix[] = {"", "k", "M", "G", "T"};
    std::string label = "1" + std::string(std::size_t(k % 3), '0');
    return label + kSuffix[std::min(k / 3, 4)];
}

// Draws `text` with its left end at x and its capitals centred on row y.
void text_at_middle(Image& image, int x, int y, const std::string& text, const glm::vec4& colour,
                    int scale) {
    draw_text(image, x, y - kGlyphAscent * scale / 2, text, colour, scale);
}

void outline_rect(Image& image, int x0, int y0, int x1, int y1, const glm::vec4& colour) {
    draw_line(image, {x0, y0}, {x1 - 1, y0}, colour);
    draw_line(image, {x0, y1 - 1}, {x1 - 1, y1 - 1}, colour);
    draw_line(image, {x0, y0}, {x0, y1 - 1}, colour);
    draw_line(image, {x1 - 1, y0}, {x1 - 1, y1 - 1}, colour);
}

// The histogram's legend at (x, y), text scale 2: a table of the groups (depth range, pixels,
// share of the pixels with fragments) with their bar colours, then the threshold line.
void draw_legend(Image& image, int x, int y, const std::vector<std::uint64_t>& histogram,
                 const std::vector<DepthGroup>& groups, bool paging) {
    constexpr int s = 2, swatch = 14;
    const int th = text_height(s), row_h = th + 8, tx = x + swatch + 10;
    std::uint64_t covered = 0;
    for (const DepthGroup& g : groups)
        covered += g.pixels;
    // Columns of a fixed-width font: the range left-aligned, the numbers right-aligned.
    std::vector<std::array<std::string, 3>> rows = {{"0", with_commas(histogram[0]), "-"}};
    for (const DepthGroup& g : groups) {
        char share[16];
        std::snprintf(share, sizeof share, "%.1f%%",
                      covered ? 100.0 * double(g.pixels) / double(covered) : 0.0);
        rows.push_back({group_label(g), with_commas(g.pixels), share});
    }
    std::size_t w0 = 5, w1 = 6, w2 = 5; // at least the headers "depth", "pixels", "share"
    for (const auto& r : rows) {
        w0 = std::max(w0, r[0].size());
        w1 = std::max(w1, r[1].size());
        w2 = std::max(w2, r[2].size());
    }
    const auto line = [&](const std::string& a, const std::string& b, const std::string& c) {
        return a + std::string(w0 - a.size() + 2 + w1 - b.size(), ' ') + b +
               std::string(2 + w2 - c.size(), ' ') + c;
    };
    draw_text(image, x, y, "ppAO groups", kInk, s);
    y += row_h + 4;
    draw_text(image, tx, y, line("depth", "pixels", "share"), kThreshold, s);
    y += row_h;
    for (std::size_t i = 0; i < rows.size(); ++i, y += row_h) {
        const int mid = y + kGlyphAscent * s / 2;
        fill_rect(image, x, mid - swatch / 2, x + swatch, mid + swatch / 2,
                  i == 0 ? kBackgroundBar : group_colour(i - 1));
        draw_text(image, tx, y, line(rows[i][0], rows[i][1], rows[i][2]), kInk, s);
    }
    y += 10;
    const std::string beyond =
        group_label(groups.back()) + (paging ? ": in pages (ppDP)" : ": cut (no paging)");
    draw_text(image, tx, y, "share: of the pixels", kThreshold, s);
    draw_text(image, tx, y + th + 4, "with fragments", kThreshold, s);
    draw_text(image, tx, y + 2 * (th + 4) + 10, beyond, kThreshold, s);
    y += 3 * (th + 4) + 10;
    y += 10;
    draw_dashed_line(image, {x + swatch / 2, y - 2}, {x + swatch / 2, y + th}, kThreshold, 4, 3);
    draw_text(image, tx, y, "ppAO threshold", kInk, s);
    draw_text(image, tx, y + th + 4, "(render.abuffer.arrays)", kThreshold, s);
}

} // namespace

std::vector<std::uint64_t> depth_histogram(const std::vector<std::uint32_t>& depth) {
    const std::uint32_t top = depth.empty() ? 0 : *std::max_element(depth.begin(), depth.end());
    std::vector<std::uint64_t> histogram(std::size_t(top) + 1, 0);
    for (std::uint32_t d : depth)
        ++histogram[d];
    return histogram;
}

std::vector<DepthGroup> ppao_groups(const std::vector<std::uint64_t>& histogram,
                                    const ABufferSettings& settings) {
    assert(!settings.arrays.empty() && "ppao_groups(): no array sizes");
    const std::uint32_t max_depth = std::uint32_t(histogram.size() - 1);
    std::vector<DepthGroup> groups;
    std::uint32_t first = 1;
    for (int size : settings.arrays) {
        groups.push_back({first, std::uint32_t(size), 0, false});
        first = std::uint32_t(size) + 1;
    }
    groups.push_back({first, std::max(first, max_depth), 0, true});
    for (std::size_t d = 1; d < histogram.size(); ++d) {
        std::size_t g = 0;
        while (!groups[g].beyond && d > groups[g].last)
            ++g;
        groups[g].pixels += histogram[d];
    }
    return groups;
}

std::string group_label(const DepthGroup& group) {
    if (group.beyond)
        return std::to_string(group.first) + "+";
    if (group.first == group.last)
        return std::to_string(group.first);
    return std::to_string(group.first) + "-" + std::to_string(group.last);
}

int depth_panel_width(int height) {
    const int s = text_scale(height);
    const int bar = 8 * s + 14 * s + 7 * s + text_width("00000", s) + 8 * s;
    return std::max(bar, text_width("per pixel", s) + 16 * s);
}

Image depth_complexity_figure(const std::vector<std::uint32_t>& depth, int width, int height) {
    assert(depth.size() == std::size_t(width) * std::size_t(height) &&
           "depth_complexity_figure(): depth is not width x height");
    const std::uint32_t max_depth =
        depth.empty() ? 0 : *std::max_element(depth.begin(), depth.end());
    // Colours by log2 of the count: 1 fragment at viridis(0), `top` at viridis(1).
    const double top = std::max(2.0, double(max_depth));
    const auto t_of = [&](double d) { return float(std::log2(d) / std::log2(top)); };

    Image image(width + depth_panel_width(height), height, kBlack);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint32_t d = depth[std::size_t(y) * std::size_t(width) + std::size_t(x)];
            if (d > 0)
                image.at(x, y) = viridis(t_of(double(d)));
        }

    // The panel: a title (tall images), the bar from 1 up to the largest count, a black
    // swatch for 0 below it.
    const int s = text_scale(height), th = text_height(s), margin = 8 * s;
    const int x0 = width + margin, x1 = x0 + 14 * s, label_x = x1 + 7 * s;
    int bar_top = margin + kGlyphAscent * s / 2;
    if (height >= 160) {
        draw_text(image, x0, margin, "fragments", kLightText, s);
        draw_text(image, x0, margin + th + 2 * s, "per pixel", kLightText, s);
        bar_top = margin + 2 * (th + 2 * s) + 8 * s;
    }
    const int swatch_bottom = height - margin, swatch_top = swatch_bottom - 10 * s;
    const int bar_bottom = swatch_top - 8 * s;
    const int length = std::max(1, bar_bottom - bar_top);
    for (int y = bar_top; y <= bar_bottom; ++y)
        fill_rect(image, x0, y, x1, y + 1, viridis(float(bar_bottom - y) / float(length)));
    outline_rect(image, x0 - 1, bar_top - 1, x1 + 1, bar_bottom + 2, kOutline);
    outline_rect(image, x0 - 1, swatch_top - 1, x1 + 1, swatch_bottom + 1, kOutline);
    text_at_middle(image, label_x, (swatch_top + swatch_bottom) / 2, "0", kLightText, s);

    // Ticks at powers of two, every `stride` octaves so labels do not touch, and the top.
    const auto y_of = [&](double d) { return bar_bottom - int(std::lround(t_of(d) * length)); };
    const auto tick = [&](double d, const std::string& label) {
        const int y = y_of(d);
        draw_line(image, {x1 + 1, y}, {x1 + 4 * s, y}, kLightText);
        text_at_middle(image, label_x, y, label, kLightText, s);
    };
    const double octave = length / std::log2(top);
    const int stride = std::max(1, int(std::ceil((th + 2 * s) / octave)));
    const int y_top = y_of(top);
    for (int k = 0; std::ldexp(1.0, k) < top; k += stride)
        if (y_of(std::ldexp(1.0, k)) - y_top >= th + 2 * s)
            tick(std::ldexp(1.0, k), std::to_string(1u << k));
    tick(top, std::to_string(std::uint32_t(top)));
    return image;
}

Image histogram_figure(const std::vector<std::uint64_t>& histogram,
                       const std::vector<DepthGroup>& groups, const ABufferSettings& settings,
                       const std::string& title) {
    constexpr int s = 2;
    const int th = text_height(s);
    Image image(kHistogramWidth, kHistogramHeight, kWhite);
    draw_text(image, (kHistogramWidth - text_width(title, s)) / 2, 10, title, kInk, s);

    // The plot box [left, right) x [top, bottom]: y = pixels on log10 from 0.5 (so a bar of
    // one pixel shows) up to a power of ten; x = depth from -0.5 to the larger of the
    // deepest pixel and the largest threshold, plus 0.5, one bar per depth.
    const int left = 16 + th + 12 + text_width("100k", s) + 10,
              right = kHistogramWidth - kLegendWidth;
    const int top = 60, bottom = kHistogramHeight - 78;
    const std::uint64_t most = *std::max_element(histogram.begin(), histogram.end());
    const double y_lo = std::log10(0.5);
    const int decades =
        std::max(1, int(std::ceil(std::log10(double(std::max<std::uint64_t>(most, 1)) * 1.2))));
    const auto y_of = [&](double count) {
        return bottom - int(std::lround((std::log10(count) - y_lo) / (decades - y_lo) *
                                        double(bottom - top)));
    };
    const std::uint32_t max_depth = std::uint32_t(histogram.size() - 1);
    const double x_hi = std::max(double(max_depth), double(settings.arrays.back())) + 0.5;
    const auto x_of = [&](double depth) {
        return left + int(std::lround((depth + 0.5) / (x_hi + 0.5) * double(right - left)));
    };

    for (int k = 0; k <= decades; ++k) { // grid lines, decade labels, minor ticks
        const int y = y_of(std::pow(10.0, k));
        draw_line(image, {left, y}, {right - 1, y}, kGrid);
        const std::string label = decade_label(k);
        text_at_middle(image, left - 12 - text_width(label, s), y, label, kInk, s);
        draw_line(image, {left - 7, y}, {left - 1, y}, kInk);
        for (int m = 2; m <= 9 && k < decades; ++m) {
            const int ym = y_of(m * std::pow(10.0, k));
            draw_line(image, {left - 4, ym}, {left - 1, ym}, kInk);
        }
    }
    for (std::size_t d = 0; d < histogram.size(); ++d) { // the bars
        if (histogram[d] == 0)
            continue;
        int x0 = x_of(double(d) - 0.5), x1 = x_of(double(d) + 0.5);
        if (x1 - x0 >= 4)
            --x1; // a gap between wide bars
        x1 = std::max(x1, x0 + 1);
        std::size_t g = 0;
        while (d > 0 && !groups[g].beyond && d > groups[g].last)
            ++g;
        fill_rect(image, x0, y_of(double(histogram[d])), x1, bottom + 1,
                  d == 0 ? kBackgroundBar : group_colour(g));
    }
    int label_end = 0; // the ppAO thresholds, between depth a and a + 1, labels not touching
    for (int a : settings.arrays) {
        const int x = x_of(a + 0.5);
        draw_dashed_line(image, {x, top}, {x, bottom}, kThreshold, 8, 5);
        const std::string label = std::to_string(a);
        const int label_x = x - text_width(label, s) / 2;
        if (label_x < label_end + 2 * s)
            continue;
        draw_text(image, label_x, top - th - 4, label, kThreshold, s);
        label_end = label_x + text_width(label, s);
    }

    // Axes, depth ticks (1, 2 or 5 times a power of ten, at most ten steps) and titles.
    draw_line(image, {left - 1, top}, {left - 1, bottom}, kInk);
    draw_line(image, {left - 1, bottom + 1}, {right - 1, bottom + 1}, kInk);
    double step = 1.0;
    for (double base = 1.0; x_hi / step > 10.0; base *= 10.0)
        for (double m : {1.0, 2.0, 5.0})
            if (x_hi / step > 10.0)
                step = m * base;
    for (double d = 0.0; d <= x_hi; d += step) {
        const int x = x_of(d);
        draw_line(image, {x, bottom + 2}, {x, bottom + 7}, kInk);
        const std::string label = std::to_string(long(d));
        draw_text(image, x - text_width(label, s) / 2, bottom + 11, label, kInk, s);
    }
    const std::string x_title = "depth complexity (fragments per pixel)";
    draw_text(image, left + (right - left - text_width(x_title, s)) / 2, bottom + 20 + th, x_title,
              kInk, s);
    const std::string y_title = "pixels (log scale)";
    draw_text(image, 16, top + (bottom - top - text_width(y_title, s)) / 2, y_title, kInk, s,
              TextDirection::Up);

    draw_legend(image, right + 36, top, histogram, groups, settings.paging);
    return image;
}

} // namespace volfuse::cli
