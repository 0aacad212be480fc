#include "synthetic_gait.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "stages/common/constants.hpp"

namespace quadwalk::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// First contact time of each foot relative to the reference LH contact.
double foot_offset_s(const GaitSpec& s, Foot f) {
  switch (f) {
    case Foot::LH:
      return 0.0;
    case Foot::RH:
      return 0.5 * s.T_s;
    case Foot::LF:
      return s.phase_pct / 100.0 * s.T_s;
    case Foot::RF:
      return s.phase_pct / 100.0 * s.T_s + 0.5 * s.T_s;
  }
  return 0.0;
}

double swing_x(SwingProfile p, double s) {
  if (p == SwingProfile::arc) return 0.5 * (1.0 - std::cos(pi * s));
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

// Position of foot f at time t: stance k from on_k to on_k + duty T at a
// fixed spot (under the hip or shoulder at mid-stance), then a swing of one
// stride length V T to the next spot.
Eigen::Vector3d foot_position(const GaitSpec& s, Foot f, double t) {
  const double a = s.first_LH_on_s + foot_offset_s(s, f);
  const double k = std::floor((t - a) / s.T_s);
  const double on = a + k * s.T_s;
  const double off = on + s.duty * s.T_s;
  const double hip_offset_m = is_hind(f) ? -0.30 : 0.30;
  const double lateral_m = (f == Foot::LH || f == Foot::LF) ? 0.10 : -0.10;
  const double x_stance = s.V_mps * (on + 0.5 * s.duty * s.T_s) + hip_offset_m;
  const double z_ground = 0.015;  // marker centre above the floor
  double x = x_stance;
  double z = z_ground;
  if (t >= off) {
    const double u = (t - off) / ((1.0 - s.duty) * s.T_s);
    x = x_stance + s.V_mps * s.T_s * swing_x(s.profile, u);
    z = z_ground + s.swing_height_m * std::sin(pi * u);
  }
  return {s.direction * x, lateral_m, z};
}

Eigen::Vector3d trunk_position(const GaitSpec& s, double t) {
  // Speed V (1 + speed_fluct cos(4 pi t / T)): one full fluctuation per step,
  // so the mean over any step is exactly V.
  const double w = 4.0 * pi / s.T_s;
  const double x = s.V_mps * t + s.speed_fluct * s.V_mps / w * std::sin(w * t);
  const double z = 0.55 + 0.005 * std::sin(w * t);
  return {s.direction * x, 0.0, z};
}

}  // namespace

void filtfilt_butter2(Eigen::MatrixXd& m, double cutoff_hz, double rate_hz) {
  // Cutoff corrected for the double pass (Winter): the forward-backward
  // cascade is -3 dB at cutoff_hz, as the filter stage's default reading.
  const double C = std::pow(std::sqrt(2.0) - 1.0, 0.25);
  const double K = std::tan(pi * cutoff_hz / rate_hz) / C;
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * K + K * K);
  const double b0 = K * K * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (K * K - 1.0) * norm;
  const double a2 = (1.0 - std::sqrt(2.0) * K + K * K) * norm;
  auto pass = [&](std::vector<double>& x) {  // direct form II transposed, steady-state start
    double z2 = (b2 - a2) * x.front();
    double z1 = (b1 - a1) * x.front() + z2;
    for (double& v : x) {
      const double in = v;
      const double y = b0 * in + z1;
      z1 = b1 * in - a1 * y + z2;
      z2 = b2 * in - a2 * y;
      v = y;
    }
  };
  const Eigen::Index n = m.rows();
  const Eigen::Index pad = std::min<Eigen::Index>(n - 1, 120);
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    std::vector<double> x;
    for (Eigen::Index i = pad; i >= 1; --i) x.push_back(2.0 * m(0, c) - m(i, c));
    for (Eigen::Index i = 0; i < n; ++i) x.push_back(m(i, c));
    for (Eigen::Index i = n - 2; i >= n - 1 - pad; --i) x.push_back(2.0 * m(n - 1, c) - m(i, c));
    pass(x);
    std::reverse(x.begin(), x.end());
    pass(x);
    std::reverse(x.begin(), x.end());
    for (Eigen::Index i = 0; i < n; ++i) m(i, c) = x[static_cast<std::size_t>(i + pad)];
  }
}

Eigen::MatrixXd& marker(EventsInput& in, Foot f) {
  return in.foot_m(f);
}

