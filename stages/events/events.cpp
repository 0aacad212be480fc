#include "stages/events/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {

std::string_view foot_name(Foot f) {
  switch (f) {
    case Foot::LH:
      return "LH";
    case Foot::RH:
      return "RH";
    case Foot::LF:
      return "LF";
    case Foot::RF:
      return "RF";
  }
  return "?";
}

namespace {

[[noreturn]] void fail(const std::string& message) {
  throw NumericsError("events", message);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string name(Foot f) {
  return std::string(foot_name(f));
}

void check_input(const EventsInput& in, const EventsParams& params) {
  const auto problems = params.validate();
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
    fail("invalid parameters: " + all);
  }
  if (!(std::isfinite(in.marker_rate_hz) && in.marker_rate_hz > 0.0)) {
    fail("marker_rate_hz must be > 0, got " + std::to_string(in.marker_rate_hz));
  }
  if (!std::isfinite(in.marker_t0_s)) fail("marker_t0_s must be finite");
  if (!(std::isfinite(in.force_t0_s) && std::isfinite(in.force_t_end_s) &&
        in.force_t_end_s > in.force_t0_s)) {
    fail("the force record span must be finite and non-empty, got " + fixed(in.force_t0_s, 3) +
         "-" + fixed(in.force_t_end_s, 3) + " s");
  }
  if (!(std::isfinite(in.hindlimb_m) && in.hindlimb_m > 0.0)) {
    fail("hindlimb length must be > 0 m, got " + std::to_string(in.hindlimb_m));
  }
  const Eigen::Index rows = in.trunk_m.rows();
  if (rows < 3) fail("the marker record needs at least 3 samples, got " + std::to_string(rows));
  auto check_shape = [&](const Eigen::MatrixXd& m, const std::string& who) {
    if (m.cols() != 3) {
      fail(who + " marker must have 3 columns (x, y, z), got " + std::to_string(m.cols()));
    }
    if (m.rows() != rows) {
      fail(who + " marker has " + std::to_string(m.rows()) + " samples, the trunk marker " +
           std::to_string(rows));
    }
  };
  check_shape(in.trunk_m, "trunk");
  for (Foot f : kAllFeet) check_shape(in.foot_m(f), "foot " + name(f));
}

// Trunk x at time t, interpolated linearly between the nearest valid samples
// on either side, provided they are no further apart than a bridgeable gap.
std::optional<double> trunk_x_at(const EventsInput& in, double t, double max_gap_s) {
  const Eigen::Index n = in.trunk_m.rows();
  const double u = (t - in.marker_t0_s) * in.marker_rate_hz;
  if (u < -1e-9 || u > static_cast<double>(n - 1) + 1e-9) return std::nullopt;
  const auto max_missing =
      static_cast<Eigen::Index>(std::floor(max_gap_s * in.marker_rate_hz + 1e-9));
  auto ok = [&](Eigen::Index i) { return std::isfinite(in.trunk_m(i, 0)); };
  const Eigen::Index i0 =
      std::clamp(static_cast<Eigen::Index>(std::floor(u + 1e-9)), Eigen::Index{0}, n - 1);
  if (ok(i0) && std::abs(u - static_cast<double>(i0)) < 1e-9) return in.trunk_m(i0, 0);
  Eigen::Index lo = i0;
  while (lo >= 0 && !ok(lo)) --lo;
  Eigen::Index hi = i0 + 1;
  while (hi < n && !ok(hi)) ++hi;
  if (lo < 0 || hi >= n || hi - lo - 1 > max_missing) return std::nullopt;
  const double w = (u - static_cast<double>(lo)) / static_cast<double>(hi - lo);
  return in.trunk_m(lo, 0) + w * (in.trunk_m(hi, 0) - in.trunk_m(lo, 0));
}

int direction_of_travel(const EventsInput& in, const EventsParams& params) {
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index i = 0; i < in.trunk_m.rows(); ++i) {
    if (!in.trunk_m.row(i).allFinite()) continue;
    if (first < 0) first = i;
    last = i;
  }
  if (first < 0) fail("trunk marker: no valid sample in the marker record (all NaN)");
  const double travel = in.trunk_m(last, 0) - in.trunk_m(first, 0);
  if (!(std::abs(travel) >= params.min_travel_m)) {
    fail("trunk marker moves only " + fixed(travel, 3) + " m along x over the record (less than " +
         fixed(params.min_travel_m, 3) + " m): direction of travel undetermined");
  }
  return travel > 0.0 ? +1 : -1;
}

