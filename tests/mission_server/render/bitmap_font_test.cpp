#include "swima/render/bitmap_font.h"

#include <gtest/gtest.h>

#include <string>

namespace swima::render {
namespace {

std::string Picture(char c) {
  std::string out;
  for (int row = 0; row < kGlyphHeight; ++row) {
    for (int col = 0; col < kGlyphWidth; ++col) out += GlyphPixel(c, col, row) ? '#' : '.';
    out += '\n';
  }
  return out;
}

TEST(BitmapFont, DigitsLookRight) {
  EXPECT_EQ(Picture('1'),
            "..#..\n"
            ".##..\n"
            "..#..\n"
            "..#..\n"
            "..#..\n"
            "..#..\n"
            ".###.\n");
  EXPECT_EQ(Picture('0'),
            ".###.\n"
            "#...#\n"
            "#..##\n"
            "#.#.#\n"
            "##..#\n"
            "#...#\n"
            ".###.\n");
  EXPECT_EQ(Picture('t'),
            ".#...\n"
            ".#...\n"
            "###..\n"
            ".#...\n"
            ".#...\n"
            ".#..#\n"
            "..##.\n");
}

TEST(BitmapFont, EveryPrintableGlyphButSpaceHasPixels) {
  for (int c = 33; c <= 126; ++c) {
    int lit = 0;
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) lit += GlyphPixel(static_cast<char>(c), col, row);
    }
    EXPECT_GT(lit, 0) << "glyph " << static_cast<char>(c);
  }
  std::string blank;
  for (int row = 0; row < kGlyphHeight; ++row) blank += ".....\n";
  EXPECT_EQ(Picture(' '), blank);
}

TEST(BitmapFont, UnprintableIsQuestionMarkAndOutOfCellIsDark) {
  EXPECT_EQ(Picture('\x01'), Picture('?'));
  EXPECT_EQ(Picture(static_cast<char>(0xC3)), Picture('?'));
  EXPECT_FALSE(GlyphPixel('#', 5, 0));
  EXPECT_FALSE(GlyphPixel('#', 0, 7));
  EXPECT_FALSE(GlyphPixel('#', -1, 0));
}

TEST(BitmapFont, TextWidth) {
  EXPECT_EQ(TextWidthPx("", 2), 0);
  EXPECT_EQ(TextWidthPx("a", 1), 5);
  EXPECT_EQ(TextWidthPx("t = 1.0 s", 2), (9 * 6 - 1) * 2);
}

}  // namespace
}  // namespace swima::render