SyntheticGait make_gait(const GaitSpec& s) {
  SyntheticGait g;
  EventsInput& in = g.input;
  const auto n = static_cast<Eigen::Index>(std::llround(s.duration_s * s.rate_hz)) + 1;
  const double t_end = s.t0_s + static_cast<double>(n - 1) / s.rate_hz;
  in.marker_rate_hz = s.rate_hz;
  in.marker_t0_s = s.t0_s;
  in.force_t0_s = s.force_t0_s;
  in.force_t_end_s = s.force_t_end_s;
  in.hindlimb_m = s.hindlimb_m;
  in.trunk_m.resize(n, 3);
  for (Foot f : kAllFeet) marker(in, f).resize(n, 3);

  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = s.t0_s + static_cast<double>(i) / s.rate_hz;
    in.trunk_m.row(i) = trunk_position(s, t).transpose();
    for (Foot f : kAllFeet) marker(in, f).row(i) = foot_position(s, f, t).transpose();
  }
  auto perturb = [&](Eigen::MatrixXd& m) {
    if (s.noise_m > 0.0) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        for (Eigen::Index c = 0; c < 3; ++c) m(i, c) += s.noise_m * noise(rng);
      }
    }
    if (s.smooth_hz > 0.0) filtfilt_butter2(m, s.smooth_hz, s.rate_hz);
  };
  perturb(in.trunk_m);
  for (Foot f : kAllFeet) perturb(marker(in, f));

  for (Foot f : kAllFeet) {
    const double a = s.first_LH_on_s + foot_offset_s(s, f);
    const double k0 = std::floor((s.t0_s - a) / s.T_s) - 1.0;
    for (double k = k0;; k += 1.0) {
      const double on = a + k * s.T_s;
      const double off = on + s.duty * s.T_s;
      if (on > t_end) break;
      if (off < s.t0_s) continue;
      g.truth[foot_index(f)].push_back({on >= s.t0_s ? on : kNaN, off <= t_end ? off : kNaN});
    }
  }
  return g;
}

void blank(SyntheticGait& g, Foot f, double t_s, int frames) {
  Eigen::MatrixXd& m = marker(g.input, f);
  const auto i0 =
      static_cast<Eigen::Index>(std::llround((t_s - g.input.marker_t0_s) * g.input.marker_rate_hz));
  for (Eigen::Index i = std::max<Eigen::Index>(0, i0);
       i < std::min<Eigen::Index>(m.rows(), i0 + frames); ++i) {
    m.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

namespace {
const FootContact* nearest(const std::vector<FootContact>& truth, double t, bool on) {
  const FootContact* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& c : truth) {
    const double v = on ? c.on_s : c.off_s;
    if (!std::isfinite(v)) continue;
    if (std::abs(v - t) < best_d) {
      best_d = std::abs(v - t);
      best = &c;
    }
  }
  return best;
}
}  // namespace

const FootContact* nearest_on(const std::vector<FootContact>& truth, double t) {
  return nearest(truth, t, true);
}
const FootContact* nearest_off(const std::vector<FootContact>& truth, double t) {
  return nearest(truth, t, false);
}

EventErrors compare_events(const Gait& gait, const SyntheticGait& g, double hit_frames) {
  EventErrors e;
  const double rate = g.input.marker_rate_hz;
  const double t_first = g.input.marker_t0_s;
  const double t_last = t_first + static_cast<double>(g.input.trunk_m.rows() - 1) / rate;
  for (Foot f : kAllFeet) {
    const auto& truth = g.truth[foot_index(f)];
    const auto& found = gait.foot(f).contacts;
    for (const auto& c : found) {
      if (std::isfinite(c.on_s)) {
        const double err = (c.on_s - nearest_on(truth, c.on_s)->on_s) * rate;
        e.max_on_frames = std::max(e.max_on_frames, std::abs(err));
        e.mean_on_frames += err;
        ++e.detected_on;
      }
      if (std::isfinite(c.off_s)) {
        const double err = (c.off_s - nearest_off(truth, c.off_s)->off_s) * rate;
        e.max_off_frames = std::max(e.max_off_frames, std::abs(err));
        e.mean_off_frames += err;
        ++e.detected_off;
      }
    }
    for (const auto& c : truth) {
      for (const double t : {c.on_s, c.off_s}) {
        if (!(t > t_first + 0.1 && t < t_last - 0.1)) continue;
        const bool is_on = (t == c.on_s);
        bool hit = false;
        for (const auto& d : found) {
          const double v = is_on ? d.on_s : d.off_s;
          if (std::isfinite(v) && std::abs(v - t) * rate <= hit_frames) hit = true;
        }
        if (!hit) ++e.missed;
      }
    }
  }
  if (e.detected_on > 0) e.mean_on_frames /= e.detected_on;
  if (e.detected_off > 0) e.mean_off_frames /= e.detected_off;
  return e;
}

}  // namespace quadwalk::test