// Duty factor from the complete stride of this foot nearest `centre_s`.
double duty_factor(const std::vector<FootContact>& c, double centre_s) {
  double best = kNaN;
  double best_dist = std::numeric_limits<double>::infinity();
  bool best_on_on = false;
  auto consider = [&](double df, double centre, bool on_on) {
    const double dist = std::abs(centre - centre_s);
    // on-to-on strides win ties, being the usual definition
    if (dist < best_dist - 1e-12 || (std::abs(dist - best_dist) <= 1e-12 && on_on && !best_on_on)) {
      best = df;
      best_dist = dist;
      best_on_on = on_on;
    }
  };
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    const FootContact& a = c[k];
    const FootContact& b = c[k + 1];
    if (std::isfinite(a.on_s) && std::isfinite(a.off_s) && std::isfinite(b.on_s)) {
      consider((a.off_s - a.on_s) / (b.on_s - a.on_s), 0.5 * (a.on_s + b.on_s), true);
    }
    if (std::isfinite(a.off_s) && std::isfinite(b.on_s) && std::isfinite(b.off_s)) {
      consider((b.off_s - b.on_s) / (b.off_s - a.off_s), 0.5 * (a.off_s + b.off_s), false);
    }
  }
  return best;
}

struct Step {
  Foot h1;
  double t1;
  Foot h2;
  double t2;
};

// Every hind contact followed by a contact of the other hind foot before the
// same foot lands again (otherwise a contact was missed and the pair is not
// a step).
std::vector<Step> hind_steps(const Gait& g) {
  std::vector<Step> steps;
  for (Foot h : {Foot::LH, Foot::RH}) {
    const auto& own = g.foot(h).contacts;
    const auto& other = g.foot(contralateral(h)).contacts;
    for (std::size_t k = 0; k < own.size(); ++k) {
      const double t1 = own[k].on_s;
      if (!std::isfinite(t1)) continue;
      double t2 = kNaN;
      for (const auto& c : other) {
        if (std::isfinite(c.on_s) && c.on_s > t1) {
          t2 = c.on_s;
          break;
        }
      }
      if (!std::isfinite(t2)) continue;
      bool own_again = false;
      for (std::size_t j = k + 1; j < own.size(); ++j) {
        if (std::isfinite(own[j].on_s) && own[j].on_s <= t2) own_again = true;
      }
      if (!own_again) steps.push_back({h, t1, contralateral(h), t2});
    }
  }
  std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.t1 < b.t1; });
  return steps;
}

std::string describe(const std::vector<Step>& steps) {
  std::string s;
  for (const auto& st : steps) {
    if (!s.empty()) s += ", ";
    s += name(st.h1) + " " + fixed(st.t1, 3) + " -> " + name(st.h2) + " " + fixed(st.t2, 3) + " s";
  }
  return s;
}

std::string describe_hind_contacts(const Gait& g) {
  std::string s;
  for (Foot h : {Foot::LH, Foot::RH}) {
    if (!s.empty()) s += "; ";
    s += name(h) + " on at";
    bool any = false;
    for (const auto& c : g.foot(h).contacts) {
      if (!std::isfinite(c.on_s)) continue;
      s += (any ? ", " : " ") + fixed(c.on_s, 3);
      any = true;
    }
    if (!any) s += " (none)";
  }
  return s + " s";
}

Step select_step(const Gait& g, const EventsInput& in, const EventsParams& p) {
  const auto steps = hind_steps(g);
  if (steps.empty()) {
    fail("no hind-to-contralateral-hind step in the marker record (" + describe_hind_contacts(g) +
         ")");
  }
  const double centre = 0.5 * (in.force_t0_s + in.force_t_end_s);
  const double eps = 1e-9;
  std::optional<Step> best;
  for (const auto& st : steps) {
    if (st.t1 - p.force_margin_s < in.force_t0_s - eps) continue;
    if (st.t2 + p.force_margin_s > in.force_t_end_s + eps) continue;
    const double dist = std::abs(0.5 * (st.t1 + st.t2) - centre);
    if (!best || dist < std::abs(0.5 * (best->t1 + best->t2) - centre)) best = st;
  }
  if (!best) {
    fail("force record " + fixed(in.force_t0_s, 2) + "-" + fixed(in.force_t_end_s, 2) +
         " s does not cover any full hind-to-contralateral-hind step with " +
         fixed(p.force_margin_s, 2) + " s margin; steps found: " + describe(steps));
  }
  return *best;
}

}  // namespace

const Eigen::MatrixXd& EventsInput::foot_m(Foot f) const {
  switch (f) {
    case Foot::LH:
      return LH_m;
    case Foot::RH:
      return RH_m;
    case Foot::LF:
      return LF_m;
    case Foot::RF:
      return RF_m;
  }
  return LH_m;
}

