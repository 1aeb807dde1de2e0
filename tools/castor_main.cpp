// castor: the command line. Thin on purpose: it parses, calls the library, and reports.
//   castor run SCENE [--out DIR] [--set KEY=VALUE]... [--no-theory | --no-reference] [--figures]
//              [--video [--camera MODE] [--gl BACKEND] [--still T]...]
//   castor view SCENE [--set KEY=VALUE]... [--no-theory] [--camera MODE] [--speed S] [--pause-at T [--screenshot FILE]]
//   castor scenes
//   castor ablation SCENE... [--out FILE.md] [--set KEY=VALUE]...
//   castor trim SCENE [--set KEY=VALUE]... [--write FILE]
//   castor modes SCENE [--set KEY=VALUE]... [--out DIR] [--angle DEG] [--duration S]
//   castor sweep SPEC [--out DIR] [-j N] [--plan] [--shard I/N] [--collect] [--allow-long] [--engine local|slurm|dask ...]
//   castor render RUN_DIR [--width W --height H --fps F --camera MODE --out FILE] [--still T]...
//   castor validate [--out DIR] [--only CASE]... [--list] [--sensitivity]
//   castor check RUN_DIR
// The README's "Using castor" gives every option; python/tests/test_readme_synopsis.py holds
// the two together. Exit status: 0 done, 2 bad input (or the output folder is in use by another
// run), 3 the run diverged (trim: no ballast levels it), 4 a write failed (the system's reason is
// given), 5 --figures failed (the run is published), 6 some runs of a sweep failed, 130 interrupted
// (data kept in all cases but 4).

#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "castor/app/ablation.hpp"
#include "castor/app/check_run.hpp"
#include "castor/app/figures.hpp"
#include "castor/app/provenance.hpp"
#include "castor/app/run.hpp"
#include "castor/app/modes.hpp"
#include "castor/app/run_length.hpp"
#include "castor/app/trim.hpp"
#include "castor/app/sweep_command.hpp"
#include "castor/cfd/cfd_command.hpp"
#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/io/run_folder.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"
#include "castor/validation/command.hpp"  // castor validate
#if CASTOR_HAS_RENDER
#include "castor/app/live_view.hpp"
#include "castor/app/render_run.hpp"
#include "castor/app/run_session.hpp"
#include "keep_freed_heap.hpp"
#endif

