// Tests plugin/src/app/render_run.cpp and the `castor render` command: a run folder becomes a
// video with duration x fps frames and PNG stills; bad input exits with status 2 and a message.
#include "castor/app/render_run.hpp"

#include <gtest/gtest.h>

#include "castor/core/errors.hpp"
#include "castor/io/csv_reader.hpp"
#include "media_probe.hpp"
#include "run_fixture.hpp"

using namespace castor;

TEST(RenderRun, VideoHasDurationTimesFpsFramesAndStillsAreWritten) {
  test::TempDir dir("renderrun");
  const std::string run = test::makeRun(dir, 1.5);
  app::RenderRunOptions o;
  o.width = 192;
  o.height = 144;
  o.fps = 20;
  o.camera = render::CameraMode::side;
  o.still_times_s = {0.25, 1.5};
  o.progress = false;
  const app::RenderRunResult r = app::renderRun(run, o);

  const io::CsvTable ref = io::readCsv(run + "/reference.csv");
  const double duration = ref.at(ref.numRows() - 1, 0) - ref.at(0, 0);
  const int expected = static_cast<int>(std::lround(duration * o.fps));
  EXPECT_EQ(expected, 30);
  EXPECT_EQ(r.video_path, run + "/video.mp4");
  EXPECT_EQ(r.frames, static_cast<std::size_t>(expected));
  const test::MediaInfo m = test::probeMedia(r.video_path);
  ASSERT_TRUE(m.opened);
  EXPECT_EQ(m.codec, "h264");
  EXPECT_EQ(m.pixel_format, "yuv420p");
  EXPECT_EQ(m.width, 192);
  EXPECT_EQ(m.height, 144);
  EXPECT_EQ(m.decoded_frames, expected);

  ASSERT_EQ(r.still_paths.size(), 2u);
  EXPECT_EQ(r.still_paths[0], run + "/video_t0.25s.png");
  for (const auto& p : r.still_paths) {
    const test::MediaInfo s = test::probeMedia(p);
    EXPECT_EQ(s.codec, "png");
    EXPECT_EQ(s.width, 192);
    EXPECT_EQ(s.height, 144);
  }
  EXPECT_EQ(app::videoFrameCount(40.0, 30), 1200u);
  EXPECT_EQ(app::videoFrameCount(0.0, 30), 1u);
}

TEST(RenderCommand, WritesTheVideoWhereAsked) {
  test::TempDir dir("cli");
  const std::string run = test::makeRun(dir, 0.5);
  const std::string out = (dir.path / "clip.mp4").string();
  const test::CommandResult r =
      test::runCommand("render " + run + " --width 128 --height 96 --fps 10 --camera top --out " + out + " --still 0.2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(test::probeMedia(out).decoded_frames, 5);
  EXPECT_TRUE(test::fs::exists(dir.path / "clip_t0.20s.png"));
}

TEST(RenderCommand, BadInputExitsWithStatus2AndSaysWhy) {
  test::TempDir dir("clibad");
  struct Case {
    std::string args, message;
  };
  const std::string run = test::makeRun(dir, 0.3);
  const std::string empty = (dir.path / "empty").string();
  test::fs::create_directories(empty);
  test::fs::copy(run + "/summary.json", empty + "/summary.json");
  test::writeText(empty + "/reference.csv", "t,x,y,z,roll,pitch,yaw,u,v,w,p,q,r\n");
  const std::vector<Case> cases = {
      {"render " + (dir.path / "missing").string(), "run folder does not exist"},
      {"render " + dir.str(), "no summary.json"},
      {"render " + empty, "no data"},
      {"render " + run + " --out " + (dir.path / "no_folder" / "v.mp4").string(), "does not exist"},
      {"render " + run + " --out /proc/castor_video.mp4", "cannot write"},
      {"render " + run + " --still 99", "outside the run"},
      {"render " + run + " --camera orbit", "unknown camera mode"},
      {"render " + run + " --width 101", "even width"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r = test::runCommand(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}