Gait run_events(const EventsInput& in, const EventsParams& params) {
  check_input(in, params);
  Gait g;
  g.direction = direction_of_travel(in, params);

  for (Foot f : kAllFeet) {
    const FootContacts fc =
        detect_contacts(in.foot_m(f), in.marker_rate_hz, in.marker_t0_s, params);
    if (fc.valid_samples == 0) {
      fail("foot " + name(f) + ": marker never seen (all samples missing)");
    }
    if (fc.contacts.empty()) fail("foot " + name(f) + ": no contact found in the marker record");
    g.feet[foot_index(f)].contacts = fc.contacts;
    g.feet[foot_index(f)].stance_height_m = fc.stance_height_m;
  }

  const Step st = select_step(g, in, params);
  g.H1_foot = st.h1;
  g.H1_s = st.t1;
  g.H2_foot = st.h2;
  g.H2_s = st.t2;
  g.step_s = st.t2 - st.t1;
  g.T_s = 2.0 * g.step_s;  // stride = two steps (left-right symmetry)

  // F1 for the limb phase (Eq. 1).
  std::optional<std::pair<Foot, double>> f1;
  for (Foot f : {Foot::LF, Foot::RF}) {
    for (const auto& c : g.foot(f).contacts) {
      if (!std::isfinite(c.on_s)) continue;
      if (params.phase_window == "after") {
        if (c.on_s >= g.H1_s && (!f1 || c.on_s < f1->second)) f1 = {f, c.on_s};
      } else if (!f1 || std::abs(c.on_s - g.H1_s) < std::abs(f1->second - g.H1_s)) {
        f1 = {f, c.on_s};
      }
    }
  }
  if (params.phase_window == "after" && f1 && f1->second >= g.H2_s) f1.reset();
  if (!f1) {
    fail("no fore-foot contact between H1 (" + name(g.H1_foot) + " " + fixed(g.H1_s, 3) +
         " s) and H2 (" + name(g.H2_foot) + " " + fixed(g.H2_s, 3) +
         " s): a fore-foot contact was not detected");
  }
  g.F1_foot = f1->first;
  g.F1_s = f1->second;
  g.phase_pct = 100.0 * (g.F1_s - g.H1_s) / g.T_s;

  // Mean horizontal speed over the step from the trunk marker.
  const auto x1 = trunk_x_at(in, g.H1_s, params.max_gap_s);
  const auto x2 = trunk_x_at(in, g.H2_s, params.max_gap_s);
  if (!x1 || !x2) {
    fail("trunk marker missing at " + std::string(!x1 ? "H1 (" : "H2 (") +
         fixed(!x1 ? g.H1_s : g.H2_s, 3) + " s): cannot compute the mean speed V");
  }
  const double dx = *x2 - *x1;
  if (dx * g.direction <= 0.0) {
    fail("trunk marker moves against the direction of travel over the analysed step (" +
         fixed(dx, 3) + " m from H1 to H2)");
  }
  g.V_mps = std::abs(dx) / g.step_s;

  const double sin_theta = g.V_mps * g.T_s / (4.0 * in.hindlimb_m);  // (Eq. 2)
  if (!(sin_theta <= 1.0)) {
    fail("V T / (4 L_hind) = " + fixed(sin_theta, 3) + " > 1 (V = " + fixed(g.V_mps, 3) +
         " m/s, T = " + fixed(g.T_s, 3) + " s, L_hind = " + fixed(in.hindlimb_m, 3) +
         " m): theta_hind (Eq. 2) undefined; check the hindlimb length");
  }
  g.theta_hind_rad = std::asin(sin_theta);
  g.froude = g.V_mps * g.V_mps / (g_mps2 * in.hindlimb_m);

  g.window_start_s = g.H1_s;
  g.window_end_s = g.H1_s + g.T_s;
  for (Foot f : kAllFeet) {
    auto& fg = g.feet[foot_index(f)];
    fg.duty_factor = duty_factor(fg.contacts, 0.5 * (g.window_start_s + g.window_end_s));
    for (const auto& c : fg.contacts) {
      const double on = std::isfinite(c.on_s) ? c.on_s : -std::numeric_limits<double>::infinity();
      const double off = std::isfinite(c.off_s) ? c.off_s : std::numeric_limits<double>::infinity();
      if (on < g.window_end_s && off > g.window_start_s) {
        g.window_contacts[foot_index(f)].push_back(c);
      }
    }
  }
  return g;
}

}  // namespace quadwalk