namespace {

// The first SIGINT or SIGTERM asks the run to stop after the current step and write what it has;
// a second one ends the process at once (the default action), for a run that does not stop.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");
extern "C" void onSignal(int sig) {
  if (g_stop.exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

constexpr int kExitInput = 2;
constexpr int kExitDiverged = 3;
constexpr int kExitWriteFailed = 4;
constexpr int kExitFigures = 5;
constexpr int kExitInterrupted = 130;

struct VideoRequest {
  bool enabled = false;
  std::string camera;          // "" = the scene's [render] camera
  std::string gl;              // "" = the scene's [render] gl
  std::vector<double> stills;  // empty = the scene's [render] stills, else one at the settle time
};

// The stills a --video run writes: --still, else the scene's, else one at the settle time (the
// first instant the statistics count), checked against the run before it starts.
std::vector<double> videoStills(const castor::scene::Scene& sc, const VideoRequest& video) {
  std::vector<double> t = !video.stills.empty() ? video.stills : sc.render.still_times_s;
  if (t.empty()) t.push_back(sc.settle_time_s);
  for (double s : t)
    if (!(s >= 0.0 && s <= sc.duration_s))
      throw castor::InputError(sc.path, video.stills.empty() ? "render.stills" : "--still",
                               "t = " + castor::numberText(s) + " s is outside the run (0 to simulation.duration = " +
                                   castor::numberText(sc.duration_s) + " s)");
  return t;
}

#if CASTOR_HAS_RENDER
// What a render wrote, and its exit status; `interrupted_message` if a signal stopped it.
int reportRender(const castor::app::RenderRunResult& r, const char* interrupted_message) {
  for (const auto& s : r.still_paths) std::cout << "wrote " << s << "\n";
  if (r.interrupted) {
    std::cerr << "castor: " << interrupted_message << "\n";
    return kExitInterrupted;
  }
  // stdio and iostreams are synchronised (the default), so this keeps its place among the couts.
  if (!r.video_path.empty())
    std::printf("wrote %s (%zu frames, rendered in %.1f s, %.0f frames/s; OpenGL %s)\n", r.video_path.c_str(), r.frames, r.wall_s,
                r.stages.wall_s > 0.0 ? static_cast<double>(r.frames) / r.stages.wall_s : 0.0, r.gl_description.c_str());
  return 0;
}
#endif

#if CASTOR_HAS_RENDER
// Renders the finished run as [render] in the scene says (castor run --video): in its staging
// folder, under the run's lock, so the video is published with the data. Reports the files
// under the names they will have in the run folder.
castor::app::RenderRunResult renderStaged(const castor::scene::Scene& sc, const castor::io::StagedRun& stage,
                                          const VideoRequest& video) {
  namespace fs = std::filesystem;
  castor::app::RenderRunOptions o;
  o.folder_locked = true;
  o.title_dir = stage.dir();  // not the staging folder's name
  o.camera = castor::render::parseCameraMode(video.camera.empty() ? sc.render.camera : video.camera, "--camera");
  o.width = sc.render.width;
  o.height = sc.render.height;
  o.fps = sc.render.fps;
  o.still_times_s = videoStills(sc, video);
  o.gl = castor::render::parseGlBackend(video.gl.empty() ? sc.render.gl : video.gl, "--gl");
  o.stop = &g_stop;
  castor::tools::keepFreedHeapForRendering();
  castor::app::RenderRunResult r = castor::app::renderRun(stage.stagingDir(), o);
  auto published = [&](std::string& p) { p = (fs::path(stage.dir()) / fs::path(p).filename()).string(); };
  for (auto& p : r.still_paths) published(p);
  if (!r.video_path.empty()) published(r.video_path);
  return r;
}
#endif

int runCommand(const std::string& scene_path, const std::string& out_dir, const std::vector<std::string>& sets, bool with_theory,
               const VideoRequest& video, bool with_reference = true, bool figures = false, bool allow_long = false) {
  if (figures && !with_reference)
    throw castor::InputError("", "--figures", "with --no-reference: the figures draw the reference run");
  if (figures && castor::app::plotScriptPath().empty())
    throw castor::InputError("", "--figures",
                             "needs tools/plot_run.py, which is neither installed nor in the source tree castor was built from");
  if (!video.camera.empty() && !video.enabled) throw castor::InputError("", "--camera", "is only used with --video");
  if (!with_reference && !with_theory) throw castor::InputError("", "--no-reference", "with --no-theory leaves nothing to run");
  if (!with_reference && video.enabled)
    throw castor::InputError("", "--no-reference", "with --video: the video draws the reference run");
#if CASTOR_HAS_RENDER
  if (!video.camera.empty()) castor::render::parseCameraMode(video.camera, "--camera");  // checked before the run
  if (!video.gl.empty()) castor::render::parseGlBackend(video.gl, "--gl");
#else
  if (video.enabled) {
    std::cerr << "castor: this build has no renderer (CASTOR_BUILD_RENDER=OFF); --video is not available\n";
    return kExitInput;
  }
#endif
  if (!video.gl.empty() && !video.enabled) throw castor::InputError("", "--gl", "is only used with --video");
  if (!video.stills.empty() && !video.enabled) throw castor::InputError("", "--still", "is only used with --video");
  std::vector<castor::scene::Override> overrides;
  for (const auto& s : sets) overrides.push_back(castor::scene::parseOverride(s));
  const castor::scene::Scene sc = castor::scene::loadScene(scene_path, overrides);
  // Refused before anything is written, with or without the reference: a scene the reference
  // cannot step is bad input for every run of it.
  castor::reference::checkStepStability(sc);
  for (const auto& w : sc.robot.warnings) std::cerr << "castor: warning: " << w << "\n";
  if (const std::string note = castor::scene::defaultsNote(sc); !note.empty()) std::cerr << "castor: " << note << "\n";
  if (const std::string note = castor::scene::ignoredKeysNote(sc); !note.empty()) std::cerr << "castor: " << note << "\n";
  castor::app::checkControllerSource(sc, {});
  castor::app::checkTheoryStep(sc, with_reference && with_theory);
  castor::app::checkRunLength(sc, !with_reference, allow_long);
  if (video.enabled) videoStills(sc, video);  // a still outside the run is refused before it runs
  // A SIGINT that was ignored when castor started (a background job of a script, nohup) stays
  // ignored, as the shell meant; SIGTERM always stops the run cleanly.
  if (std::signal(SIGINT, onSignal) == SIG_IGN) std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, onSignal);
  // The folder is locked from here to the end, the video included; the run's files are written
  // to a staging folder in it and published together (io/run_folder.hpp).
  castor::io::StagedRun stage(out_dir, "castor run " + scene_path);
  castor::app::RunOptions opt;
  opt.out_dir = out_dir;
  opt.stop = &g_stop;
  opt.theory = with_theory;
  opt.reference = with_reference;
  opt.staged = &stage;
  opt.allow_long = allow_long;
  castor::app::RunResult r;
  std::string figures_error;
#if CASTOR_HAS_RENDER
  std::optional<castor::app::RenderRunResult> rendered;
#endif
  try {
    r = castor::app::runScene(sc, opt);
    // The figures go into the staged run like the video, and are published with it; first, since
    // the plotting script reads only a folder whose files are all in its summary, which the
    // video joins when the run is published.
    if (figures && r.status != castor::app::RunStatus::interrupted)
      figures_error = castor::app::writeFigures(stage.stagingDir(), stage.dir());
#if CASTOR_HAS_RENDER
    // The data up to a divergence is worth seeing too.
    if (video.enabled && r.status != castor::app::RunStatus::interrupted) rendered = renderStaged(sc, stage, video);
#endif
    stage.publish();
    std::cout << r.posture_table;
  } catch (const castor::WriteError& e) {
    std::cerr << "castor: " << e.what() << "; what was written so far is kept in " << stage.stagingDir() << " (the next run into "
              << out_dir << " clears it); the previous run there, if any, is untouched\n";
    return kExitWriteFailed;
  }
  if (!with_reference) {
    std::cout << "wrote " << out_dir << "/theory.csv and " << r.summary_path << "\n";
  } else if (with_theory && r.comparison_table.empty()) {
    std::cerr << "castor: " << scene_path << ": " << r.theory_message << "\n";
    std::cout << "wrote " << out_dir << "/reference.csv and " << r.summary_path << "\n";
  } else if (with_theory) {
    std::cout << r.comparison_table;
    if (!r.theory_message.empty()) std::cerr << "castor: " << scene_path << ": " << r.theory_message << "\n";
    std::cout << "wrote " << out_dir << "/reference.csv, " << out_dir << "/theory.csv and " << r.summary_path << "\n";
  } else {
    std::cout << "wrote " << out_dir << "/reference.csv and " << r.summary_path << "\n";
  }
  int render_status = 0;
#if CASTOR_HAS_RENDER
  if (rendered) render_status = reportRender(*rendered, "interrupted while rendering; no video written");
#endif
  if (!figures_error.empty()) {
    std::cerr << "castor: --figures: " << figures_error << "; the run's data is published in " << out_dir
              << " (make the figures with /usr/bin/python3 tools/plot_run.py " << out_dir << ")\n";
    if (r.status == castor::app::RunStatus::completed && render_status == 0) return kExitFigures;
  }
  switch (r.status) {
    case castor::app::RunStatus::completed: return render_status;
    case castor::app::RunStatus::diverged:
      std::cerr << "castor: " << scene_path << ": " << r.message << "; the data up to there is kept in " << out_dir << "\n";
      return kExitDiverged;
    case castor::app::RunStatus::interrupted:
      std::cerr << "castor: " << r.message << "; the data up to there is kept in " << out_dir << "\n";
      return kExitInterrupted;
  }
  return 0;
}

// ---- castor ablation -------------------------------------------------------------------------
int ablationCommand(const std::vector<std::string>& scene_paths, const std::string& out_file,
                    const std::vector<std::string>& sets) {
  std::vector<castor::scene::Override> overrides;
  for (const auto& s : sets) overrides.push_back(castor::scene::parseOverride(s));
  std::vector<castor::scene::Scene> scenes;
  for (const auto& p : scene_paths) {
    scenes.push_back(castor::scene::loadScene(p, overrides));
    castor::reference::checkStepStability(scenes.back());
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  const auto variants = castor::app::standardAblationVariants();
  std::vector<castor::app::AblationResult> results;
  for (const auto& sc : scenes) {
    std::cerr << "castor ablation: " << sc.path << ": reference and " << variants.size() << " theory variants\n";
    results.push_back(castor::app::runAblation(sc, variants, &g_stop));
    if (g_stop.load()) break;
  }
  const std::string md = castor::app::ablationMarkdown(results);
  std::cout << md;
  if (!out_file.empty()) {
    castor::io::writeFileAtomically(out_file, md);
    std::cout << "wrote " << out_file << "\n";
  }
  return g_stop.load() ? kExitInterrupted : 0;
}
// ---- end castor ablation ---------------------------------------------------------------------

// ---- castor trim -----------------------------------------------------------------------------
struct TrimArgs {
  std::string scene_path, write_file;
  std::vector<std::string> sets;
  std::string command;  // as typed, for the comment above the keys

  void addTo(CLI::App& app) {
    CLI::App* t = app.add_subcommand("trim",
                                     "find the ballast (mass and x) that makes the robot swim level: zero mean vertical speed "
                                     "and pitch after the settle time");
    t->add_option("scene", scene_path, "scene file (TOML) or a shipped scene's name (castor scenes)")->required();
    t->add_option("--set", sets, "override a scene key, e.g. --set fluid.density=1020 (repeatable)");
    t->add_option("--write", write_file, "also write a scene that extends SCENE with the ballast");
  }

  int run() {
    scene_path = castor::resolveSceneArgument(scene_path);
    std::vector<castor::scene::Override> overrides;
    for (const auto& s : sets) overrides.push_back(castor::scene::parseOverride(s));
    const castor::scene::Scene sc = castor::scene::loadScene(scene_path, overrides);
    castor::reference::checkStepStability(sc);
    for (const auto& w : sc.robot.warnings) std::cerr << "castor: warning: " << w << "\n";
    if (!write_file.empty()) {  // checked before the search, not after it
      const std::filesystem::path dir = std::filesystem::absolute(write_file).parent_path();
      if (!std::filesystem::is_directory(dir))
        throw castor::InputError(write_file, "--write",
                                 "its folder " + dir.string() + " does not exist; expected a file in an existing folder");
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    castor::app::TrimOptions o;
    o.stop = &g_stop;
    castor::app::TrimResult r;
    try {
      r = castor::app::trimScene(sc, o);
    } catch (const castor::app::TrimFailure& e) {
      std::cerr << "castor: trim: " << scene_path << ": " << e.what() << "\n";
      return g_stop.load() ? kExitInterrupted : kExitDiverged;
    }
    std::printf("iteration  simulator   mass kg      x m   mean w m/s  mean pitch deg\n");
    int i = 0;
    for (const auto& e : r.iterations)
      std::printf("%9d  %-9s %8.4f %8.5f   %+10.5f  %+14.4f\n", i++, e.reference ? "reference" : "theory", e.ballast.mass_kg,
                  e.ballast.position_B.x(), e.mean_vertical_speed_mps, e.mean_pitch_rad * 180.0 / M_PI);
    std::printf(
        "%d simulations; residual in the reference: mean vertical speed %+.5f m/s, mean pitch %+.4f deg "
        "(theory: %+.5f m/s, %+.4f deg)\n\nAdd to the scene:\n",
        r.simulations, r.reference.mean_vertical_speed_mps, r.reference.mean_pitch_rad * 180.0 / M_PI,
        r.theory.mean_vertical_speed_mps, r.theory.mean_pitch_rad * 180.0 / M_PI);
    std::cout << castor::app::ballastToml(r, command);
    if (!write_file.empty()) {
      castor::io::writeFileAtomically(write_file, castor::app::trimmedSceneText(scene_path, write_file, overrides, r, command));
      std::cout << "wrote " << write_file << "\n";
    }
    return 0;
  }
};
// ---- end castor trim -------------------------------------------------------------------------
// ---- castor scenes ---------------------------------------------------------------------------
// The shipped scenes, from castor's data folder (installed or the source tree): name, first line.
int scenesCommand() {
  const std::vector<castor::ShippedScene> scenes = castor::shippedScenes();
  std::cout << "castor's shipped scenes, in " << (std::filesystem::path(castor::dataDir()) / "scenes").string() << ":\n";
  std::size_t width = 0;
  for (const auto& s : scenes) width = std::max(width, s.name.size());
  for (const auto& s : scenes)
    std::cout << "  " << s.name << std::string(width + 2 - s.name.size(), ' ') << s.description << "\n";
  std::cout << "Give one by name or path: castor run alternate, castor run " << (scenes.empty() ? "SCENE" : scenes.front().path)
            << "\n";
  return 0;
}
// ---- end castor scenes -----------------------------------------------------------------------

// ---- castor modes ----------------------------------------------------------------------------
struct ModesArgs {
  std::string scene_path, out_dir;
  std::vector<std::string> sets;
  castor::app::ModesOptions options;

  void addTo(CLI::App& app) {
    CLI::App* m = app.add_subcommand("modes",
                                     "the robot's roll, pitch and yaw modes from free decays with the gait stopped at its mean "
                                     "joint angles, in both simulators; prints a markdown table");
    m->add_option("scene", scene_path, "scene file (TOML) or a shipped scene's name (castor scenes)")->required();
    m->add_option("--set", sets, "override a scene key, e.g. --set body.damping_linear=[0,1,1,0.05,0.14,0.16] (repeatable)");
    m->add_option("--out", out_dir, "also write DIR/modes.md and DIR/modes.json");
    m->add_option("--angle", options.angle_deg, "initial roll and pitch, degrees")
        ->capture_default_str()
        ->check(CLI::Range(0.1, 30.0));
    m->add_option("--duration", options.duration_s, "length of each decay, s")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 600.0));
  }

  int run() {
    scene_path = castor::resolveSceneArgument(scene_path);
    std::vector<castor::scene::Override> overrides;
    for (const auto& s : sets) overrides.push_back(castor::scene::parseOverride(s));
    const castor::scene::Scene sc = castor::scene::loadScene(scene_path, overrides);
    castor::reference::checkStepStability(sc);
    if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
    const castor::app::ModesReport r = castor::app::measureModes(sc, options);
    const std::string md = castor::app::modesMarkdown(r);
    std::cout << md;
    if (!out_dir.empty()) {
      castor::io::writeFileAtomically(out_dir + "/modes.md", md);
      castor::io::writeFileAtomically(out_dir + "/modes.json", castor::app::modesJson(r));
      std::cout << "wrote " << out_dir << "/modes.md and " << out_dir << "/modes.json\n";
    }
    return 0;
  }
};
// ---- end castor modes ------------------------------------------------------------------------
// ---- castor check (run folders) -------------------------------------------------------------
// Exit 0 the folder is one run, whole; 1 it is not (the files listed); 2 not a run folder.
int checkCommand(const std::string& dir) { return castor::app::checkRunFolder(dir, std::cout); }
// ---- end castor check -----------------------------------------------------------------------

// ---- castor render ------------------------------------------------------------------------
#if CASTOR_HAS_RENDER
struct RenderArgs {
  std::string run_dir;
  std::string camera = "follow";
  std::string gl = "auto";
  std::vector<double> stills;
  bool no_video = false, no_hud = false, no_forces = false;
  castor::app::RenderRunOptions options;

  void addTo(CLI::App& app) {
    CLI::App* r = app.add_subcommand("render", "render a run folder to an MP4 video (H.264) and PNG stills");
    r->add_option("run_dir", run_dir, "run folder written by castor run")->required();
    r->add_option("--out", options.out_path, "video file (default RUN_DIR/video.mp4); stills go next to it");
    r->add_option("--width", options.width, "pixels")->capture_default_str();
    r->add_option("--height", options.height, "pixels")->capture_default_str();
    r->add_option("--fps", options.fps, "frames per second")->capture_default_str();
    r->add_option("--camera", camera, "follow, side, top or fixed")->capture_default_str();
    r->add_option("--distance", options.camera_distance_m, "camera to body for follow, side, top, m")->capture_default_str();
    r->add_option("--still", stills, "also write a PNG at this time, s (repeatable)")->allow_extra_args(false);
    r->add_option("--msaa", options.msaa_samples, "multisample anti-aliasing samples (0 off, 4)")->capture_default_str();
    r->add_option("--crf", options.crf, "x264 quality, 0 (lossless) to 51")->capture_default_str();
    r->add_option("--gl", gl, "OpenGL context: egl, osmesa or auto (the first that works)")->capture_default_str();
    r->add_flag("--no-video", no_video, "write the stills only");
    r->add_flag("--no-hud", no_hud, "no heads-up overlay");
    r->add_flag("--no-forces", no_forces, "no foot-force arrows");
  }

  int run() {
    if (std::signal(SIGINT, onSignal) == SIG_IGN) std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, onSignal);
    options.camera = castor::render::parseCameraMode(camera, "--camera");
    options.gl = castor::render::parseGlBackend(gl, "--gl");
    options.still_times_s = stills;
    options.video = !no_video;
    options.hud = !no_hud;
    options.foot_forces = !no_forces;
    options.stop = &g_stop;
    if (!options.out_path.empty()) {  // as castor run --out does, the folder is made
      const std::filesystem::path dir = std::filesystem::absolute(options.out_path).parent_path();
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) throw castor::WriteError(dir.string(), "the folder for --out", ec.message());
    }
    castor::tools::keepFreedHeapForRendering();
    return reportRender(castor::app::renderRun(run_dir, options), "interrupted; no video written");
  }
};
#endif
// ---- end castor render --------------------------------------------------------------------

