// The plotting primitives of plot.hpp: known pixels of drawn rectangles, lines, dashed lines
// and glyphs (upright and turned), clipping at the image border, text metrics, and viridis.
#include <gtest/gtest.h>

#include <volfuse/plot.hpp>

namespace volfuse {
namespace {

const glm::vec4 kBlack(0.0f, 0.0f, 0.0f, 1.0f);
const glm::vec4 kRed(1.0f, 0.0f, 0.0f, 1.0f);

// The pixels of `image` equal to `color`.
int count(const Image& image, const glm::vec4& color) {
    int n = 0;
    for (const glm::vec4& p : image.pixels)
        n += p == color;
    return n;
}

TEST(Plot, FillRectCoversTheHalfOpenBoxAndClips) {
    Image image(10, 8, kBlack);
    fill_rect(image, 2, 3, 5, 7, kRed);
    EXPECT_EQ(count(image, kRed), 3 * 4);
    EXPECT_EQ(image.at(2, 3), kRed);
    EXPECT_EQ(image.at(4, 6), kRed);
    EXPECT_EQ(image.at(5, 6), kBlack); // x1 and y1 are excluded
    EXPECT_EQ(image.at(4, 7), kBlack);
    fill_rect(image, -5, -5, 1, 1, kRed); // only (0, 0) is inside
    EXPECT_EQ(count(image, kRed), 13);
    EXPECT_EQ(image.at(0, 0), kRed);
}

TEST(Plot, LinesIncludeBothEnds) {
    Image image(10, 10, kBlack);
    draw_line(image, {1, 2}, {8, 2}, kRed); // horizontal: 8 pixels
    EXPECT_EQ(count(image, kRed), 8);
    EXPECT_EQ(image.at(1, 2), kRed);
    EXPECT_EQ(image.at(8, 2), kRed);
    EXPECT_EQ(image.at(9, 2), kBlack);

    Image diagonal(10, 10, kBlack);
    draw_line(diagonal, {6, 6}, {0, 0}, kRed); // a 45-degree line: its 7 diagonal pixels
    EXPECT_EQ(count(diagonal, kRed), 7);
    for (int i = 0; i <= 6; ++i)
        EXPECT_EQ(diagonal.at(i, i), kRed) << i;

    Image steep(10, 10, kBlack);
    draw_line(steep, {2, 0}, {4, 8}, kRed); // one pixel a row, x stepping 0..2 across the rows
    EXPECT_EQ(count(steep, kRed), 9);
    EXPECT_EQ(steep.at(2, 0), kRed);
    EXPECT_EQ(steep.at(3, 4), kRed);
    EXPECT_EQ(steep.at(4, 8), kRed);

    Image clipped(4, 4, kBlack);
    draw_line(clipped, {-3, 1}, {10, 1}, kRed); // runs off both sides: the row inside only
    EXPECT_EQ(count(clipped, kRed), 4);
}

TEST(Plot, DashedLinesSkipTheGaps) {
    Image image(12, 3, kBlack);
    draw_dashed_line(image, {0, 1}, {11, 1}, kRed, 3, 2); // on 0-2, 5-7, 10-11
    const bool expected[12] = {1, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1, 1};
    for (int x = 0; x < 12; ++x)
        EXPECT_EQ(image.at(x, 1) == kRed, expected[x]) << x;
    EXPECT_EQ(count(image, kRed), 8);
}

TEST(Plot, GlyphBitmaps) {
    // 'T': the full top row, then the middle column down to the baseline.
    for (int c = 0; c < kGlyphWidth; ++c)
        EXPECT_TRUE(glyph_ink('T', c, 0)) << c;
    for (int r = 1; r < kGlyphAscent; ++r) {
        EXPECT_TRUE(glyph_ink('T', 2, r)) << r;
        EXPECT_FALSE(glyph_ink('T', 0, r)) << r;
    }
    EXPECT_FALSE(glyph_ink('T', 2, kGlyphAscent)); // nothing below the baseline
    EXPECT_TRUE(glyph_ink('g', 1, 8));             // 'g' descends
    EXPECT_TRUE(glyph_ink('1', 1, 1));
    EXPECT_FALSE(glyph_ink(' ', 2, 3));
    EXPECT_FALSE(glyph_ink('T', 5, 0));    // outside the glyph
    for (int r = 0; r < kGlyphHeight; ++r) // unknown characters are drawn as '?'
        for (int c = 0; c < kGlyphWidth; ++c)
            EXPECT_EQ(glyph_ink('\x01', c, r), glyph_ink('?', c, r));
}

TEST(Plot, TextMetrics) {
    EXPECT_EQ(text_width("", 2), 0);
    EXPECT_EQ(text_width("A", 1), 5);
    EXPECT_EQ(text_width("AB", 1), 11);
    EXPECT_EQ(text_width("AB", 2), 22);
    EXPECT_EQ(text_height(3), 27);
}

TEST(Plot, DrawsAGlyphScaled) {
    Image image(20, 24, kBlack);
    draw_text(image, 3, 4, "L", kRed, 2);
    // 'L': the left column (7 font pixels) and the bottom row (5), at 2x2 image pixels each.
    EXPECT_EQ(count(image, kRed), (7 + 5 - 1) * 4);
    EXPECT_EQ(image.at(3, 4), kRed);   // top of the stem
    EXPECT_EQ(image.at(4, 5), kRed);   // same font pixel
    EXPECT_EQ(image.at(5, 4), kBlack); // right of the stem
    EXPECT_EQ(image.at(11, 16), kRed); // right end of the foot: font (4, 6) at (3 + 8, 4 + 12)
    EXPECT_EQ(image.at(12, 17), kRed);
    EXPECT_EQ(image.at(13, 16), kBlack); // right of the foot
    EXPECT_EQ(image.at(12, 18), kBlack); // below the baseline
}

TEST(Plot, DrawsTurnedText) {
    // "L" turned a quarter counter-clockwise in the box at (2, 1), 9 across and 5 down:
    // its stem (font column 0) becomes the bottom row, its foot (font row 6) column 2 + 6.
    Image image(16, 10, kBlack);
    draw_text(image, 2, 1, "L", kRed, 1, TextDirection::Up);
    EXPECT_EQ(count(image, kRed), 11);
    for (int r = 0; r < kGlyphAscent; ++r)
        EXPECT_EQ(image.at(2 + r, 5), kRed) << r;
    for (int c = 0; c < kGlyphWidth; ++c)
        EXPECT_EQ(image.at(8, 5 - c), kRed) << c;
    EXPECT_EQ(image.at(2, 4), kBlack);
}

TEST(Plot, ViridisEndsAndMiddle) {
    const auto near = [](glm::vec4 a, glm::vec3 hex) {
        return glm::all(glm::lessThan(glm::abs(glm::vec3(a) - hex / 255.0f), glm::vec3(1e-5f)));
    };
    EXPECT_TRUE(near(viridis(0.0f), {0x44, 0x01, 0x54}));
    EXPECT_TRUE(near(viridis(0.5f), {0x21, 0x91, 0x8c}));
    EXPECT_TRUE(near(viridis(1.0f), {0xfd, 0xe7, 0x25}));
    EXPECT_TRUE(near(viridis(7.0f), {0xfd, 0xe7, 0x25}));  // clamped
    EXPECT_TRUE(near(viridis(-1.0f), {0x44, 0x01, 0x54})); // clamped
    EXPECT_EQ(viridis(0.3f).a, 1.0f);
    // Luminance rises monotonically (perceptual maps are read as brightness).
    float last = -1.0f;
    for (int i = 0; i <= 64; ++i) {
        const glm::vec4 c = viridis(float(i) / 64.0f);
        const float y = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
        EXPECT_GT(y, last) << i;
        last = y;
    }
}

} // namespace
} // namespace volfuse
