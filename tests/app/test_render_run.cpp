// Tests plugin/src/app/render_run.cpp and the `castor render` command: a run folder becomes a
// video with duration x fps frames and PNG stills; bad input exits with status 2 and a message.
#include "castor/app/render_run.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "castor/core/errors.hpp"
#include "castor/io/csv_reader.hpp"
#include "castor/render/renderer.hpp"
#include "castor/render/run_data.hpp"
#include "render/media_probe.hpp"
#include "render/run_fixture.hpp"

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
  EXPECT_EQ(r.gl_description.rfind("egl: ", 0), 0u) << "auto takes EGL first: " << r.gl_description;
  // Every stage of the pipeline did work, and the stages' CPU fits in the wall time of the cores.
  EXPECT_GT(r.stages.draw_cpu_s, 0.0);
  EXPECT_GT(r.stages.raster_cpu_s, 0.0);
  EXPECT_GT(r.stages.convert_cpu_s, 0.0);
  EXPECT_GT(r.stages.encode_cpu_s, 0.0);
  EXPECT_GT(r.stages.wall_s, 0.0);
  EXPECT_LE(r.stages.wall_s, r.wall_s);
  EXPECT_LE(r.stages.cpu_s(), 1.05 * r.stages.wall_s * std::thread::hardware_concurrency() + 0.05);
  EXPECT_EQ(app::videoFrameCount(40.0, 30), 1200u);
  EXPECT_EQ(app::videoFrameCount(0.0, 30), 1u);
}

// The pipelined render writes the frames render() draws one at a time, in order: the decoded
// video of both backends matches frame by frame what the renderer draws for each frame's time.
TEST(RenderRun, EveryBackendEncodesTheFramesItDrawsInOrder) {
  test::TempDir dir("renderorder");
  const std::string run = test::makeRun(dir, 1.0);
  for (render::GlBackend gl : {render::GlBackend::egl, render::GlBackend::osmesa}) {
    app::RenderRunOptions o;
    o.width = 128;
    o.height = 96;
    o.fps = 12;
    o.gl = gl;
    o.progress = false;
    o.out_path = (dir.path / (std::string(render::glBackendName(gl)) + ".mp4")).string();
    const app::RenderRunResult r = app::renderRun(run, o);
    EXPECT_EQ(r.gl_description.rfind(std::string(render::glBackendName(gl)) + ": ", 0), 0u) << r.gl_description;
    const test::MediaInfo m = test::probeMedia(r.video_path);
    ASSERT_EQ(m.decoded_frames, 12);
    // The robot swims out of a still camera's picture frame by frame; a follow camera keeps the
    // picture near constant, so compare against the same frames rendered here.
    const render::RunData data = render::RunData::load(run);
    render::RenderOptions ro;
    ro.width = o.width;
    ro.height = o.height;
    ro.floor_z_m = data.floorHeight();
    ro.title = "run";
    ro.gl = gl;
    render::Renderer renderer(data.robot(), data.webs(), ro);
    for (std::size_t k = 0; k < 12; ++k) {
      const render::ImageView img = renderer.render(data.frameAt(data.beginTime() + static_cast<double>(k) / o.fps));
      double sum = 0.0;  // BT.601 luma of the RGB frame, as swscale computes it
      for (int i = 0; i < img.width * img.height; ++i)
        sum += 16.0 + (65.738 * img.rgba[4 * i] + 129.057 * img.rgba[4 * i + 1] + 25.064 * img.rgba[4 * i + 2]) / 256.0;
      EXPECT_NEAR(m.mean_luma[k], sum / (img.width * img.height), 1.0) << render::glBackendName(gl) << " frame " << k;
    }
  }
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
      {"render " + run + " --still 99", "outside the run"},
      {"render " + run + " --camera orbit", "unknown camera mode"},
      {"render " + run + " --width 101", "even width"},
      {"render " + run + " --gl vulkan", "expected egl, osmesa or auto, not 'vulkan'"},
      {"run " + std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml --gl egl --out " + (dir.path / "r").string(),
       "only used with --video"},
      {"run " + std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml --video --gl glx --out " + (dir.path / "r").string(),
       "--gl"},
      {"run " + std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml --video --set render.gl=glx --out " +
           (dir.path / "r").string(),
       "gl"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r = test::runCommand(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  // A folder that refuses the file is a write that failed (exit 4), not bad input.
  const test::CommandResult r = test::runCommand("render " + run + " --out /proc/castor_video.mp4");
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("cannot write '/proc/castor_video.mp4.partial' (the video)"), std::string::npos) << r.output;
}
