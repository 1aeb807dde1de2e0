#pragma once
// Still pictures: an image to an 8-bit RGB PNG (libavcodec's PNG encoder), written through
// "<path>.partial" and a rename.

#include <string>

#include "castor/render/image.hpp"

namespace castor::render {

/// Throws InputError naming the path if it cannot be written.
void writePng(const ImageView& image, const std::string& path);

}  // namespace castor::render
