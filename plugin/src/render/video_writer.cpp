#include "castor/render/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <atomic>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "av_error.hpp"
#include "bounded_queue.hpp"
#include "castor/core/errors.hpp"
#include "castor/render/thread_cpu.hpp"
#include "stage_trace.hpp"

namespace castor::render {

using detail::avErrorText;

struct VideoWriter::Impl {
  std::string path, partial;
  int width = 0, height = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVPacket* packet = nullptr;
  bool header_written = false, closed = false;
  bool keep_partial = false;  // a write failed: what was written stays as <path>.partial

  [[noreturn]] void writeFailed(int av_error) {
    keep_partial = true;
    throw WriteError(partial, "the video", avErrorText(av_error));
  }

  // Slots are passed by index: a slot is in exactly one queue, or being filled or worked on.
  std::vector<std::vector<std::uint8_t>> rgba;
  std::vector<AVFrame*> yuv;
  detail::BoundedQueue<int> free_rgba{kQueueFrames}, full_rgba{kQueueFrames}, free_yuv{kQueueFrames}, full_yuv{kQueueFrames};
  int filling = -1;  // the rgba slot frameBuffer() handed out
  std::size_t committed = 0;
  std::thread converter, encoder;
  std::mutex error_mutex;
  std::exception_ptr error;  // the first error of either thread
  std::atomic<bool> failed{false};
  VideoStageTimes times;

