#pragma once
// castor's foot law fitted to the CFD's force histories of a web carried along the gait, and the
// fitted law evaluated on other motions (docs/cfd.md §6).
//
// On a rigid, extended web the law of cfd/web_law.hpp is linear in the two things it takes as
// given: the normal-force coefficient C_N(alpha) of the foot's blade elements (a plate that feels
// only a normal force: C_D = C_N sin alpha, C_L = C_N cos alpha, the shape of the shipped table),
// and the added mass m_a of the web's whole law (F = -dP/dt, moment -v_r x P, P = m_a (v_r . n) n).
// With C_N piecewise linear in alpha between nodes alpha_1 < ... < alpha_K (hat functions h_k,
// C_N(0) = 0), a tangential force -1/2 rho A |v|^2 C_T cos^2(alpha) along the web's in-plane flow
// (friction and edge drag, which the shipped law has none of: C_T = 0 there) and m_a = c_a m_disk
// (m_disk = (8/3) rho (A/pi)^1.5, hydro/foot_added_mass.hpp):
//   load(t) = sum_k C_N,k L_k(t) + C_T L_T(t) + c_a L_a(t)
// L_k the lift-and-drag load with C_N = h_k, L_T that of C_T = 1, L_a the added-mass law's with
// m_disk. The tangential force lies in the plane of the flow and the normal like the lift and drag
// (C_D = C_N sin + C_T cos^3, C_L = C_N cos - C_T cos^2 sin), so the fitted law is a table of the
// scene's form. Each load is the
// four components F_x, F_y, F_z (body axes, N) and M_y about the hip (N m). The fit minimises, over
// every sample of every fit history,
//   sum_q ((load_q - cfd_q) / range_q)^2,   q in {F_x, F_z, M_y}, range_q the history's CFD range,
// plus, per history, its cycle-mean thrust weighted as all its F_x samples together (the mean is a
// small difference of large swings), by linear least squares (the lateral F_y, a few percent of
// the others, is reported, not fitted).
// The standard errors are the diagonal of s^2 (J^T J + D)^-1, s^2 the residual's variance.
//
// A gait's web spends most of its stroke at high angles of attack, so the nodes below about 45 deg
// carry a fraction of a percent of the data, and their values alone are not determined. With a prior
// (the scene's law), each parameter p is also held to its prior value by a pseudo-equation of
// weight sqrt(strength max_k |J_k|^2) (D = strength max_k |J_k|^2 I): a node the data determine is
// moved by it by about strength / its share of the weight, an undetermined one stays at the prior.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "castor/cfd/web_trajectory.hpp"
#include "castor/hydro/foot_coefficients.hpp"
#include "castor/scene/scene.hpp"

namespace castor::cfd {

using WebComponents = std::array<double, 4>;  // F_x, F_y, F_z (N, body axes), M_y about the hip (N m)

/// One CFD history of a web along a gait: the instants' poses and the CFD's load at each.
struct WebHistory {
  std::string id;
  const scene::Scene* scene = nullptr;  // whose foot and water the law takes
  std::size_t foot = 0;                 // into scene->feet
  double inflow_mps = 0.0;              // the stream past the held body, -u x_B
  std::vector<WebPose> poses;
  std::vector<WebComponents> cfd;
  std::vector<double> times_s;  // the CFD's own times of the samples (optional; the poses carry the gait's)
};

struct WebFit {
  std::vector<double> node_alpha_deg;                              // C_N's nodes (C_N(0) = 0 besides)
  std::vector<double> cn, cn_stderr;                               // C_N at the nodes
  double tangential = 0.0, tangential_stderr = 0.0;                // C_T
  double added_mass_factor = 1.0, added_mass_factor_stderr = 0.0;  // c_a
  std::vector<double> node_weight;  // share of the fit's squared basis columns per node, sums to 1 over the nodes
  double rms_residual = 0.0;        // of the normalized residual, per equation
  std::size_t equations = 0;
};

/// The normal-force coefficient of the fitted law at alpha (linear between the nodes, 0 at 0,
/// the last node's value beyond it).
double fittedNormalCoefficient(const WebFit& fit, double alpha_deg);

/// The fitted law as a table every step_deg from 0 to 90 deg (drag C_N sin + C_T cos^3, lift
/// C_N cos - C_T cos^2 sin), what a
/// scene's [feet.<link>] coefficients = { model = "table" } reads.
hydro::CoefficientTable fittedTable(const WebFit& fit, double step_deg = 1.0);

/// The basis loads L_1 ... L_K, L_T, L_a at one pose: column k is parameter k's load.
std::vector<WebComponents> webLawBasis(const scene::Scene& sc, std::size_t foot, const WebPose& pose, double inflow_mps,
                                       const std::vector<double>& node_alpha_deg);

/// What an undetermined parameter stays at: C_N at each node and c_a, and the prior's strength
/// as a fraction of the best-determined parameter's data (above).
struct WebFitPrior {
  std::vector<double> cn;
  double tangential = 0.0;
  double added_mass_factor = 1.0;
  double strength = 0.01;
};

/// Fits C_N at the nodes, C_T (unless `tangential` is false: then C_T = 0, the shipped law's
/// normal force alone) and c_a to the histories, held to the prior if one is given. std::invalid_argument if the nodes are not
/// strictly increasing in (0, 90], a history is empty, its lengths differ, or the system is rank
/// deficient without a prior (a node no sample's angle of attack reaches), or the prior's size is not
/// the nodes'.
WebFit fitWebLaw(const std::vector<WebHistory>& histories, const std::vector<double>& node_alpha_deg,
                 const WebFitPrior* prior = nullptr, bool tangential = true);

/// The fitted law's mean thrust (F_x, N) over a history's samples with the web opening and closing
/// on the gait's schedule, which the CFD's rigid web does not: the fitted table, c_a times the
/// disk's added mass on the scheduled area and its rate (the whole law).
double fittedThrustWithSchedule(const WebFit& fit, const WebHistory& history);

/// The fitted law's load at every sample of a history (fitted or held out).
std::vector<WebComponents> fittedLoads(const WebFit& fit, const WebHistory& history);

}  // namespace castor::cfd