// ---- castor view ----------------------------------------------------------------------------
#if CASTOR_HAS_RENDER
// A live window on a scene's run: the reference drawn as it steps, the theory as its ghost.
struct ViewArgs {
  std::string scene_path;
  std::vector<std::string> sets;
  bool no_theory = false;
  std::string camera, gl = "auto";
  double distance_m = 1.3;
  castor::app::ViewRequest request;

  void addTo(CLI::App& app) {
    CLI::App* v = app.add_subcommand(
        "view", "watch a scene run in a window: the reference robot with the theory's ghost, orbit/pan/zoom, pause, step, speed");
    v->add_option("scene", scene_path, "scene file (TOML) or a shipped scene's name (castor scenes)")->required();
    v->add_option("--set", sets, "override a scene key, e.g. --set gait.frequency=1.2 (repeatable)");
    v->add_flag("--no-theory", no_theory, "the reference alone: no ghost");
    v->add_option("--width", request.picture.width, "window width, pixels")->capture_default_str();
    v->add_option("--height", request.picture.height, "window height, pixels")->capture_default_str();
    v->add_option("--camera", camera, "follow, side, top or fixed (default: the scene's [render] camera); drag to orbit");
    v->add_option("--distance", distance_m, "camera to body, m")->capture_default_str();
    v->add_option("--gl", gl, "the renderer's OpenGL context: egl, osmesa or auto")->capture_default_str();
    v->add_option("--speed", request.speed, "simulated seconds per second, 0.25 to 4 (+ and - in the window)")
        ->capture_default_str();
    v->add_flag("--paused", request.start_paused, "start paused (space runs, the right arrow steps)");
    v->add_option("--pause-at", request.pause_at_s, "run to this time, s, then pause");
    v->add_option("--screenshot", request.screenshot_path, "with --pause-at: write the window's picture there to this PNG");
    v->add_flag("--close", request.close_after_screenshot, "with --screenshot: close the window after writing it");
  }

