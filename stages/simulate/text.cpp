#include "stages/simulate/text.hpp"

#include <fmt/core.h>

#include <cmath>

namespace quadwalk::simulate {

std::string format_grf_csv(const SimulatedTrial& t) {
  std::string s = "time,Fx,Fy,Fz\n";
  for (Eigen::Index i = 0; i < t.force_N.rows(); ++i) {
    s += fmt::format("{:.3f},{:.3f},{:.3f},{:.3f}\n", static_cast<double>(i) / t.force_rate_hz,
                     t.force_N(i, 0), t.force_N(i, 1), t.force_N(i, 2));
  }
  return s;
}

std::string format_markers_csv(const SimulatedTrial& t) {
  std::string s = "time";
  for (const auto& n : t.marker_names) s += fmt::format(",{0}_x,{0}_y,{0}_z", n);
  s += "\n";
  const Eigen::Index rows = t.markers_m.empty() ? 0 : t.markers_m[0].rows();
  for (Eigen::Index i = 0; i < rows; ++i) {
    s += fmt::format("{:.5f}", static_cast<double>(i) / t.marker_rate_hz);
    for (const auto& m : t.markers_m) {
      for (Eigen::Index c = 0; c < 3; ++c) {
        s += std::isfinite(m(i, c)) ? fmt::format(",{:.5f}", m(i, c)) : std::string(",");
      }
    }
    s += "\n";
  }
  return s;
}

std::string format_trial_yaml(const SimulatedTrial& t, const std::string& provenance) {
  const Truth& r = t.truth;
  const TrialSpec& sp = t.spec;
  std::string s;
  s += fmt::format("dog: {}\nspeed_label: {}\n", sp.dog, sp.speed_label);
  s += fmt::format("notes: synthetic trial ({}); docs/stages/simulate.md\n", provenance);
  s += "truth:  # what the generator put in; the noise-free values\n";
  s += fmt::format("  direction: {}\n", r.direction > 0 ? "+x" : "-x");
  auto num = [&](const char* key, double v, const char* comment = "") {
    s += fmt::format("  {}: {:.9g}{}\n", key, v, comment);
  };
  num("mass_kg", r.mass_kg);
  num("V_mps", r.V_mps);
  num("T_s", r.T_s);
  num("phase_pct", r.phase_pct);
  num("theta_hind_deg", r.theta_hind_deg, "  # Eq. 2");
  num("froude", r.froude);
  num("duty_factor_hind", r.duty_hind);
  num("duty_factor_fore", r.duty_fore);
  num("H1_s", r.H1_s, "  # LH contact starting the analysed step");
  num("H2_s", r.H2_s);
  num("F1_s", r.F1_s);
  num("ER", r.ER, "  # Eq. 8 over the noise-free stride");
  num("Ep_amp_J", r.Ep_amp_J);
  num("Ek_amp_J", r.Ek_amp_J);
  num("Ep_amp_mod_J", r.Ep_amp_mod_J, "  # stiff-limbed 4-bar model, default settings");
  num("CR", r.CR, "  # Eq. 9");
  num("CR_target", r.cr_target, "  # the compliance law");
  num("shape_q", r.shape_q, "  # vertical force shape factor of every limb");
  num("fore_aft_kx", r.kx);
  num("Fx_offset_N", r.Fx_offset_N, "  # plate offsets, lab axes");
  num("Fz_offset_N", r.Fz_offset_N);
  num("mains_hum_N", r.hum_N);
  s += fmt::format("  marker_gaps: {}\n", r.marker_gaps);
  s += "  contacts:  # [on_s, off_s] of every stance overlapping the record\n";
  for (std::size_t f = 0; f < 4; ++f) {
    s += fmt::format("    {}: [", kFeet[f]);
    for (std::size_t k = 0; k < r.contacts[f].size(); ++k) {
      s += fmt::format("{}[{:.6f}, {:.6f}]", k ? ", " : "", r.contacts[f][k].on_s,
                       r.contacts[f][k].off_s);
    }
    s += "]\n";
  }
  return s;
}

}  // namespace quadwalk::simulate
