#include "castor/app/live_view.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/posture.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/robot/kinematics.hpp"
#include "live_module_abi.hpp"

namespace castor::app {

namespace fs = std::filesystem;

namespace {

constexpr double kHeadingWindow_s = 1.5;      // travel over this much of the past sets the heading
constexpr double kHeadingYawWeight_m = 0.05;  // below this much travel the body's yaw decides
constexpr double kFloorBelow_m = 0.6;         // the floor below the start (render/run_data.cpp: below the lowest point)

// ---- the module --------------------------------------------------------------------------------

struct LiveModule {
  render::live::NewRendererFunction new_renderer = nullptr;
  render::live::RenderFunction render = nullptr;
  render::live::DeleteRendererFunction delete_renderer = nullptr;
  render::live::ViewFunction view = nullptr;
  std::string problem;  // why none could be loaded; "" once loaded
};

fs::path ownBinaryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ownBinaryDir), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : p.parent_path();
}

std::vector<std::string> candidates() {
  if (const char* env = std::getenv("CASTOR_LIVE_MODULE"); env && *env) return {env};
  std::vector<std::string> c;
  if (const fs::path dir = ownBinaryDir(); !dir.empty())
    c.push_back((dir / CASTOR_LIVE_MODULE_FROM_BINDIR).lexically_normal().string());
  if (const std::string prefix = installPrefix(); !prefix.empty())
    c.push_back((fs::path(prefix) / CASTOR_LIVE_MODULE_FROM_PREFIX).string());
  c.push_back(CASTOR_LIVE_MODULE_BUILD_PATH);
  c.push_back(CASTOR_LIVE_MODULE_INSTALL_PATH);
  return c;
}

LiveModule load() {
  LiveModule m;
  const std::string want = render::live::tag();
  std::string tried;
  for (const std::string& path : candidates()) {
    std::string why;
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      why = "no such file";
    } else if (void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      const auto tag = reinterpret_cast<render::live::TagFunction>(dlsym(h, render::live::kTagSymbol));
      m.new_renderer = reinterpret_cast<render::live::NewRendererFunction>(dlsym(h, render::live::kNewRendererSymbol));
      m.render = reinterpret_cast<render::live::RenderFunction>(dlsym(h, render::live::kRenderSymbol));
      m.delete_renderer = reinterpret_cast<render::live::DeleteRendererFunction>(dlsym(h, render::live::kDeleteRendererSymbol));
      m.view = reinterpret_cast<render::live::ViewFunction>(dlsym(h, render::live::kViewSymbol));
      if (!tag || !m.new_renderer || !m.render || !m.delete_renderer || !m.view) {
        why = "not castor's live module (no " + std::string(render::live::kViewSymbol) + ")";
      } else if (tag() != want) {
        why = "built by another castor build (" + std::string(tag()) + ")";
      } else {
        return m;  // kept loaded for the life of the process
      }
      dlclose(h);
    } else {
      const char* e = dlerror();
      why = e ? e : "dlopen failed";
    }
    tried += (tried.empty() ? "" : "; ") + path + ": " + why;
  }
  m = LiveModule{};
  m.problem = "castor's live module (libcastor_live.so) could not be loaded: " + tried +
              " (set CASTOR_LIVE_MODULE to its path, or reinstall castor)";
  return m;
}

const LiveModule& module() {
  static std::once_flag once;
  static LiveModule m;
  std::call_once(once, [] { m = load(); });
  if (!m.view) throw std::runtime_error(m.problem);
  return m;
}

void rethrow(const render::module::Error& e) {
  using Kind = render::module::Error::Kind;
  switch (e.kind) {
    case Kind::none: return;
    case Kind::input: throw InputError(e.file, e.where, e.detail);
    case Kind::write: throw WriteError(e.path, e.held, e.reason);
    case Kind::other: break;
  }
  throw std::runtime_error(e.message);
}

// ---- what is drawn -----------------------------------------------------------------------------