  int run() {
    if (request.close_after_screenshot && request.screenshot_path.empty())
      throw castor::InputError("", "--close", "is only used with --screenshot");
    scene_path = castor::resolveSceneArgument(scene_path);
    std::vector<castor::scene::Override> overrides;
    for (const auto& s : sets) overrides.push_back(castor::scene::parseOverride(s));
    const castor::scene::Scene sc = castor::scene::loadScene(scene_path, overrides);
    castor::reference::checkStepStability(sc);
    for (const auto& w : sc.robot.warnings) std::cerr << "castor: warning: " << w << "\n";
    castor::app::checkControllerSource(sc, {});
    if (request.pause_at_s >= 0.0 && request.pause_at_s > sc.duration_s)
      throw castor::InputError("", "--pause-at",
                               "is after the scene's end (simulation.duration = " + std::to_string(sc.duration_s) + " s)");
    request.picture.camera = castor::app::liveCameraRig(
        sc, castor::render::parseCameraMode(camera.empty() ? sc.render.camera : camera, "--camera"), distance_m);
    request.picture.gl = castor::render::parseGlBackend(gl, "--gl");
    if (std::signal(SIGINT, onSignal) == SIG_IGN) std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, onSignal);
    castor::app::RunSession session(sc, !no_theory, "");
    castor::tools::keepFreedHeapForRendering();
    castor::app::viewSession(
        session, request,
        [&session](std::size_t n) {
          session.advance(n, &g_stop);
          return !g_stop.load();
        },
        [] { return !g_stop.load(); });
    if (g_stop.load()) {
      std::cerr << "castor: view: interrupted at t = " << session.reference().time() << " s\n";
      return kExitInterrupted;
    }
    return 0;
  }
};
#endif
// ---- end castor view ------------------------------------------------------------------------

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"castor: swimming posture dynamics of a beaver-like robot (Bullet reference vs. theory)"};
  app.require_subcommand(1);
  // ---- --version, exit statuses and examples in --help; bare `castor` prints the help ----
  app.set_version_flag("--version", castor::app::versionText(),
                       "print castor's version, commit, Bullet, compiler and build type");
  app.footer(
      "Exit status: 0 done, 1 internal error, 2 bad input (the message names the file, key and line) or the\n"
      "output folder is in use by another castor process, 3 the run diverged (data up to there kept; trim: no\n"
      "ballast levels the robot), 4 a write failed (disk full, file-size limit, no permission: the message gives\n"
      "the file and the system's reason), 5 --figures could not make the figures (the run is published),\n"
      "6 some runs of a sweep failed (castor sweep: each in runs/<id>/failed.json), 130 interrupted (clean\n"
      "stop, files complete).\n"
      "castor check: 0 consistent, 1 files that do not match, 2 not a run folder. castor validate: 1 a case failed.\n"
      "castor cfd: 2 also when OpenFOAM is not installed, 3 a case diverged (its log named), 1 a case failed.\n\n"
      "Examples:\n"
      "  castor run scenes/alternate.toml --out out/alternate --video\n"
      "  castor ablation scenes/alternate.toml scenes/synchronous.toml --out ablation.md\n\n"
      "castor SUBCOMMAND --help shows a subcommand's options.");
  app.name("castor");
  // ---- end --version ----
  // Past a file-size limit (ulimit -f) a write fails with "File too large" and castor says so,
  // instead of the process being killed by SIGXFSZ without a word.
  std::signal(SIGXFSZ, SIG_IGN);

  std::string scene_path, out_dir = "out";
  std::vector<std::string> sets;
  bool no_theory = false;
  CLI::App* run =
      app.add_subcommand("run", "run a scene (reference and theory) and write reference.csv, theory.csv and summary.json");
  run->add_option("scene", scene_path, "scene file (TOML) or a shipped scene's name (castor scenes)")->required();
  run->add_option("--out", out_dir, "output folder")->capture_default_str();
  run->add_option("--set", sets, "override a scene key, e.g. --set gait.frequency=1.2 (repeatable)");
  run->add_flag("--no-theory", no_theory, "run the reference only: no theory.csv, no comparison");
  bool no_reference = false;
  run->add_flag("--no-reference", no_reference, "run the theory only: no reference.csv, no comparison");
  bool figures = false;
  run->add_flag("--figures", figures,
                "write the run's figures (posture.png, posture_error.png, joint_torques.png, sensors.png, commands.png) with "
                "tools/plot_run.py");
  VideoRequest video;
  run->add_flag("--video", video.enabled, "render the run to RUN_DIR/video.mp4 when it is done ([render] in the scene)");
  run->add_option("--camera", video.camera, "with --video: follow, side, top or fixed (default: the scene's [render] camera)");
  run->add_option("--gl", video.gl, "with --video: egl, osmesa or auto (default: the scene's [render] gl)");
  run->add_option("--still", video.stills,
                  "with --video: a PNG still at this time, s (repeatable; default: the scene's [render] stills, else one at "
                  "the settle time)")
      ->allow_extra_args(false);
  bool allow_long = false;
  run->add_flag("--allow-long", allow_long, "allow a run of more than 10^8 steps (refused otherwise: it could run for hours)");

  // ---- castor ablation ----
  std::vector<std::string> ablation_scenes, ablation_sets;
  std::string ablation_out;
  CLI::App* ablation = app.add_subcommand(
      "ablation",
      "switch the theory's simplifications on one at a time against one reference run per scene; prints a markdown table");
  ablation->add_option("scenes", ablation_scenes, "scene files (TOML), e.g. scenes/alternate.toml scenes/synchronous.toml")
      ->required();
  ablation->add_option("--out", ablation_out, "also write the markdown table to this file");
  ablation->add_option("--set", ablation_sets, "override a scene key in every scene (repeatable)");
  // ---- end castor ablation ----
  TrimArgs trim_args;  // castor trim
  trim_args.addTo(app);
  ModesArgs modes_args;  // castor modes
  modes_args.addTo(app);
  for (int i = 0; i < argc; ++i) trim_args.command += (i ? " " : "") + std::string(i ? argv[i] : "castor");
  // ---- castor validate: the reference against closed forms, MuJoCo and published data ----
  castor::validation::ValidateOptions validate_options;
  CLI::App* validate = app.add_subcommand(
      "validate", "run the validation cases (reference vs values computed without castor's laws); exit 1 if one fails");
  validate->add_option("--out", validate_options.out_dir, "folder for validation.json, validation.md and the cases' scenes")
      ->capture_default_str();
  validate->add_option("--only", validate_options.only, "run only this case (repeatable; --list names them)");
  validate->add_option("--root", validate_options.root,
                       "the folder holding scenes/ and data/ (default: castor's own, installed or the source tree)");
  validate->add_flag("--list", validate_options.list, "list the cases and exit");
  validate->add_flag("--sensitivity", validate_options.sensitivity,
                     "instead: scale each uncertain input by 0.5 and 1.5 and print how the shipped scenes' amplitudes move");
  // ---- end castor validate ----
  CLI::App* scenes = app.add_subcommand("scenes", "list the shipped scenes (castor run takes their names) and where they are");
  // ---- castor check (run folders) ----
  std::string check_dir;
  CLI::App* check =
      app.add_subcommand("check",
                         "verify a run folder: every file is the run's, whole (size and SHA-256 recorded in summary.json); "
                         "exit 0 consistent, 1 not (each file listed), 2 not a run folder");
  check->add_option("run_dir", check_dir, "run folder written by castor run")->required();
  // ---- end castor check ----
  // ---- castor sweep ----
  castor::app::SweepArgs sweep_args;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run a sweep file's runs (a grid and/or a sampled design over scene keys) and write DIR/results.csv");
  sweep->add_option("spec", sweep_args.spec_path, "sweep file (TOML), e.g. sweeps/gait_map.toml")->required();
  sweep->add_option("--out", sweep_args.out_dir, "output folder (default out/sweeps/<sweep file's name>)");
  sweep->add_option("-j,--jobs", sweep_args.jobs, "runs at once (default: the number of cores)");
  sweep->add_flag("--plan", sweep_args.plan, "print the runs (id and command line) after validating them all; run nothing");
  sweep->add_option("--shard", sweep_args.shard,
                    "run only shard I of N (0 <= I < N), e.g. 3/8; in a Slurm array, $SLURM_ARRAY_TASK_ID/N with N written out "
                    "(--engine slurm does this)");
  sweep->add_flag("--collect", sweep_args.collect, "rebuild DIR/results.csv from the run folders");
  sweep->add_option("--run", sweep_args.only_runs,
                    "run only this run id (repeatable; no results table: the Dask helper's tasks)");
  sweep->add_option("--run-index", sweep_args.run_index,
                    "with one --run: its place in --plan's list (from 0), so that only its scene is loaded");
  sweep->add_option("--engine", sweep_args.engine, "local (default), slurm (a job array of shards) or dask")
      ->capture_default_str();
  sweep->add_option("--shards", sweep_args.shards, "slurm: number of shards (default: one per 100 runs)");
  sweep->add_option("--max-running", sweep_args.max_running, "slurm: at most this many shards at once");
  sweep->add_option("--sbatch-arg", sweep_args.sbatch_args, "slurm: pass this argument to sbatch (repeatable)")
      ->allow_extra_args(false);
  sweep->add_option("--scheduler", sweep_args.scheduler, "dask: the scheduler's address, e.g. tcp://10.0.0.1:8786");
  sweep->add_flag("--allow-long", sweep_args.allow_long, "allow runs of more than 10^8 steps each");
  // ---- end castor sweep ----
  // ---- castor cfd ----
  castor::cfd::CfdArgs cfd_args;
  CLI::App* cfd = app.add_subcommand(
      "cfd",
      "run a CFD study file's OpenFOAM cases (the hull, or a sphere or plate to validate against) and write DIR/cfd.md, "
      "cfd.json, the figures and the hull's coefficients; exit 3 if a case diverged");
  cfd->add_option("study", cfd_args.study_path, "study file (TOML), e.g. data/cfd/studies/validation.toml")->required();
  cfd->add_option("--out", cfd_args.out_dir, "output folder (default out/cfd/<study file's name>)");
  cfd->add_option("-j,--jobs", cfd_args.jobs, "cases at once, each an OpenFOAM process (default: the number of cores)");
  cfd->add_flag("--plan", cfd_args.plan, "print the cases (id and description); run nothing");
  cfd->add_option("--shard", cfd_args.shard, "run only shard I of N (0 <= I < N) of the cases; no report");
  cfd->add_flag("--collect", cfd_args.collect, "write the report from the case folders; run nothing");
  cfd->add_option("--run", cfd_args.only_cases, "run only this case id (repeatable; no report: the Dask helper's tasks)");
  cfd->add_option("--engine", cfd_args.engine, "local (default), slurm (a job array of shards) or dask")->capture_default_str();
  cfd->add_option("--shards", cfd_args.shards, "slurm: number of shards (default: one per 100 cases)");
  cfd->add_option("--max-running", cfd_args.max_running, "slurm: at most this many shards at once");
  cfd->add_option("--sbatch-arg", cfd_args.sbatch_args, "slurm: pass this argument to sbatch (repeatable)")
      ->allow_extra_args(false);
  cfd->add_option("--scheduler", cfd_args.scheduler, "dask: the scheduler's address, e.g. tcp://10.0.0.1:8786");
  for (int i = 0; i < argc; ++i) cfd_args.command_line += (i ? " " : "") + std::string(i ? argv[i] : "castor");
    // ---- end castor cfd ----
