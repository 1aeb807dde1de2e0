#pragma once
// Streams frames into an MP4 file, H.264 (libx264 through libavcodec), yuv420p, constant frame
// rate. A pipeline: write() (or frameBuffer() + commitFrame()) queues the RGBA frame and returns;
// a converter thread turns it into YUV (swscale), an encoder thread feeds libx264 (which has
// threads of its own) and writes the packets. Bounded queues of kQueueFrames between the stages
// keep memory fixed and let the slowest stage set the pace; frames keep their order. The file
// is written as "<path>.partial" and renamed to <path> by close(): an interrupted render never
// leaves a truncated video under the final name.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "castor/render/image.hpp"

namespace castor::render {

struct VideoOptions {
  int crf = 20;                     // x264 constant quality: 0 lossless .. 51 worst; 18-23 look clean
  std::string preset = "veryfast";  // x264 speed/size trade-off: a faster preset, a larger file
};

/// CPU seconds each stage spent, known after close().
struct VideoStageTimes {
  double convert_cpu_s = 0.0;  // swscale, RGBA to yuv420p
  double encode_cpu_s = 0.0;   // libx264 (its own threads included) and the MP4 muxer
};

class VideoWriter {
 public:
  static constexpr int kQueueFrames = 3;  // frames waiting in each queue at most

  /// width and height must be even (yuv420p halves the colour planes); fps 1..240. Throws
  /// InputError naming the path if it cannot be written, std::runtime_error if the encoder is
  /// missing from this libavcodec.
  VideoWriter(const std::string& path, int width, int height, int fps, const VideoOptions& options = {});
  /// Without close(): the partial file is removed.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// The frame must have the writer's size. Copies it into the queue; waits while the queue is
  /// full. An error of the converter or encoder thread is thrown by the next call.
  void write(const ImageView& frame);
  /// The buffer of the next frame, width * height * 4 bytes of RGBA, top row first, to be filled
  /// in place (no copy) and then committed; waits while the queue is full.
  std::uint8_t* frameBuffer();
  void commitFrame();
  /// Waits for the queued frames, flushes the encoder, finishes the file and renames it into place.
  void close();
  /// Frames given so far (all of them encoded once close() returns).
  std::size_t framesWritten() const;
  VideoStageTimes stageTimes() const;
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace castor::render
