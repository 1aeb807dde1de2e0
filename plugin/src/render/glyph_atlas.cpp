#include "glyph_atlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"

namespace castor::render::detail {

namespace {

constexpr char32_t kFirst = 32, kLast = 126, kDegree = 0xB0;

int glyphIndex(char32_t c) {
  if (c >= kFirst && c <= kLast) return static_cast<int>(c - kFirst);
  if (c == kDegree) return static_cast<int>(kLast - kFirst + 1);
  return static_cast<int>('?' - kFirst);
}

// Decodes one UTF-8 sequence; malformed bytes come out as '?'.
char32_t nextCodePoint(const char*& s) {
  const auto b = static_cast<unsigned char>(*s++);
  if (b < 0x80) return b;
  int extra = (b & 0xE0) == 0xC0 ? 1 : (b & 0xF0) == 0xE0 ? 2 : (b & 0xF8) == 0xF0 ? 3 : -1;
  if (extra < 0) return '?';
  char32_t c = b & (0x3F >> extra);
  for (; extra > 0; --extra) {
    const auto n = static_cast<unsigned char>(*s);
    if ((n & 0xC0) != 0x80) return '?';
    c = (c << 6) | (n & 0x3F);
    ++s;
  }
  return c;
}

struct FreeTypeFace {
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  ~FreeTypeFace() {
    if (face) FT_Done_Face(face);
    if (lib) FT_Done_FreeType(lib);
  }
};

}  // namespace

GlyphAtlas::GlyphAtlas(const std::string& font_path, int pixel_height) {
  if (const std::string why = whyNotRegularFile(font_path); !why.empty())
    throw InputError(font_path, "", "font file " + why + " (Debian package fonts-dejavu-core)");
  FreeTypeFace ft;
  if (FT_Init_FreeType(&ft.lib)) throw std::runtime_error("FreeType cannot be initialised");
  if (FT_New_Face(ft.lib, font_path.c_str(), 0, &ft.face)) throw InputError(font_path, "", "not a font FreeType can read");
  FT_Set_Pixel_Sizes(ft.face, 0, static_cast<FT_UInt>(pixel_height));
  line_height_ = static_cast<int>(ft.face->size->metrics.height >> 6);
  ascender_ = static_cast<int>(ft.face->size->metrics.ascender >> 6);

  std::vector<char32_t> codes;
  for (char32_t c = kFirst; c <= kLast; ++c) codes.push_back(c);
  codes.push_back(kDegree);

  // Shelf packing into a fixed-width atlas, one pixel of padding so bilinear sampling stays clean.
  struct Bitmap {
    std::vector<std::uint8_t> pixels;
  };
  std::vector<Bitmap> bitmaps(codes.size());
  glyphs_.resize(codes.size());
  width_ = 512;
  int pen_x = 1, pen_y = 1, shelf = 0;
  std::vector<std::pair<int, int>> origin(codes.size());
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (FT_Load_Char(ft.face, codes[i], FT_LOAD_RENDER)) throw InputError(font_path, "", "cannot render a glyph");
    const FT_GlyphSlot g = ft.face->glyph;
    Glyph& gl = glyphs_[i];
    gl.width = static_cast<int>(g->bitmap.width);
    gl.height = static_cast<int>(g->bitmap.rows);
    gl.bearing_x = g->bitmap_left;
    gl.bearing_y = g->bitmap_top;
    gl.advance = static_cast<int>(g->advance.x >> 6);
    bitmaps[i].pixels.resize(static_cast<std::size_t>(gl.width * gl.height));
    for (int r = 0; r < gl.height; ++r)
      std::copy_n(g->bitmap.buffer + r * g->bitmap.pitch, gl.width, bitmaps[i].pixels.begin() + r * gl.width);
    if (pen_x + gl.width + 1 > width_) {
      pen_x = 1;
      pen_y += shelf + 1;
      shelf = 0;
    }
    origin[i] = {pen_x, pen_y};
    pen_x += gl.width + 1;
    shelf = std::max(shelf, gl.height);
  }
  height_ = 1;
  while (height_ < pen_y + shelf + 1) height_ *= 2;
  pixels_.assign(static_cast<std::size_t>(width_ * height_), 0);
  for (std::size_t i = 0; i < codes.size(); ++i) {
    Glyph& gl = glyphs_[i];
    const auto [ox, oy] = origin[i];
    for (int r = 0; r < gl.height; ++r)
      std::copy_n(bitmaps[i].pixels.begin() + r * gl.width, gl.width, pixels_.begin() + (oy + r) * width_ + ox);
    gl.u0 = static_cast<float>(ox) / width_;
    gl.v0 = static_cast<float>(oy) / height_;
    gl.u1 = static_cast<float>(ox + gl.width) / width_;
    gl.v1 = static_cast<float>(oy + gl.height) / height_;
  }
}

const Glyph& GlyphAtlas::glyph(char32_t c) const { return glyphs_[static_cast<std::size_t>(glyphIndex(c))]; }

float GlyphAtlas::appendText(float x, float baseline_y, const char* text, const std::uint8_t rgba[4],
                             std::vector<HudVertex>& out) const {
  for (const char* s = text; *s;) {
    const Glyph& g = glyph(nextCodePoint(s));
    if (g.width > 0 && g.height > 0) {
      // Glyph quads sit on whole pixels so the coverage texture is sampled texel for texel.
      const float x0 = x + g.bearing_x, y0 = baseline_y - g.bearing_y;
      const float x1 = x0 + g.width, y1 = y0 + g.height;
      const HudVertex a{x0, y0, g.u0, g.v0, {rgba[0], rgba[1], rgba[2], rgba[3]}};
      const HudVertex b{x1, y0, g.u1, g.v0, {rgba[0], rgba[1], rgba[2], rgba[3]}};
      const HudVertex c{x1, y1, g.u1, g.v1, {rgba[0], rgba[1], rgba[2], rgba[3]}};
      const HudVertex d{x0, y1, g.u0, g.v1, {rgba[0], rgba[1], rgba[2], rgba[3]}};
      out.insert(out.end(), {a, b, c, a, c, d});
    }
    x += static_cast<float>(g.advance);
  }
  return x;
}

float GlyphAtlas::textWidth(const char* text) const {
  float w = 0.0f;
  for (const char* s = text; *s;) w += static_cast<float>(glyph(nextCodePoint(s)).advance);
  return w;
}

void appendRect(float x0, float y0, float x1, float y1, const std::uint8_t rgba[4], std::vector<HudVertex>& out) {
  const HudVertex a{x0, y0, -1, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}};
  const HudVertex b{x1, y0, -1, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}};
  const HudVertex c{x1, y1, -1, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}};
  const HudVertex d{x0, y1, -1, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}};
  out.insert(out.end(), {a, b, c, a, c, d});
}

}  // namespace castor::render::detail