#if CASTOR_HAS_RENDER
  RenderArgs render_args;  // castor render
  render_args.addTo(app);
  ViewArgs view_args;  // castor view
  view_args.addTo(app);
#endif

  // Each subcommand's help ends with its own exit statuses, not the whole list again.
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    const std::string name = sub->get_name();
    if (name == "check")
      sub->footer("Exit status: 0 consistent, 1 files that do not match (each listed), 2 not a run folder.");
    else if (name == "validate")
      sub->footer("Exit status: 0 every case passes, 1 a case failed, 2 bad input.");
    else if (name == "sweep")
      sub->footer(
          "Exit status: 0 every run has its result, 2 bad input (or the folder is in use), 4 a write failed, 6 some runs "
          "failed, 130 interrupted; castor --help says more.");
    else if (name == "scenes")
      sub->footer("Exit status: 0, or 2 if castor's data folder is not found (set CASTOR_DATA_DIR).");
    else
      sub->footer(
          "Exit status: 0 done, 2 bad input, 3 diverged, 4 a write failed, 5 --figures failed, 130 interrupted; "
          "castor --help says more.");
  }
  if (argc == 1) {  // bare `castor`: the help, as --help prints it
    std::cout << app.help();
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitInput;
  }
  try {
    if (*run)
      return runCommand(castor::resolveSceneArgument(scene_path), out_dir, sets, !no_theory, video, !no_reference, figures,
                        allow_long);
    if (*ablation) {
      for (auto& p : ablation_scenes) p = castor::resolveSceneArgument(p);
      return ablationCommand(ablation_scenes, ablation_out, ablation_sets);
    }
    if (*scenes) return scenesCommand();
    if (*app.get_subcommand("trim")) return trim_args.run();
    if (*app.get_subcommand("modes")) return modes_args.run();
    if (*validate) return castor::validation::validateCommand(validate_options, std::cout, std::cerr);
    if (*check) return checkCommand(check_dir);
    if (*sweep) return castor::app::sweepCommand(sweep_args);
    if (*cfd) return castor::cfd::cfdCommand(cfd_args);
#if CASTOR_HAS_RENDER
    if (*app.get_subcommand("render")) return render_args.run();
    if (*app.get_subcommand("view")) return view_args.run();
#endif
  } catch (const castor::InputError& e) {
    std::cerr << "castor: " << e.what() << "\n";
    return kExitInput;
  } catch (const castor::WriteError& e) {
    std::cerr << "castor: " << e.what() << "\n";
    return kExitWriteFailed;
  } catch (const std::exception& e) {
    std::cerr << "castor: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
