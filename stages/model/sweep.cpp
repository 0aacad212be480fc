#include "stages/model/sweep.hpp"

#include <cmath>
#include <stdexcept>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/step_model.hpp"

namespace quadwalk::model {

Morphology fig5_panel(char panel) {
  Morphology m{0.46, 0.46, 0.52, 21.7, 0.5};
  switch (panel) {
    case 'A':
      break;
    case 'B':
      m.forelimb_m = 0.47;
      break;
    case 'C':
      m.p = 0.6;
      break;
    case 'D':
      m.forelimb_m = 0.47;
      m.p = 0.6;
      break;
    default:
      throw std::invalid_argument(std::string("panel must be A, B, C or D (got '") + panel + "')");
  }
  return m;
}

std::vector<double> sweep_phases(double step_pct) {
  if (!(step_pct > 0.0 && step_pct <= 100.0)) {
    throw std::invalid_argument("phase step must be in (0, 100] %");
  }
  std::vector<double> out;
  const auto n = static_cast<long>(std::floor(100.0 / step_pct + 1e-9));
  for (long i = 0; i <= n; ++i) out.push_back(-50.0 + static_cast<double>(i) * step_pct);
  return out;
}

std::vector<SweepPoint> collision_sweep(const Morphology& m, double theta_hind_rad, double froude,
                                        const std::vector<double>& phases_pct,
                                        const ModelParams& params) {
  if (!(froude > 0.0 && std::isfinite(froude))) {
    throw NumericsError("model", "sweep Froude number must be positive");
  }
  const double V = std::sqrt(froude * g_mps2 * m.hindlimb_m);
  const double T = 4.0 * m.hindlimb_m * std::sin(theta_hind_rad) / V;  // Eq. 2 for T
  std::vector<SweepPoint> out;
  out.reserve(3 * phases_pct.size());
  for (double ph : phases_pct) {
    const StepModel sm(m, theta_hind_rad, ph, params);
    for (Strategy s : {Strategy::immediate, Strategy::after_fore, Strategy::after_hind}) {
      const double E0 = sm.solve_energy(0.5 * T, s);
      const StepLevels L = sm.levels(E0, s);
      out.push_back({ph, s, L.dE_hind_J, L.dE_fore_J, L.dE_hind_J + L.dE_fore_J, E0});
    }
  }
  return out;
}

}  // namespace quadwalk::model
