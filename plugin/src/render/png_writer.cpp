#include "castor/render/png_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
}

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "av_error.hpp"
#include "castor/core/errors.hpp"

namespace castor::render {

namespace {

struct PngEncoder {
  AVCodecContext* ctx = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  ~PngEncoder() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&ctx);
  }
};

}  // namespace

void writePng(const ImageView& image, const std::string& path) {
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (!codec) throw std::runtime_error("libavcodec has no PNG encoder");
  PngEncoder e;
  e.ctx = avcodec_alloc_context3(codec);
  e.ctx->width = image.width;
  e.ctx->height = image.height;
  e.ctx->pix_fmt = AV_PIX_FMT_RGB24;
  e.ctx->time_base = AVRational{1, 1};
  int r = avcodec_open2(e.ctx, codec, nullptr);
  if (r < 0) throw std::runtime_error("cannot open the PNG encoder: " + detail::avErrorText(r));
  e.frame = av_frame_alloc();
  e.frame->format = AV_PIX_FMT_RGB24;
  e.frame->width = image.width;
  e.frame->height = image.height;
  if (av_frame_get_buffer(e.frame, 0) < 0) throw std::runtime_error("cannot allocate a PNG frame");
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = image.rgba + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4;
    std::uint8_t* dst = e.frame->data[0] + static_cast<std::ptrdiff_t>(y) * e.frame->linesize[0];
    for (int x = 0; x < image.width; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 3);
  }
  e.packet = av_packet_alloc();
  if ((r = avcodec_send_frame(e.ctx, e.frame)) < 0 || (r = avcodec_receive_packet(e.ctx, e.packet)) < 0)
    throw std::runtime_error("PNG encoder failed: " + detail::avErrorText(r));

  const std::string partial = path + ".partial";
  std::FILE* f = std::fopen(partial.c_str(), "wb");
  if (!f) {
    const int err = errno;
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder))
      throw InputError(path, "", "cannot write the picture: the folder '" + folder.string() + "' does not exist");
    throw WriteError(partial, "the picture", std::strerror(err));
  }
  errno = 0;
  const bool ok =
      std::fwrite(e.packet->data, 1, static_cast<std::size_t>(e.packet->size), f) == static_cast<std::size_t>(e.packet->size) &&
      std::fflush(f) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw WriteError(partial, "a still picture", std::strerror(!ok ? (err ? err : EIO) : errno));
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) throw WriteError(path, "a still picture, renamed from '" + partial + "'", ec.message());
}

}  // namespace castor::render
