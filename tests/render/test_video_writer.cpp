// Tests plugin/src/render/video_writer.cpp and png_writer.cpp: the files decode (read back
// with libavformat) as H.264 yuv420p MP4 and PNG of the right size and frame count.
#include "castor/render/video_writer.hpp"

#include <gtest/gtest.h>

#include "castor/core/errors.hpp"
#include "castor/render/png_writer.hpp"
#include "media_probe.hpp"
#include "run_fixture.hpp"

using namespace castor;
using namespace castor::render;

namespace {

Image gradient(int w, int h, int phase) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w * h * 4));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[static_cast<std::size_t>((y * w + x) * 4)];
      p[0] = static_cast<std::uint8_t>((x + phase) & 255);
      p[1] = static_cast<std::uint8_t>((y * 2 + phase) & 255);
      p[2] = static_cast<std::uint8_t>((x ^ y) & 255);
      p[3] = 255;
    }
  return img;
}

}  // namespace

TEST(VideoWriter, WritesAnH264Yuv420pMp4WithEveryFrame) {
  test::TempDir dir("video");
  const std::string path = (dir.path / "clip.mp4").string();
  constexpr int kFrames = 37, kFps = 24, kW = 176, kH = 144;
  {
    VideoWriter v(path, kW, kH, kFps);
    EXPECT_FALSE(test::fs::exists(path)) << "the final name appears only on close()";
    for (int k = 0; k < kFrames; ++k) v.write(gradient(kW, kH, 3 * k).view());
    v.close();
    EXPECT_EQ(v.framesWritten(), static_cast<std::size_t>(kFrames));
  }
  const test::MediaInfo m = test::probeMedia(path);
  ASSERT_TRUE(m.opened);
  EXPECT_EQ(m.codec, "h264");
  EXPECT_EQ(m.pixel_format, "yuv420p");
  EXPECT_EQ(m.width, kW);
  EXPECT_EQ(m.height, kH);
  EXPECT_EQ(m.decoded_frames, kFrames);
  EXPECT_NEAR(m.frame_rate, kFps, 1e-6);
  EXPECT_FALSE(test::fs::exists(path + ".partial"));
}

// The pipeline's threads must neither drop, repeat nor reorder frames: uniform frames of
// distinct grey levels come back from the decoder in order, each at the luma BT.601 gives it.
TEST(VideoWriter, KeepsTheOrderAndCountOfFramesThroughItsThreads) {
  test::TempDir dir("order");
  const std::string path = (dir.path / "grey.mp4").string();
  constexpr int kFrames = 41, kW = 96, kH = 64;
  std::vector<int> grey;
  {
    VideoWriter v(path, kW, kH, 30);
    for (int k = 0; k < kFrames; ++k) {
      grey.push_back(37 + (k * 89) % 181);  // a permutation of levels: order matters
      std::uint8_t* buf = k % 2 ? v.frameBuffer() : nullptr;
      Image img;
      img.width = kW;
      img.height = kH;
      img.rgba.assign(static_cast<std::size_t>(kW * kH * 4), static_cast<std::uint8_t>(grey.back()));
      if (buf) {  // in place, half of the frames
        std::copy(img.rgba.begin(), img.rgba.end(), buf);
        v.commitFrame();
      } else {
        v.write(img.view());
      }
    }
    v.close();
    const VideoStageTimes t = v.stageTimes();
    EXPECT_GT(t.convert_cpu_s, 0.0);
    EXPECT_GT(t.encode_cpu_s, 0.0);
  }
  const test::MediaInfo m = test::probeMedia(path);
  ASSERT_EQ(m.decoded_frames, kFrames);
  ASSERT_EQ(m.mean_luma.size(), static_cast<std::size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k)
    EXPECT_NEAR(m.mean_luma[static_cast<std::size_t>(k)], 16.0 + 219.0 * grey[static_cast<std::size_t>(k)] / 255.0, 1.5)
        << "frame " << k;
}

TEST(VideoWriter, AbandonedVideoLeavesNoFile) {
  test::TempDir dir("abandon");
  const std::string path = (dir.path / "clip.mp4").string();
  {
    VideoWriter v(path, 64, 48, 30);
    v.write(gradient(64, 48, 0).view());
  }
  EXPECT_FALSE(test::fs::exists(path));
  EXPECT_FALSE(test::fs::exists(path + ".partial"));
}

TEST(VideoWriter, RejectsOddSizesAndUnwritablePaths) {
  test::TempDir dir("reject");
  EXPECT_THROW(VideoWriter((dir.path / "a.mp4").string(), 65, 48, 30), InputError);
  EXPECT_THROW(VideoWriter((dir.path / "a.mp4").string(), 64, 48, 0), InputError);
  try {
    VideoWriter v((dir.path / "no_such_folder" / "a.mp4").string(), 64, 48, 30);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos);
  }
  VideoWriter v((dir.path / "b.mp4").string(), 64, 48, 30);
  EXPECT_THROW(v.write(gradient(32, 48, 0).view()), std::invalid_argument);
  EXPECT_THROW(v.commitFrame(), std::logic_error);
  v.close();
  EXPECT_THROW(v.frameBuffer(), std::logic_error);
}

TEST(PngWriter, WritesAnRgbPictureOfTheImagesSize) {
  test::TempDir dir("png");
  const std::string path = (dir.path / "still.png").string();
  writePng(gradient(90, 70, 5).view(), path);
  const test::MediaInfo m = test::probeMedia(path);
  ASSERT_TRUE(m.opened);
  EXPECT_EQ(m.codec, "png");
  EXPECT_EQ(m.pixel_format, "rgb24");
  EXPECT_EQ(m.width, 90);
  EXPECT_EQ(m.height, 70);
  EXPECT_EQ(m.decoded_frames, 1);
  EXPECT_THROW(writePng(gradient(8, 8, 0).view(), (dir.path / "missing" / "x.png").string()), InputError);
}