std::vector<render::WebFoot> webFeet(const scene::Scene& sc) {
  std::vector<render::WebFoot> webs;
  for (const scene::FootSpec& f : sc.feet) {
    render::WebFoot w;
    w.link = f.link;
    w.centre_L = f.geometry.centre_L;
    w.width_axis_L = f.geometry.axis_L.cross(f.geometry.normal_L).normalized();
    w.area_extended_m2 = f.area_extended_m2;
    webs.push_back(w);
  }
  return webs;
}

// "alternate gait, 1.00 Hz", as render/run_data.cpp labels a run folder.
std::string gaitLabel(const scene::Scene& sc) {
  const nlohmann::json j = nlohmann::json::parse(sc.as_run_json, nullptr, false);
  if (!j.is_object() || !j.contains("gait") || !j["gait"].is_object()) return "";
  const nlohmann::json& g = j["gait"];
  std::ostringstream label;
  if (g.contains("type") && g["type"].is_string())
    label << g["type"].get<std::string>() << " gait";
  else if (g.contains("legs"))
    label << "per_leg gait";
  if (g.contains("frequency") && g["frequency"].is_number()) {
    label.precision(2);
    label << std::fixed << (label.tellp() > 0 ? ", " : "") << g["frequency"].get<double>() << " Hz";
  }
  return label.str();
}

render::live::Scenery scenery(const scene::Scene& sc, const LivePictureOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192 || o.width % 2 || o.height % 2)
    throw InputError(
        "", "width and height",
        "must be even numbers of pixels from 16 to 8192, not " + std::to_string(o.width) + " x " + std::to_string(o.height));
  render::live::Scenery s;
  s.robot = &sc.robot;
  s.webs = webFeet(sc);
  s.options.width = o.width;
  s.options.height = o.height;
  s.options.camera = o.camera;
  s.options.hud = o.hud;
  s.options.arrows = o.foot_forces;
  s.options.gl = o.gl;
  s.options.floor_z_m = sc.initial_position_W.z() - kFloorBelow_m;
  s.options.title = fs::path(sc.path).filename().string();
  return s;
}

}  // namespace

render::CameraRig liveCameraRig(const scene::Scene& sc, render::CameraMode mode, double distance_m) {
  render::CameraRig rig;
  rig.mode = mode;
  rig.distance_m = distance_m;
  if (mode == render::CameraMode::fixed) {
    // Beside the start, to the left of the initial heading, turning to follow the body.
    const double yaw = sc.initial_attitude.yaw_rad;
    rig.track_body = true;
    rig.fixed_eye_W = sc.initial_position_W + 1.8 * Vec3(-std::sin(yaw), std::cos(yaw), 0.0) + 0.3 * Vec3::UnitZ();
  }
  return rig;
}

render::Frame liveFrame(RunSession& session) {
  const scene::Scene& sc = session.scene();
  const reference::ReferenceSimulation& ref = session.reference();
  const double t = ref.time();
  render::Frame f;
  f.t_s = t;
  const auto body = ref.bodyFrameState();
  f.reference.T_W_root.linear() = body.R_WB;
  f.reference.T_W_root.translation() = body.p_WBo;
  f.reference.q_rad = ref.jointPositions();
  for (const scene::FootSpec& foot : sc.feet)
    f.reference.web_area_m2.push_back(
        gait::webArea(foot.area_contracted_m2, foot.area_extended_m2, ref.gait().webExtension(foot.leg, t)));
  const io::PostureSample posture = session.referencePosture();
  f.hud.gait = gaitLabel(sc);
  f.hud.reference = posture.euler;
  if (session.theoryRunning()) {
    const io::PostureSample th = session.theoryPosture();
    render::RobotPose ghost = f.reference;  // the theory prescribes the same joints (the gait)
    ghost.T_W_root.linear() = rotationFromEuler(th.euler);
    f.theory = ghost;
    f.hud.theory = th.euler;
  }
  if (sc.feet_forces && !ref.feet().empty()) {
    const std::vector<robot::Pose> T = robot::linkPoses(sc.robot, f.reference.T_W_root, f.reference.q_rad);
    for (std::size_t k = 0; k < sc.feet.size() && k < ref.feet().size(); ++k) {
      const Vec3 origin_W = T[static_cast<std::size_t>(sc.feet[k].link)] * sc.feet[k].geometry.centre_L;
      f.arrows.push_back({render::ForceArrow::Kind::drag, origin_W, ref.feet()[k].drag_N});
      f.arrows.push_back({render::ForceArrow::Kind::lift, origin_W, ref.feet()[k].lift_N});
    }
  }
  // The heading: the travel over the recorded past (a live run has no future to look at).
  Vec3 travel = Vec3::Zero();
  const RowTable& rows = session.referenceRows();
  if (rows.rows() > 1) {
    const std::size_t cols = rows.columns.size(), last = rows.rows() - 1;
    const auto back = static_cast<std::size_t>(std::llround(kHeadingWindow_s * sc.sample_rate_hz));
    const std::size_t first = last > back ? last - back : 0;
    travel = Vec3(rows.values[last * cols + 1] - rows.values[first * cols + 1],
                  rows.values[last * cols + 2] - rows.values[first * cols + 2], 0.0);
  }
  const Vec3 h = travel + kHeadingYawWeight_m * Vec3(std::cos(posture.euler.yaw_rad), std::sin(posture.euler.yaw_rad), 0.0);
  f.camera_heading_rad = std::atan2(h.y(), h.x());
  return f;
}

