// A built-in 5x7 bitmap font for printable ASCII (32..126), so the renderer needs no font
// library. Each glyph cell is 6 x 8 font pixels (one column and one row of spacing).
#pragma once

#include <cstdint>
#include <string_view>

namespace swima::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;     // font pixels from one glyph to the next
inline constexpr int kGlyphLineHeight = 8;  // font pixels from one line to the next

// Whether font pixel (col 0..4, row 0..6, row 0 at the top) of `c` is lit. Characters
// outside 32..126 are drawn as '?'.
bool GlyphPixel(char c, int col, int row);

// Width in screen pixels of one line of `text` drawn at `scale` screen pixels per font pixel
// (no trailing spacing column).
int TextWidthPx(std::string_view text, int scale);

}  // namespace swima::render
