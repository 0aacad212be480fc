#include "stages/simulate/params.hpp"

#include <fmt/core.h>

namespace quadwalk::simulate {

namespace {

void positive(std::vector<std::string>& e, double v, const char* key) {
  if (!(v > 0)) e.push_back(fmt::format("{} must be > 0, got {}", key, v));
}
void non_negative(std::vector<std::string>& e, double v, const char* key) {
  if (!(v >= 0)) e.push_back(fmt::format("{} must be >= 0, got {}", key, v));
}

}  // namespace

std::vector<std::string> MeasurementParams::validate() const {
  std::vector<std::string> e;
  positive(e, force_rate_hz, "measurement.force_rate_hz");
  positive(e, marker_rate_hz, "measurement.marker_rate_hz");
  non_negative(e, force_noise_N, "measurement.force_noise_N");
  non_negative(e, plate_offset_Fx_max_N, "measurement.plate_offset_Fx_max_N");
  non_negative(e, plate_offset_Fz_max_N, "measurement.plate_offset_Fz_max_N");
  non_negative(e, mains_hum_N, "measurement.mains_hum_N");
  positive(e, mains_hz, "measurement.mains_hz");
  if (!(mains_hum_fraction >= 0 && mains_hum_fraction <= 1)) {
    e.push_back(fmt::format("measurement.mains_hum_fraction must be in [0, 1], got {}",
                            mains_hum_fraction));
  }
  non_negative(e, marker_noise_m, "measurement.marker_noise_m");
  if (gaps_per_trial < 0) e.push_back("measurement.gaps_per_trial must be >= 0");
  if (gap_min_frames < 1 || gap_max_frames < gap_min_frames) {
    e.push_back(
        fmt::format("measurement.gap_min_frames ({}) must be >= 1 and <= gap_max_frames ({})",
                    gap_min_frames, gap_max_frames));
  }
  return e;
}

std::vector<std::string> FeetParams::validate() const {
  std::vector<std::string> e;
  positive(e, swing_height_frac, "feet.swing_height_frac");
  positive(e, touchdown_accel_mps2, "feet.touchdown_accel_mps2");
  non_negative(e, stance_marker_z_m, "feet.stance_marker_z_m");
  non_negative(e, half_width_frac, "feet.half_width_frac");
  non_negative(e, lateral_force_frac, "feet.lateral_force_frac");
  return e;
}

std::vector<std::string> DogSimParams::validate() const {
  std::vector<std::string> e;
  if (n_trials < 1) e.push_back(fmt::format("n_trials must be >= 1, got {}", n_trials));
  if (!(froude_min > 0 && froude_max >= froude_min)) {
    e.push_back(fmt::format("froude range [{}, {}] must be positive and increasing", froude_min,
                            froude_max));
  }
  if (!(theta_hind_mean_deg > 0 && theta_hind_mean_deg < 60)) {
    e.push_back(fmt::format("theta_hind_deg.mean must be in (0, 60), got {}", theta_hind_mean_deg));
  }
  non_negative(e, theta_hind_sd_deg, "theta_hind_deg.sd");
  if (!(theta_speed_corr >= 0 && theta_speed_corr <= 1)) {
    e.push_back(
        fmt::format("theta_hind_deg.speed_corr must be in [0, 1], got {}", theta_speed_corr));
  }
  if (!(phase_mean_pct > 0 && phase_mean_pct < 50)) {
    e.push_back(fmt::format("phase_pct.mean must be in (0, 50), got {}", phase_mean_pct));
  }
  non_negative(e, phase_sd_pct, "phase_pct.sd");
  non_negative(e, compression_ratio_sd, "compliance.cr_sd");
  for (double fr : {froude_min, froude_max}) {
    const double d = duty_factor(fr);
    if (!(d > 0.5 && d + fore_duty_extra < 0.9)) {
      e.push_back(
          fmt::format("duty factor {:.3f} at Froude {} must be in (0.5, 0.9) (walking)", d, fr));
    }
  }
  if (gait != "vaulting" && gait != "bouncing") {
    e.push_back(fmt::format("compliance.gait must be vaulting or bouncing, got '{}'", gait));
  }
  return e;
}

std::vector<std::string> StudySimParams::validate() const {
  std::vector<std::string> e = measurement.validate();
  for (auto& s : feet.validate()) e.push_back(s);
  for (const auto& d : dogs) {
    for (auto& s : d.validate()) e.push_back(d.dog_file + ": " + s);
  }
  return e;
}

}  // namespace quadwalk::simulate