struct LiveRenderer::Impl {
  void* handle = nullptr;
  const LiveModule* m = nullptr;
  ~Impl() {
    if (handle) m->delete_renderer(handle);
  }
};

LiveRenderer::LiveRenderer(const scene::Scene& sc, const LivePictureOptions& o) : impl_(std::make_unique<Impl>()), options_(o) {
  const render::live::Scenery s = scenery(sc, o);
  impl_->m = &module();
  render::module::Error e;
  impl_->handle = impl_->m->new_renderer(s, e);
  rethrow(e);
  if (!impl_->handle) throw std::runtime_error("castor's live module made no renderer");
}

LiveRenderer::~LiveRenderer() = default;

void LiveRenderer::render(const render::Frame& frame, std::uint8_t* rgb) {
  render::module::Error e;
  impl_->m->render(impl_->handle, frame, nullptr, rgb, e);
  rethrow(e);
}

namespace {

class SessionSource final : public render::live::Source {
 public:
  SessionSource(RunSession& s, const std::function<bool(std::size_t)>& advance, const std::function<bool()>& alive)
      : s_(s), advance_(advance), alive_(alive) {}
  double time() const override { return s_.reference().time(); }
  double dt() const override { return s_.scene().dt_s; }
  bool finished() const override { return s_.finished(); }
  std::string status() const override {
    if (!s_.finished()) return "running";
    switch (s_.status()) {
      case RunStatus::completed: return "completed";
      case RunStatus::diverged: return "diverged";
      case RunStatus::interrupted: return "interrupted";
    }
    return "?";
  }
  bool advance(std::size_t n) override { return advance_(n); }
  bool alive() override { return alive_(); }
  render::Frame frame() const override { return liveFrame(s_); }

 private:
  RunSession& s_;
  const std::function<bool(std::size_t)>& advance_;
  const std::function<bool()>& alive_;
};

}  // namespace

void viewSession(RunSession& session, const ViewRequest& r, const std::function<bool(std::size_t)>& advance,
                 const std::function<bool()>& alive) {
  const render::live::Scenery s = scenery(session.scene(), r.picture);
  render::live::ViewOptions vo;
  vo.window_title = fs::path(session.scene().path).filename().string();
  vo.speed = r.speed;
  vo.start_paused = r.start_paused;
  vo.pause_at_s = r.pause_at_s;
  vo.screenshot_path = r.screenshot_path;
  vo.close_after_screenshot = r.close_after_screenshot;
  if (!r.screenshot_path.empty() && r.pause_at_s < 0.0)
    throw InputError("", "--screenshot", "needs --pause-at: the time whose picture it writes");
  const LiveModule& m = module();
  SessionSource source(session, advance, alive);
  render::module::Error e;
  m.view(s, vo, source, e);
  rethrow(e);
}

}  // namespace castor::app
