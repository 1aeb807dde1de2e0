// A posture controller of your own, run by castor's run pipeline (docs/physics.md §4.9).
//
// castor::control::Controller is the whole interface: update(t, readings) is called at the
// scene's control.rate_hz with what the robot's sensors read and returns a GaitModulation; castor
// bounds, slew-limits and filters it so the joint targets stay smooth. The scene says
// control.type = "external" and the program hands castor a factory (RunOptions::controller),
// called once for the reference and once for the theory, so each simulator runs its own copy on
// its own sensors and the comparison stays like with like.
//
// The controller here turns the robot onto a new heading and keeps its speed up while it turns:
//   steering   the IMU's yaw estimate, averaged over the last stroke, against the heading
//              schedule (0 until --turn-at, then --turn-deg), PI to a left/right amplitude
//              difference (a stronger right stroke turns the body left, towards +yaw);
//   cadence    the stroke frequency raised in proportion to the heading error, because the
//              weaker leg's stroke costs thrust during a turn.
// It prints the cycle-averaged heading over the last 5 s against the target and the run's
// reference-vs-theory table, and leaves an ordinary run folder (castor run's files; plot it with
// castor's plot_run.py). Exit status 0, 2 for bad input, 3 if the run diverged.
//
// Build: CMakeLists.txt next to this file (find_package(castor)).
// Run:   own_controller path/to/scenes/alternate.toml --out out/own_controller [--turn-deg 30]
//        [--turn-at 15] [--cadence 0.5] [--set key=value]...
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "castor/app/run.hpp"
#include "castor/control/controllers.hpp"
#include "castor/core/errors.hpp"
#include "castor/io/csv_reader.hpp"
#include "castor/scene/scene_loader.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct TurnPlan {
  double turn_at_s = 15.0;
  double heading_rad = 30.0 * kPi / 180.0;
  double cadence_per_rad = 0.5;  // stroke frequency raised by this fraction per radian of heading error
};

class TurnAndCadence : public castor::control::Controller {
 public:
  TurnAndCadence(const castor::scene::Scene& scene, TurnPlan plan)
      : plan_(plan),
        f0_hz_(scene.gait.frequency_hz),
        dt_s_(1.0 / scene.control.rate_hz),
        // One stroke period of control ticks: the alternate stroke swings yaw +-12 deg at the
        // stroke frequency, and the heading to hold is its average.
        yaw_average_(static_cast<std::size_t>(std::lround(scene.control.rate_hz / scene.gait.frequency_hz))),
        estimator_(scene.control.tilt_time_constant_s),
        steering_({/*kp=*/2.0, /*ki=*/0.2, /*kd=*/1.0, /*output_limit=*/0.3}) {}

  castor::control::GaitModulation update(double t_s, const castor::control::SensorReadings& r) override {
    double yaw_rad;
    if (r.rpy_rad) {
      yaw_rad = r.rpy_rad->z();  // control.ideal_sensors = true
    } else {
      if (!r.gyro_radps_B) throw castor::InputError("own_controller", "sensors.imu", "the controller reads the IMU; mount one");
      estimator_.update(*r.gyro_radps_B, r.specific_force_mps2_B.value_or(castor::Vec3(0, 0, 9.81)), dt_s_);
      yaw_rad = estimator_.rpy().z();
    }
    const double heading_rad = yaw_average_.add(yaw_rad);
    const double target_rad = t_s < plan_.turn_at_s ? 0.0 : plan_.heading_rad;
    const double error_rad = target_rad - heading_rad;
    const double u = steering_.update(error_rad, heading_rad, dt_s_);

    castor::control::GaitModulation m;
    m.amplitude_scale = {1.0 - u, 1.0 + u};
    // castor clamps the frequency to control.frequency_max_hz.
    m.frequency_hz = f0_hz_ * (1.0 + plan_.cadence_per_rad * std::abs(error_rad));
    return m;
  }

 private:
  TurnPlan plan_;
  double f0_hz_, dt_s_;
  castor::control::MovingAverage yaw_average_;
  castor::control::AttitudeEstimator estimator_;
  castor::control::Pid steering_;
};

double number(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    throw castor::InputError("command line", flag, std::string("expected a number, got \"") + text + "\"");
  return v;
}

// The heading averaged over the last stroke periods of [t_from, end], deg, from reference.csv.
double finalHeadingDeg(const std::string& run_dir, double t_from_s) {
  const castor::io::CsvTable csv = castor::io::readCsv(run_dir + "/reference.csv");
  const std::size_t t = csv.requireColumn("t"), yaw = csv.requireColumn("yaw");
  double sum = 0.0, unwrapped = 0.0, last = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < csv.numRows(); ++i) {
    const double y = csv.at(i, yaw);
    unwrapped += i == 0 ? y : std::remainder(y - last, 2.0 * kPi);
    last = y;
    if (csv.at(i, t) >= t_from_s) {
      sum += unwrapped;
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) * 180.0 / kPi : std::nan("");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::fprintf(stderr,
                   "usage: own_controller SCENE [--out DIR] [--turn-deg D] [--turn-at T] [--cadence K] [--set key=value]...\n");
      return 2;
    }
    TurnPlan plan;
    std::string out = "out/own_controller";
    std::vector<castor::scene::Override> sets{castor::scene::parseOverride("control.type=external")};
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (i + 1 >= argc) throw castor::InputError("command line", a, "expected a value after it");
      const char* v = argv[++i];
      if (a == "--out")
        out = v;
      else if (a == "--turn-deg")
        plan.heading_rad = number("--turn-deg", v) * kPi / 180.0;
      else if (a == "--turn-at")
        plan.turn_at_s = number("--turn-at", v);
      else if (a == "--cadence")
        plan.cadence_per_rad = number("--cadence", v);
      else if (a == "--set")
        sets.push_back(castor::scene::parseOverride(v));
      else
        throw castor::InputError("command line", a, "expected --out, --turn-deg, --turn-at, --cadence or --set");
    }
    // runScene checks the scene before it runs (app::checkRun): the time step the drive and the
    // hull can take, the controller's source.
    const castor::scene::Scene scene = castor::scene::loadScene(argv[1], sets);

    castor::app::RunOptions options;
    options.out_dir = out;
    options.controller = [plan](const castor::scene::Scene& sc) { return std::make_unique<TurnAndCadence>(sc, plan); };
    const castor::app::RunResult result = castor::app::runScene(scene, options);

    std::printf("%s\n%s", result.posture_table.c_str(), result.comparison_table.c_str());
    if (result.status != castor::app::RunStatus::completed) {
      std::fprintf(stderr, "own_controller: the run stopped early: %s\n", result.message.c_str());
      return 3;
    }
    const double window_s = std::min(5.0, 0.25 * scene.duration_s);
    std::printf("final heading: %.3f deg (target %.3f deg, mean over the last %.1f s)\n",
                finalHeadingDeg(out, scene.duration_s - window_s), plan.heading_rad * 180.0 / kPi, window_s);
    std::printf("run folder: %s\n", out.c_str());
    return 0;
  } catch (const castor::InputError& e) {
    std::fprintf(stderr, "own_controller: %s\n", e.what());
    return 2;
  }
}
