#pragma once
// The heads-up overlay's font: printable ASCII and the degree sign, rasterised once by FreeType
// into one 8-bit coverage texture, with the metrics to lay text out in pixels.

#include <cstdint>
#include <string>
#include <vector>

namespace castor::render::detail {

struct Glyph {
  int width = 0, height = 0;             // bitmap size, px
  int bearing_x = 0;                     // pen position to the bitmap's left edge, px
  int bearing_y = 0;                     // baseline to the bitmap's top edge, px (up is positive)
  int advance = 0;                       // pen advance, px
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
};

struct HudVertex {
  float x, y;  // pixels, origin top-left, y down
  float u, v;  // atlas coordinates; u < 0: solid colour (panels)
  std::uint8_t rgba[4];
};

class GlyphAtlas {
 public:
  /// InputError naming the font file if it is missing or not a font.
  GlyphAtlas(const std::string& font_path, int pixel_height);

  const Glyph& glyph(char32_t c) const;  // unknown characters draw as '?'
  int atlasWidth() const { return width_; }
  int atlasHeight() const { return height_; }
  const std::vector<std::uint8_t>& coverage() const { return pixels_; }
  int lineHeight() const { return line_height_; }
  int ascender() const { return ascender_; }

  /// Appends two triangles per visible character of UTF-8 `text`, pen starting at (x, baseline_y);
  /// returns the pen's x after the text.
  float appendText(float x, float baseline_y, const char* text, const std::uint8_t rgba[4], std::vector<HudVertex>& out) const;
  float textWidth(const char* text) const;

 private:
  std::vector<Glyph> glyphs_;  // index: code point 32..126, then the degree sign
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
  int line_height_ = 0, ascender_ = 0;
};

/// Two triangles covering a rectangle in a solid colour.
void appendRect(float x0, float y0, float x1, float y1, const std::uint8_t rgba[4], std::vector<HudVertex>& out);

}  // namespace castor::render::detail
