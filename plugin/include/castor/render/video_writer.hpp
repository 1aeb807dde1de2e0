#pragma once
// Streams frames into an MP4 file, H.264 (libx264 through libavcodec), yuv420p, constant frame
// rate: one frame in, encoded and written, nothing kept. The file is written as "<path>.partial"
// and renamed to <path> by close(): an interrupted render never leaves a truncated video under
// the final name.

#include <memory>
#include <string>

#include "castor/render/image.hpp"

namespace castor::render {

struct VideoOptions {
  int crf = 20;                      // x264 constant quality: 0 lossless .. 51 worst; 18-23 look clean
  std::string preset = "veryfast";   // x264 speed/size trade-off; superfast here: 10 % faster, twice the size
};

class VideoWriter {
 public:
  /// width and height must be even (yuv420p halves the colour planes); fps 1..240. Throws
  /// InputError naming the path if it cannot be written, std::runtime_error if the encoder is
  /// missing from this libavcodec.
  VideoWriter(const std::string& path, int width, int height, int fps, const VideoOptions& options = {});
  /// Without close(): the partial file is removed.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// The frame must have the writer's size.
  void write(const ImageView& frame);
  /// Flushes the encoder, finishes the file and renames it into place.
  void close();
  std::size_t framesWritten() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace castor::render
