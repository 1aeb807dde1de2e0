#include "castor/cfd/web_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "castor/cfd/web_law.hpp"

namespace castor::cfd {

namespace {

constexpr int kFitted[3] = {0, 2, 3};  // F_x, F_z, M_y: the sagittal components

void checkNodes(const std::vector<double>& nodes_deg) {
  if (nodes_deg.empty()) throw std::invalid_argument("web fit: no C_N nodes");
  for (std::size_t i = 0; i < nodes_deg.size(); ++i)
    if (!(nodes_deg[i] > (i == 0 ? 0.0 : nodes_deg[i - 1])) || nodes_deg[i] > 90.0)
      throw std::invalid_argument("web fit: the C_N nodes must increase strictly within (0, 90] deg");
}

WebComponents components(const WebLawLoad& l) {
  return {l.force_B_N.x(), l.force_B_N.y(), l.force_B_N.z(), l.moment_hip_B_Nm.y()};
}

}  // namespace

double fittedNormalCoefficient(const WebFit& fit, double alpha_deg) {
  const auto& n = fit.node_alpha_deg;
  if (alpha_deg <= 0.0 || n.empty()) return 0.0;
  if (alpha_deg >= n.back()) return fit.cn.back();
  for (std::size_t k = 0; k < n.size(); ++k)
    if (alpha_deg <= n[k]) {
      const double lo = k == 0 ? 0.0 : n[k - 1], c_lo = k == 0 ? 0.0 : fit.cn[k - 1];
      return c_lo + (fit.cn[k] - c_lo) * (alpha_deg - lo) / (n[k] - lo);
    }
  return fit.cn.back();
}

hydro::CoefficientTable fittedTable(const WebFit& fit, double step_deg) {
  if (!(step_deg > 0.0) || step_deg > 90.0) throw std::invalid_argument("web fit: table step must be in (0, 90] deg");
  hydro::CoefficientTable t;
  const int rows = static_cast<int>(std::ceil(90.0 / step_deg - 1e-9));
  for (int i = 0; i <= rows; ++i) {
    const double a_deg = std::min(90.0, i * step_deg), a = a_deg * M_PI / 180.0;
    const double cn = fittedNormalCoefficient(fit, a_deg), c = std::cos(a);
    t.alpha_rad.push_back(a);
    t.drag.push_back(cn * std::sin(a) + fit.tangential * c * c * c);
    t.lift.push_back(cn * c - fit.tangential * c * c * std::sin(a));
  }
  return t;
}

namespace {

hydro::CoefficientLaw tableLaw(const WebFit& law) {
  hydro::CoefficientLaw out;
  out.model = hydro::CoefficientModel::table;
  out.table = fittedTable(law, 0.25);  // linear between rows 0.25 deg apart: within 1e-5 of the law
  return out;
}

// The basis's lift-and-drag laws, built once: C_N the hat of each node (the piecewise-linear law
// with C_N = 1 at that node and 0 at the others), then C_T = 1 alone.
std::vector<hydro::CoefficientLaw> basisLaws(const std::vector<double>& nodes_deg) {
  std::vector<hydro::CoefficientLaw> out;
  for (std::size_t k = 0; k < nodes_deg.size(); ++k) {
    WebFit hat;
    hat.node_alpha_deg = nodes_deg;
    hat.cn.assign(nodes_deg.size(), 0.0);
    hat.cn[k] = 1.0;
    out.push_back(tableLaw(hat));
  }
  WebFit along;
  along.tangential = 1.0;
  out.push_back(tableLaw(along));
  return out;
}

std::vector<WebComponents> basisAt(const scene::Scene& sc, std::size_t foot, const WebPose& pose, double inflow_mps,
                                   const std::vector<hydro::CoefficientLaw>& laws) {
  const scene::FootSpec& f = sc.feet[foot];
  std::vector<WebComponents> out;
  for (const hydro::CoefficientLaw& law : laws) {
    WebLawTerms terms;
    terms.lift_drag = &law;
    out.push_back(components(webLoadWith(f, sc.density_kgm3, pose, inflow_mps, terms)));
  }
  WebLawTerms added;
  added.added_mass_factor = 1.0;
  added.whole_added_mass_law = true;
  out.push_back(components(webLoadWith(f, sc.density_kgm3, pose, inflow_mps, added)));
  return out;
}

// Every sample's basis, the laws built once for the history.
std::vector<std::vector<WebComponents>> historyBasis(const WebHistory& h, const std::vector<double>& nodes_deg) {
  checkNodes(nodes_deg);
  if (!h.scene) throw std::invalid_argument("web fit: history " + h.id + " has no scene");
  if (h.foot >= h.scene->feet.size()) throw std::invalid_argument("web fit: history " + h.id + ": foot index out of range");
  const std::vector<hydro::CoefficientLaw> laws = basisLaws(nodes_deg);
  std::vector<std::vector<WebComponents>> out;
  for (const WebPose& pose : h.poses) out.push_back(basisAt(*h.scene, h.foot, pose, h.inflow_mps, laws));
  return out;
}

}  // namespace

std::vector<WebComponents> webLawBasis(const scene::Scene& sc, std::size_t foot, const WebPose& pose, double inflow_mps,
                                       const std::vector<double>& node_alpha_deg) {
  checkNodes(node_alpha_deg);
  if (foot >= sc.feet.size()) throw std::invalid_argument("web fit: foot index out of range");
  return basisAt(sc, foot, pose, inflow_mps, basisLaws(node_alpha_deg));
}

WebFit fitWebLaw(const std::vector<WebHistory>& histories, const std::vector<double>& node_alpha_deg, const WebFitPrior* prior,
                 bool tangential) {
  checkNodes(node_alpha_deg);
  if (prior && prior->cn.size() != node_alpha_deg.size())
    throw std::invalid_argument("web fit: the prior has " + std::to_string(prior->cn.size()) + " C_N values for " +
                                std::to_string(node_alpha_deg.size()) + " nodes");
  if (histories.empty()) throw std::invalid_argument("web fit: no histories to fit");
  const std::size_t K = node_alpha_deg.size(), P = K + 2;  // C_N at the nodes, C_T, c_a
  std::size_t rows = 0;
  for (const WebHistory& h : histories) {
    if (h.poses.empty() || h.poses.size() != h.cfd.size())
      throw std::invalid_argument("web fit: history " + h.id + " is empty or its poses and loads differ in number");
    rows += 3 * h.poses.size() + 1;  // and the cycle-mean thrust
  }
  Eigen::MatrixXd J(rows, P);
  Eigen::VectorXd y(rows);
  std::size_t r = 0;
  for (const WebHistory& h : histories) {
    double range[4];
    for (int q : kFitted) {
      double lo = h.cfd[0][q], hi = lo;
      for (const auto& c : h.cfd) lo = std::min(lo, c[q]), hi = std::max(hi, c[q]);
      if (!(hi > lo)) throw std::invalid_argument("web fit: history " + h.id + "'s CFD load is constant in a fitted component");
      range[q] = hi - lo;
    }
    const auto basis = historyBasis(h, node_alpha_deg);
    for (std::size_t i = 0; i < basis.size(); ++i)
      for (int q : kFitted) {
        for (std::size_t p = 0; p < P; ++p) J(r, p) = basis[i][p][q] / range[q];
        y(r) = h.cfd[i][q] / range[q];
        ++r;
      }
    // The cycle-mean thrust, a small difference of large swings, weighted as all the history's F_x
    // samples together: without it the fit matches the swings and misses the mean.
    const double n = static_cast<double>(basis.size()), w = std::sqrt(n) / range[0];
    double mean_cfd = 0.0;
    for (std::size_t i = 0; i < basis.size(); ++i) mean_cfd += h.cfd[i][0] / n;
    for (std::size_t p = 0; p < P; ++p) {
      double mean_basis = 0.0;
      for (std::size_t i = 0; i < basis.size(); ++i) mean_basis += basis[i][p][0] / n;
      J(r, p) = w * mean_basis;
    }
    y(r) = w * mean_cfd;
    ++r;
  }
  // The parameters fitted: all, or all but C_T (held at 0).
  std::vector<Eigen::Index> active;
  for (std::size_t p = 0; p < P; ++p)
    if (p != K || tangential) active.push_back(static_cast<Eigen::Index>(p));
  const Eigen::Index data_rows = static_cast<Eigen::Index>(rows), A = static_cast<Eigen::Index>(active.size());
  Eigen::MatrixXd Ja(data_rows + (prior ? A : 0), A);
  Eigen::VectorXd ya(data_rows + (prior ? A : 0));
  for (Eigen::Index j = 0; j < A; ++j) Ja.col(j).head(data_rows) = J.col(active[static_cast<std::size_t>(j)]);
  ya.head(data_rows) = y;
  // The prior's pseudo-equations below the data's rows.
  if (prior) {
    double best = 0.0;
    for (Eigen::Index j = 0; j < A; ++j) best = std::max(best, J.col(active[static_cast<std::size_t>(j)]).squaredNorm());
    const double strength = prior->strength * best;
    Ja.bottomRows(A).setZero();
    for (Eigen::Index j = 0; j < A; ++j) {
      const std::size_t k = static_cast<std::size_t>(active[static_cast<std::size_t>(j)]);
      Ja(data_rows + j, j) = std::sqrt(strength);
      ya(data_rows + j) = std::sqrt(strength) * (k < K ? prior->cn[k] : k == K ? prior->tangential : prior->added_mass_factor);
    }
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ja);
  if (qr.rank() < A)
    throw std::invalid_argument("web fit: the histories do not determine every parameter (rank " + std::to_string(qr.rank()) +
                                " of " + std::to_string(A) + "): a C_N node no sample reaches?");
  const Eigen::VectorXd theta_a = qr.solve(ya);
  const Eigen::VectorXd res = (Ja * theta_a - ya).head(data_rows);
  WebFit fit;
  fit.node_alpha_deg = node_alpha_deg;
  fit.equations = rows;
  fit.rms_residual = std::sqrt(res.squaredNorm() / static_cast<double>(rows));
  const double s2 = res.squaredNorm() / static_cast<double>(rows > active.size() ? rows - active.size() : 1);
  const Eigen::MatrixXd cov_a = s2 * (Ja.transpose() * Ja).inverse();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(P));
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(P), static_cast<Eigen::Index>(P));
  for (Eigen::Index i = 0; i < A; ++i) {
    theta(active[static_cast<std::size_t>(i)]) = theta_a(i);
    for (Eigen::Index j = 0; j < A; ++j)
      cov(active[static_cast<std::size_t>(i)], active[static_cast<std::size_t>(j)]) = cov_a(i, j);
  }
  // The nodes' weights are the data's.
  double node_total = 0.0;
  for (std::size_t k = 0; k < K; ++k) node_total += J.col(static_cast<Eigen::Index>(k)).squaredNorm();
  for (std::size_t k = 0; k < K; ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    fit.cn.push_back(theta(e));
    fit.cn_stderr.push_back(std::sqrt(cov(e, e)));
    fit.node_weight.push_back(J.col(e).squaredNorm() / node_total);
  }
  const auto tk = static_cast<Eigen::Index>(K);
  fit.tangential = theta(tk);
  fit.tangential_stderr = std::sqrt(cov(tk, tk));
  const auto a = static_cast<Eigen::Index>(K + 1);
  fit.added_mass_factor = theta(a);
  fit.added_mass_factor_stderr = std::sqrt(cov(a, a));
  return fit;
}

