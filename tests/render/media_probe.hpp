#pragma once
// Test helper: what a video or picture file holds, read back with libavformat/libavcodec (an
// independent reader: the writers' own state is not consulted).

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <cstdint>
#include <string>
#include <vector>

namespace castor::test {

struct MediaInfo {
  bool opened = false;
  std::string codec;         // "h264", "png"
  std::string pixel_format;  // "yuv420p", "rgb24"
  int width = 0, height = 0;
  int decoded_frames = 0;         // frames the decoder actually produced
  double frame_rate = 0.0;        // average, frames per second
  std::vector<double> mean_luma;  // per decoded frame, in decoding order: the mean of its first plane
};

inline MediaInfo probeMedia(const std::string& path) {
  MediaInfo info;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return info;
  if (avformat_find_stream_info(fmt, nullptr) < 0) {
    avformat_close_input(&fmt);
    return info;
  }
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&fmt);
    return info;
  }
  const AVStream* st = fmt->streams[s];
  const AVCodec* dec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  avcodec_open2(ctx, dec, nullptr);
  info.opened = true;
  info.codec = avcodec_get_name(st->codecpar->codec_id);
  const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
  info.pixel_format = pf ? pf : "";
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  info.frame_rate = st->avg_frame_rate.den ? av_q2d(st->avg_frame_rate) : 0.0;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&]() {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      ++info.decoded_frames;
      double sum = 0.0;
      for (int y = 0; y < frame->height; ++y)
        for (int x = 0; x < frame->width; ++x) sum += frame->data[0][y * frame->linesize[0] + x];
      info.mean_luma.push_back(sum / (static_cast<double>(frame->width) * frame->height));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(ctx, pkt) == 0) receive();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return info;
}

/// An RGB picture file's first frame, rgb24 rows top first (empty if it cannot be read).
struct RgbPicture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

inline RgbPicture readRgbPicture(const std::string& path) {
  RgbPicture pic;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return pic;
  const int s =
      avformat_find_stream_info(fmt, nullptr) < 0 ? -1 : av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&fmt);
    return pic;
  }
  const AVCodec* dec = avcodec_find_decoder(fmt->streams[s]->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(dec);
  avcodec_parameters_to_context(ctx, fmt->streams[s]->codecpar);
  avcodec_open2(ctx, dec, nullptr);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  bool got = false;
  while (!got && av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(ctx, pkt) == 0 && avcodec_receive_frame(ctx, frame) == 0 &&
        frame->format == AV_PIX_FMT_RGB24) {
      pic.width = frame->width;
      pic.height = frame->height;
      for (int y = 0; y < frame->height; ++y)
        pic.rgb.insert(pic.rgb.end(), frame->data[0] + y * frame->linesize[0],
                       frame->data[0] + y * frame->linesize[0] + 3 * frame->width);
      got = true;
    }
    av_packet_unref(pkt);
  }
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return pic;
}

}  // namespace castor::test