  void drain(bool flushing);
  void convertLoop();
  void encodeLoop();
  void fail(std::exception_ptr e);
  void rethrowIfFailed();
  void stopThreads();
  void release();
};

void VideoWriter::Impl::fail(std::exception_ptr e) {
  {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = e;
  }
  failed = true;
  for (auto* q : {&free_rgba, &full_rgba, &free_yuv, &full_yuv}) q->close();
}

void VideoWriter::Impl::rethrowIfFailed() {
  if (!failed) return;
  std::lock_guard<std::mutex> lock(error_mutex);
  if (error) std::rethrow_exception(error);
  throw std::logic_error("VideoWriter: the pipeline was stopped");
}

void VideoWriter::Impl::convertLoop() {
  nameThisThread("castor-convert");
  try {
    std::int64_t pts = 0;
    const int src_stride[1] = {4 * width};
    while (auto slot = full_rgba.pop()) {
      if (failed) break;
      const auto out = free_yuv.pop();
      if (!out) break;
      AVFrame* f = yuv[static_cast<std::size_t>(*out)];
      const int r = av_frame_make_writable(f);
      if (r < 0) throw std::runtime_error("video frame: " + avErrorText(r));
      const std::uint8_t* src[1] = {rgba[static_cast<std::size_t>(*slot)].data()};
      detail::trace("convert_begin", static_cast<std::size_t>(pts));
      sws_scale(sws, src, src_stride, 0, height, f->data, f->linesize);
      detail::trace("convert_end", static_cast<std::size_t>(pts));
      f->pts = pts++;  // frames leave the queue in the order they entered
      free_rgba.push(*slot);
      full_yuv.push(*out);
    }
    full_yuv.close();  // end of the stream for the encoder
  } catch (...) {
    fail(std::current_exception());
  }
  times.convert_cpu_s = threadCpuSeconds();
}

void VideoWriter::Impl::encodeLoop() {
  nameThisThread("castor-encode");
  try {
    while (auto slot = full_yuv.pop()) {
      if (failed) break;
      detail::trace("encode_begin", static_cast<std::size_t>(yuv[static_cast<std::size_t>(*slot)]->pts));
      const int r = avcodec_send_frame(codec, yuv[static_cast<std::size_t>(*slot)]);
      if (r < 0) throw std::runtime_error("video encoder refused a frame: " + avErrorText(r));
      drain(false);
      detail::trace("encode_end", static_cast<std::size_t>(yuv[static_cast<std::size_t>(*slot)]->pts));
      free_yuv.push(*slot);
    }
    if (!failed) {
      const int r = avcodec_send_frame(codec, nullptr);
      if (r < 0) throw std::runtime_error("video encoder: " + avErrorText(r));
      drain(true);
    }
  } catch (...) {
    fail(std::current_exception());
  }
  times.encode_cpu_s = threadCpuSeconds();
}

void VideoWriter::Impl::stopThreads() {
  if (!converter.joinable() && !encoder.joinable()) return;
  full_rgba.close();
  if (converter.joinable()) converter.join();
  if (encoder.joinable()) encoder.join();
}

void VideoWriter::Impl::drain(bool flushing) {
  while (true) {
    const int r = avcodec_receive_packet(codec, packet);
    if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return;
    if (r < 0) throw std::runtime_error("video encoder failed: " + avErrorText(r));
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int w = av_interleaved_write_frame(format, packet);  // takes the packet's reference
    if (w < 0) writeFailed(w);
  }
}

void VideoWriter::Impl::release() {
  for (AVFrame*& f : yuv) av_frame_free(&f);
  yuv.clear();
  if (packet) av_packet_free(&packet);
  if (sws) sws_freeContext(sws);
  sws = nullptr;
  if (codec) avcodec_free_context(&codec);
  if (format) {
    if (format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    format = nullptr;
  }
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps, const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.partial = path + ".partial";
  m.width = width;
  m.height = height;
  if (width < 16 || height < 16 || width % 2 || height % 2)
    throw InputError(path, "size",
                     "a yuv420p video needs an even width and height of 16 or more, not " + std::to_string(width) + " x " +
                         std::to_string(height));
  if (fps < 1 || fps > 240) throw InputError(path, "fps", "frame rate must be 1 to 240, not " + std::to_string(fps));
  // x264 reports its settings at "info" level on stderr; keep the terminal for castor's own output.
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
  try {
    const AVOutputFormat* mp4 = av_guess_format("mp4", nullptr, nullptr);
    if (!mp4 || avformat_alloc_output_context2(&m.format, mp4, nullptr, m.partial.c_str()) < 0 || !m.format)
      throw std::runtime_error("libavformat has no MP4 muxer");
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (!h264) throw std::runtime_error("libavcodec has no libx264 encoder (Debian's libavcodec59 has it)");
    m.codec = avcodec_alloc_context3(h264);
    m.codec->width = width;
    m.codec->height = height;
    m.codec->time_base = AVRational{1, fps};
    m.codec->framerate = AVRational{fps, 1};
    m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    m.codec->gop_size = 2 * fps;
    m.codec->color_range = AVCOL_RANGE_MPEG;
    m.codec->colorspace = AVCOL_SPC_SMPTE170M;  // what swscale's default RGB->YUV matrix is (BT.601)
    if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(m.codec->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set(m.codec->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
    // Opened on a thread of its own so that x264's threads, created here, carry its name: the
    // encoder's CPU time can then be told apart from the renderer's (stageTimes()).
    int r = 0;
    std::thread([&] {
      nameThisThread("castor-x264");
      r = avcodec_open2(m.codec, h264, nullptr);
    }).join();
    if (r < 0) throw std::runtime_error("cannot open the H.264 encoder: " + avErrorText(r));
    m.stream = avformat_new_stream(m.format, nullptr);
    m.stream->time_base = m.codec->time_base;
    m.stream->avg_frame_rate = m.codec->framerate;
    avcodec_parameters_from_context(m.stream->codecpar, m.codec);
    r = avio_open(&m.format->pb, m.partial.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) {
      // A folder that is not there is a path the user gave; a folder that refuses the file (no
      // permission, /proc, a full disk) is a write that failed.
      const std::filesystem::path folder = std::filesystem::path(path).parent_path();
      if (!folder.empty() && !std::filesystem::is_directory(folder))
        throw InputError(path, "", "cannot write the video: the folder '" + folder.string() + "' does not exist");
      throw WriteError(m.partial, "the video", avErrorText(r));
    }
    r = avformat_write_header(m.format, nullptr);
    if (r < 0) throw WriteError(m.partial, "the video's MP4 header", avErrorText(r));
    m.header_written = true;
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_FAST_BILINEAR, nullptr, nullptr,
                           nullptr);
    if (!m.sws) throw std::runtime_error("swscale cannot convert RGBA to yuv420p");
    for (int k = 0; k < kQueueFrames; ++k) {
      AVFrame* f = av_frame_alloc();
      m.yuv.push_back(f);
      if (!f) throw std::runtime_error("cannot allocate the video frame");
      f->format = AV_PIX_FMT_YUV420P;
      f->width = width;
      f->height = height;
      if (av_frame_get_buffer(f, 0) < 0) throw std::runtime_error("cannot allocate the video frame");
      m.rgba.emplace_back(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
      m.free_rgba.push(k);
      m.free_yuv.push(k);
    }
    m.packet = av_packet_alloc();
    m.converter = std::thread([&m] { m.convertLoop(); });
    m.encoder = std::thread([&m] { m.encodeLoop(); });
  } catch (...) {
    m.release();
    std::error_code ec;
    std::filesystem::remove(m.partial, ec);
    throw;
  }
}

VideoWriter::~VideoWriter() {
  if (!impl_->closed) {
    impl_->fail(nullptr);  // stops both threads where they are
    impl_->stopThreads();
    impl_->release();
    std::error_code ec;
    if (!impl_->keep_partial) std::filesystem::remove(impl_->partial, ec);
  }
}

void VideoWriter::write(const ImageView& image) {
  Impl& m = *impl_;
  if (image.width != m.width || image.height != m.height)
    throw std::invalid_argument("VideoWriter: frame is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                                ", the video " + std::to_string(m.width) + " x " + std::to_string(m.height));
  std::memcpy(frameBuffer(), image.rgba, static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height) * 4);
  commitFrame();
}

std::uint8_t* VideoWriter::frameBuffer() {
  Impl& m = *impl_;
  if (m.closed) throw std::logic_error("VideoWriter: a frame after close");
  if (m.filling < 0) {
    m.rethrowIfFailed();
    detail::trace("slot_wait_begin", m.committed);
    const auto slot = m.free_rgba.pop();
    detail::trace("slot_wait_end", m.committed);
    if (!slot) {
      m.rethrowIfFailed();
      throw std::logic_error("VideoWriter: the pipeline has stopped");
    }
    m.filling = *slot;
  }
  return m.rgba[static_cast<std::size_t>(m.filling)].data();
}

void VideoWriter::commitFrame() {
  Impl& m = *impl_;
  if (m.filling < 0) throw std::logic_error("VideoWriter::commitFrame without frameBuffer()");
  const int slot = m.filling;
  m.filling = -1;
  if (!m.full_rgba.push(slot)) m.rethrowIfFailed();
  detail::trace("committed", m.committed);
  ++m.committed;
}

void VideoWriter::close() {
  Impl& m = *impl_;
  if (m.closed) return;
  m.stopThreads();
  m.rethrowIfFailed();
  // x264's threads end with the codec context: count their time now. Those it starts while
  // encoding inherit the encoder thread's name (that thread itself has ended: no double count).
  const auto cpu = threadCpuByName();
  for (const char* name : {"castor-x264", "castor-encode"})
    if (const auto it = cpu.find(name); it != cpu.end()) m.times.encode_cpu_s += it->second;
  const int t = av_write_trailer(m.format);
  if (t < 0) m.writeFailed(t);
  // The last buffered bytes go out when the file is closed: a full disk may show only here.
  const int c = avio_closep(&m.format->pb);
  if (c < 0) m.writeFailed(c);
  m.release();
  m.closed = true;
  std::error_code ec;
  std::filesystem::rename(m.partial, m.path, ec);
  if (ec) throw WriteError(m.path, "the video, renamed from '" + m.partial + "'", ec.message());
}

std::size_t VideoWriter::framesWritten() const { return impl_->committed; }
VideoStageTimes VideoWriter::stageTimes() const { return impl_->times; }
const std::string& VideoWriter::path() const { return impl_->path; }

}  // namespace castor::render
