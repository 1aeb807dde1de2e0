#pragma once
// An 8-bit RGBA picture, top row first (the order of PNG files and video frames).

#include <array>
#include <cstdint>
#include <vector>

namespace castor::render {

/// A view of pixels owned by someone else (the renderer's frame buffer).
struct ImageView {
  int width = 0;
  int height = 0;
  const std::uint8_t* rgba = nullptr;  // width * height * 4 bytes, top row first

  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::uint8_t* p =
        rgba + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
};

/// An owned copy, for keeping a frame past the next render.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  explicit Image(const ImageView& v)
      : width(v.width),
        height(v.height),
        rgba(v.rgba, v.rgba + static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height) * 4) {}
  ImageView view() const { return {width, height, rgba.data()}; }
};

}  // namespace castor::render
