// Drawing into an Image for plots and annotated pictures: filled rectangles, one-pixel lines
// (solid and dashed), text in a built-in bitmap font, and the viridis colour map.
//
// Coordinates are integer pixels of the Image, x to the right and y down from the top-left
// pixel (0, 0), as Image::at() indexes. Everything is clipped to the image; pixels are
// overwritten with the colour given (no blending), so the results are exact and testable.
//
// The font covers printable ASCII (32..126) in glyphs of 5 x 7 font pixels (capitals and
// digits) with 2 more rows below the baseline for descenders; each font pixel becomes a
// scale x scale square. Characters outside the font are drawn as '?'.
#pragma once

#include <glm/glm.hpp>
#include <string_view>

#include <volfuse/image.hpp>

namespace volfuse {

inline constexpr int kGlyphWidth = 5;   // font pixels of ink per glyph, across
inline constexpr int kGlyphAdvance = 6; // font pixels from one glyph to the next
inline constexpr int kGlyphAscent = 7;  // font pixels from the top of a capital to the baseline
inline constexpr int kGlyphHeight = 9;  // font pixels of a line of text, descenders included

// Whether glyph `c` has ink at font pixel (column, row), column 0..kGlyphWidth-1 from the
// left and row 0..kGlyphHeight-1 from the top; false outside the glyph.
bool glyph_ink(char c, int column, int row);

// Image pixels a line of text covers at `scale`: across (no gap after the last glyph; 0 for
// empty text) and down.
int text_width(std::string_view text, int scale);
int text_height(int scale);

enum class TextDirection {
    Right, // read left to right
    Up,    // turned a quarter counter-clockwise, read bottom to top (a y-axis title)
};

// Draws `text` so that it covers the box whose top-left pixel is (x, y): text_width() across
// and text_height() down for Right, text_height() across and text_width() down for Up.
void draw_text(Image& image, int x, int y, std::string_view text, const glm::vec4& color, int scale,
               TextDirection direction = TextDirection::Right);

// Fills the pixels x0 <= x < x1, y0 <= y < y1.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, const glm::vec4& color);

// The pixels of the line from `a` to `b`, both ends included (Bresenham).
void draw_line(Image& image, glm::ivec2 a, glm::ivec2 b, const glm::vec4& color);

// As draw_line, but only pixels i = 0, 1, ... along the line with i mod (dash + gap) < dash;
// dash >= 1, gap >= 0.
void draw_dashed_line(Image& image, glm::ivec2 a, glm::ivec2 b, const glm::vec4& color, int dash,
                      int gap);

// The viridis colour map at t in [0, 1] (clamped; NaN gives t = 0), alpha 1: dark blue-violet
// (#440154) through teal to yellow (#fde725), perceptually uniform, read as stored values.
glm::vec4 viridis(float t);

} // namespace volfuse
