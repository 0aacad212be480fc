// The planner: a dog's trials from its gait laws (docs/stages/simulate.md).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "stages/common/constants.hpp"
#include "stages/simulate/simulate.hpp"

namespace quadwalk::simulate {

namespace {

// Shifts and scales v to sample mean 0 and sample s.d. 1 (n - 1), so a
// dog's trials have exactly the mean and s.d. its laws ask for.
void standardize(std::vector<double>& v) {
  if (v.size() < 2) {
    std::fill(v.begin(), v.end(), 0.0);
    return;
  }
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / (n - 1.0));
  for (double& x : v) x = sd > 0 ? (x - mean) / sd : 0.0;
}

std::uint64_t hash_text(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string speed_label(double froude) {
  if (froude < 0.12) return "very slow";
  if (froude < 0.2) return "slow";
  if (froude < 0.3) return "moderate";
  return "brisk";
}

}  // namespace

std::vector<TrialSpec> plan_dog(const std::string& dog_id, const Morph& morph,
                                const DogSimParams& dog, const StudySimParams& study,
                                std::uint64_t seed) {
  const std::size_t n = static_cast<std::size_t>(dog.n_trials);
  Rng rng(mix_seed(seed, hash_text(dog_id)));
  // Speeds spread evenly over the Froude range, each jittered within its slot.
  std::vector<double> froude(n), z_speed(n), z_theta(n), z_phase(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double slot =
        (static_cast<double>(i) + 0.5 + 0.5 * (rng.uniform() - 0.5)) / static_cast<double>(n);
    froude[i] = dog.froude_min + (dog.froude_max - dog.froude_min) * slot;
    z_speed[i] = static_cast<double>(i);
  }
  standardize(z_speed);
  for (std::size_t i = 0; i < n; ++i) z_theta[i] = rng.normal();
  for (std::size_t i = 0; i < n; ++i) z_phase[i] = rng.normal();
  standardize(z_theta);
  standardize(z_phase);
  const double rho = dog.theta_speed_corr;
  for (std::size_t i = 0; i < n; ++i) {
    z_theta[i] = rho * z_speed[i] + std::sqrt(1.0 - rho * rho) * z_theta[i];
  }
  standardize(z_theta);
  // Drawn last, so adding scatter leaves the kinematics as they were.
  std::vector<double> z_cr(n, 0.0);
  if (dog.compression_ratio_sd > 0.0) {
    for (std::size_t i = 0; i < n; ++i) z_cr[i] = rng.normal();
  }

  std::vector<TrialSpec> out;
  for (std::size_t i = 0; i < n; ++i) {
    TrialSpec s;
    s.dog = dog_id;
    s.name = fmt::format("trial_{:02d}", i + 1);
    s.morph = morph;
    s.froude = froude[i];
    s.speed_label = speed_label(froude[i]);
    s.V_mps = std::sqrt(froude[i] * g_mps2 * morph.hindlimb_m);
    const double theta_rad =
        (dog.theta_hind_mean_deg + dog.theta_hind_sd_deg * z_theta[i]) * pi / 180.0;
    // Stride frequency V / (4 L_hind sin theta_hind): Eq. 2 read backwards.
    s.T_s = 4.0 * morph.hindlimb_m * std::sin(theta_rad) / s.V_mps;
    s.phase_pct = dog.phase_mean_pct + dog.phase_sd_pct * z_phase[i];
    s.duty_hind = dog.duty_factor(froude[i]);
    s.duty_fore = s.duty_hind + dog.fore_duty_extra;
    s.kx = dog.fore_aft(froude[i]);
    s.hind_propulsion_frac = dog.hind_propulsion_frac;
    s.direction = (study.measurement.alternate_direction && i % 2 == 1) ? -1 : +1;
    s.measurement = study.measurement;
    s.feet = study.feet;
    s.seed = mix_seed(seed, mix_seed(hash_text(dog_id), i + 1));
    s.cr_target =
        std::max(0.2, dog.compression_ratio(froude[i]) + dog.compression_ratio_sd * z_cr[i]);
    s.shape_q = solve_shape_factor(s, s.cr_target * model_Ep_amp(s), dog.gait == "vaulting");
    out.push_back(s);
  }
  return out;
}

}  // namespace quadwalk::simulate
