#include "stages/model/step_model.hpp"

#include <cmath>
#include <limits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/cvode_segment.hpp"

namespace quadwalk::model {

namespace {

double angle_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

}  // namespace

StepModel::StepModel(const Morphology& m, double theta_hind_rad, double phase_pct,
                     const ModelParams& p)
    : m_(m), p_(p), g_(step_geometry(m, theta_hind_rad, phase_pct)) {
  I_ = p.inertia_kgm2 > 0.0 ? p.inertia_kgm2 : body_inertia_kgm2(m);
  const double th = g_.theta_hind_rad, tc = g_.theta_contact_rad;
  empty_[0] = tc - (-th) < 1e-12;
  empty_[1] = th - tc < 1e-12;
  hb_ = state(1, th);
  ha_ = state(0, -th);
  fb_ = state(0, tc);
  fa_ = state(1, tc);
  gamma_h_ = angle_between(hb_.dcom, ha_.dcom);
  gamma_f_ = angle_between(fb_.dcom, fa_.dcom);

  const std::array<double, 2> a{-th, tc}, b{tc, th};
  std::vector<double> angles;
  for (int k = 0; k < 2; ++k) {
    if (empty_[k]) {
      scan_[k] = {state(k, a[k])};
    } else {
      const int n = p.scan_points;
      angles.clear();
      for (int i = 0; i <= n; ++i) angles.push_back(a[k] + (b[k] - a[k]) * i / n);
      states(k, angles, scan_[k]);
    }
    const auto ez = extremes(k, [](const LinkageState& s) { return s.com_m.y(); });
    zmin_[k] = ez[0];
    zmax_[k] = ez[2];
  }

  if (p.integrator == Integrator::increments) {
    // The paper's increments of theta_hind / N; the increment holding the fore contact is split
    // there so both segments start and end exactly at their contacts.
    const int N = p.increments_per_theta;
    const double dth = th / N;
    const double mg = m.mass_kg * g_mps2;
    std::vector<LinkageState> node_states;  // one segment's, its buffer reused for the next
    for (int k = 0; k < 2; ++k) {
      auto& nodes = node_theta_[k];
      nodes.push_back(a[k]);
      if (!empty_[k]) {
        for (int j = 1; j < 2 * N; ++j) {
          const double t = -th + j * dth;
          if (t > a[k] + 1e-9 * dth && t < b[k] - 1e-9 * dth) nodes.push_back(t);
        }
        nodes.push_back(b[k]);
      }
      states(k, nodes, node_states);
      const LinkageState* prev = &node_states[0];
      double prev_beta = prev->beta_rad();  // each node's body angle taken once
      node_z_[k].reserve(nodes.size());
      node_M_[k].reserve(nodes.size());
      node_z_[k].push_back(prev->com_m.y());
      node_M_[k].push_back(M(*prev));
      double zmax = -kInf;
      for (std::size_t j = 1; j < nodes.size(); ++j) {
        const LinkageState& cur = node_states[j];
        const double cur_beta = cur.beta_rad();
        node_z_[k].push_back(cur.com_m.y());
        node_M_[k].push_back(M(cur));
        const double dbeta = cur_beta - prev_beta;
        inc_num_[k].push_back(m.mass_kg * (cur.com_m - prev->com_m).squaredNorm() +
                              I_ * dbeta * dbeta);
        const double zmid = 0.5 * (cur.com_m.y() + prev->com_m.y());
        inc_zmid_[k].push_back(zmid);
        zmax = std::max(zmax, mg * zmid);
        prev = &cur;
        prev_beta = cur_beta;
      }
      inc_zmid_max_[k] = zmax / mg;
    }
  }
}

LinkageState StepModel::state(int k, double theta_rad) const {
  return eval_linkage(m_, 0.0, segment_fore_foot_m(g_, k), theta_rad);
}

void StepModel::states(int k, std::span<const double> theta_rad,
                       std::vector<LinkageState>& out) const {
  eval_linkage(m_, 0.0, segment_fore_foot_m(g_, k), theta_rad, out);
}

double StepModel::M(const LinkageState& s) const {
  return m_.mass_kg * s.dcom.squaredNorm() + I_ * s.dbeta * s.dbeta;
}

double StepModel::dM(const LinkageState& s) const {
  return 2.0 * m_.mass_kg * s.dcom.dot(s.d2com) + 2.0 * I_ * s.dbeta * s.d2beta;
}

double StepModel::thetadot2(const LinkageState& s, double E_J) const {
  return 2.0 * (E_J - m_.mass_kg * g_mps2 * s.com_m.y()) / M(s);
}

double StepModel::az(const LinkageState& s, double E_J) const {
  const double w2 = thetadot2(s, E_J);
  const double acc = -(m_.mass_kg * g_mps2 * s.dcom.y() + 0.5 * dM(s) * w2) / M(s);
  return s.d2com.y() * w2 + s.dcom.y() * acc;
}

double StepModel::ax(const LinkageState& s, double E_J) const {
  const double w2 = thetadot2(s, E_J);
  const double acc = -(m_.mass_kg * g_mps2 * s.dcom.y() + 0.5 * dM(s) * w2) / M(s);
  return s.d2com.x() * w2 + s.dcom.x() * acc;
}

StepLevels StepModel::levels(double E0, Strategy s) const {
  StepLevels L;
  const double m = m_.mass_kg;
  const double sh2 = std::pow(std::sin(gamma_h_), 2), sf2 = std::pow(std::sin(gamma_f_), 2);
  // Speed just before a contact from the energy level of the segment that ends there.
  auto speed2 = [&](const LinkageState& st, double E) {
    const double w2 = thetadot2(st, E);
    if (!(w2 > 0.0)) L.feasible = false;
    return std::max(w2, 0.0) * st.dcom.squaredNorm();
  };
  // Eq. 6: dE = 1/2 m v^2 (1 - cos^2 gamma).
  auto hind = [&](double E_before) {
    L.E_before_hind_J = E_before;
    const double v2 = speed2(hb_, E_before);
    L.v_hind_mps = std::sqrt(v2);
    L.dE_hind_J = 0.5 * m * v2 * sh2;
  };
  auto fore = [&](double E_before) {
    L.E_before_fore_J = E_before;
    const double v2 = speed2(fb_, E_before);
    L.v_fore_mps = std::sqrt(v2);
    L.dE_fore_J = 0.5 * m * v2 * sf2;
  };
  switch (s) {
    case Strategy::immediate:
      L.E_seg = {E0, E0};
      hind(E0);
      fore(E0);
      break;
    case Strategy::after_fore:  // full energy from fore contact to hind contact
      L.E_seg[1] = E0;
      hind(E0);
      L.E_seg[0] = E0 - L.dE_hind_J;
      fore(L.E_seg[0]);
      break;
    case Strategy::after_hind:  // full energy from hind contact to fore contact
      L.E_seg[0] = E0;
      fore(E0);
      L.E_seg[1] = E0 - L.dE_fore_J;
      hind(L.E_seg[1]);
      break;
  }
  const double mg = m * g_mps2;
  for (int k = 0; k < 2; ++k) {
    if (!empty_[k] && !(L.E_seg[k] > mg * zmax_[k])) L.feasible = false;
  }
  return L;
}

double StepModel::segment_time(int k, double E) const {
  if (empty_[k]) return 0.0;
  const double mg = m_.mass_kg * g_mps2;
  if (p_.integrator == Integrator::increments) {
    if (!(E > mg * inc_zmid_max_[k])) return kInf;
    double t = 0.0;
    for_increment_durations(k, E, [&t](double dt) { t += dt; });
    return t;
  }
  if (!(E > mg * zmax_[k])) return kInf;
  CvodeSegmentSpec spec;
  spec.hind_foot_m = 0.0;
  spec.fore_foot_m = segment_fore_foot_m(g_, k);
  spec.theta_begin_rad = k == 0 ? -g_.theta_hind_rad : g_.theta_contact_rad;
  spec.end = k == 0 ? SegmentEnd::fore_contact : SegmentEnd::hind_contact;
  spec.end_angle_rad = k == 0 ? g_.theta_fore_rad : g_.theta_hind_rad;
  spec.E_J = E;
  spec.I_kgm2 = I_;
  spec.rtol = p_.cvode_rtol;
  spec.atol_rad = p_.cvode_atol_rad;
  const CvodeSegmentResult r = cvode_segment(m_, spec);
  return r.reached ? r.duration_s : kInf;
}

double StepModel::step_time(double E0, Strategy s) const {
  const StepLevels L = levels(E0, s);
  if (!L.feasible) return kInf;
  return segment_time(0, L.E_seg[0]) + segment_time(1, L.E_seg[1]);
}

double StepModel::solve_energy(double T_step_s, Strategy s, RootResult* info) const {
  if (!(T_step_s > 0.0)) throw NumericsError("model", "step time must be positive");
  const double E_lo = m_.mass_kg * g_mps2 * z_max_m();
  // Unknown u = log(E0 - E_lo): the step time falls monotonically with u, roughly as
  // exp(-u / 2) at speed, and every u is a valid energy for the immediate strategy.
  auto f = [&](double u) { return std::log(step_time(E_lo + std::exp(u), s) / T_step_s); };
  const double V = g_.step_m / T_step_s;
  const double u0 = std::log(0.4 * m_.mass_kg * V * V);
  const RootResult r = solve_decreasing(f, u0, p_.speed_rel_tol, "model energy root find");
  if (info) *info = r;
  return E_lo + std::exp(r.x);
}

template <class F>
void StepModel::for_increment_durations(int k, double E, F&& f) const {
  // Delta t = sqrt((m |dr|^2 + I dbeta^2) / (2 (E - m g zbar))) of each increment, in order.
  // The divisions and square roots of a chunk run two to a vector instruction (Eigen, the
  // scalar's operations in the scalar's order: the same values); f then takes them one by one,
  // so sums keep their order.
  const double mg = m_.mass_kg * g_mps2;
  const auto& num = inc_num_[k];
  const auto& zm = inc_zmid_[k];
  constexpr Eigen::Index kChunk = 64;
  const auto n = static_cast<Eigen::Index>(num.size());
  Eigen::Array<double, Eigen::Dynamic, 1, 0, kChunk, 1> dt;
  for (Eigen::Index j = 0; j < n; j += kChunk) {
    const Eigen::Index len = std::min(kChunk, n - j);
    const Eigen::Map<const Eigen::ArrayXd> a(num.data() + j, len), z(zm.data() + j, len);
    dt = (a / (2.0 * (E - mg * z))).sqrt();
    for (Eigen::Index i = 0; i < len; ++i) f(dt[i]);
  }
}

SegmentTable StepModel::segment_table(int k, double E) const {
  SegmentTable T;
  T.hind_foot_m = 0.0;
  T.fore_foot_m = segment_fore_foot_m(g_, k);
  T.E_J = E;
  T.theta_begin_rad = k == 0 ? -g_.theta_hind_rad : g_.theta_contact_rad;
  T.theta_end_rad = k == 0 ? g_.theta_contact_rad : g_.theta_hind_rad;
  if (empty_[k]) {
    T.t_s = {0.0};
    T.theta_rad = {T.theta_begin_rad};
  } else if (p_.integrator == Integrator::increments) {
    const double mg = m_.mass_kg * g_mps2;
    if (!(E > mg * inc_zmid_max_[k])) {
      throw NumericsError("model", "energy too low to pass the top of the COM path");
    }
    T.theta_rad = node_theta_[k];
    T.t_s.reserve(T.theta_rad.size());
    T.t_s.push_back(0.0);
    for_increment_durations(k, E, [&T](double dt) { T.t_s.push_back(T.t_s.back() + dt); });
  } else {
    CvodeSegmentSpec spec;
    spec.fore_foot_m = T.fore_foot_m;
    spec.theta_begin_rad = T.theta_begin_rad;
    spec.end = k == 0 ? SegmentEnd::fore_contact : SegmentEnd::hind_contact;
    spec.end_angle_rad = k == 0 ? g_.theta_fore_rad : g_.theta_hind_rad;
    spec.E_J = E;
    spec.I_kgm2 = I_;
    spec.rtol = p_.cvode_rtol;
    spec.atol_rad = p_.cvode_atol_rad;
    spec.record = true;
    CvodeSegmentResult r = cvode_segment(m_, spec);
    if (!r.reached) throw NumericsError("model", "CVODE found no contact in the segment");
    T.t_s = std::move(r.t_s);
    T.theta_rad = std::move(r.theta_rad);
    T.theta_end_rad = r.theta_end_rad;
  }
  T.duration_s = T.t_s.back();
  T.thetadot_rad_s.reserve(T.theta_rad.size());
  if (!empty_[k] && p_.integrator == Integrator::increments) {
    // The nodes' states are the constructor's: thetadot2 of each from its z and M.
    const double mg = m_.mass_kg * g_mps2;
    for (std::size_t j = 0; j < T.theta_rad.size(); ++j) {
      const double w2 = 2.0 * (E - mg * node_z_[k][j]) / node_M_[k][j];
      T.thetadot_rad_s.push_back(std::sqrt(std::max(0.0, w2)));
    }
  } else {
    for (double th : T.theta_rad) {
      T.thetadot_rad_s.push_back(std::sqrt(std::max(0.0, thetadot2(state(k, th), E))));
    }
  }
  return T;
}

}  // namespace quadwalk::model