double fittedThrustWithSchedule(const WebFit& fit, const WebHistory& history) {
  if (!history.scene || history.foot >= history.scene->feet.size() || history.poses.empty())
    throw std::invalid_argument("web fit: history " + history.id + " has no scene, foot or samples");
  const hydro::CoefficientLaw law = tableLaw(fit);
  WebLawTerms terms;
  terms.lift_drag = &law;
  terms.added_mass_factor = fit.added_mass_factor;
  terms.whole_added_mass_law = true;
  terms.area = WebArea::schedule;
  double sum = 0.0;
  for (const WebPose& p : history.poses)
    sum +=
        webLoadWith(history.scene->feet[history.foot], history.scene->density_kgm3, p, history.inflow_mps, terms).force_B_N.x();
  return sum / static_cast<double>(history.poses.size());
}

std::vector<WebComponents> fittedLoads(const WebFit& fit, const WebHistory& history) {
  const auto basis = historyBasis(history, fit.node_alpha_deg);
  std::vector<WebComponents> out;
  for (const auto& cols : basis) {
    WebComponents l{0.0, 0.0, 0.0, 0.0};
    for (int q = 0; q < 4; ++q) {
      for (std::size_t k = 0; k < fit.cn.size(); ++k) l[q] += fit.cn[k] * cols[k][q];
      l[q] += fit.tangential * cols[fit.cn.size()][q] + fit.added_mass_factor * cols.back()[q];
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace castor::cfd
