#include "stages/model/limit.hpp"

#include <cmath>
#include <limits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/step_model.hpp"

namespace quadwalk::model {

WalkingLimit walking_limit(const Morphology& m, double theta_hind_rad, double phase_pct,
                           const ModelParams& params) {
  ModelParams p = params;
  p.strategy = Strategy::immediate;
  const StepModel sm(m, theta_hind_rad, phase_pct, p);
  const double mass = m.mass_kg, mg = mass * g_mps2;
  // E at which a_z(theta) = -g: with A = 2 z'' / M - z' M' / M^2 < 0,
  // E*(theta) = m g z + g (1 - m z'^2 / M) / (-A); +inf where A >= 0 (a_z rises with speed).
  auto E_star = [&](const LinkageState& s) {
    const double M = sm.M(s), dM = sm.dM(s);
    const double zp = s.dcom.y(), zpp = s.d2com.y();
    const double A = 2.0 * zpp / M - zp * dM / (M * M);
    if (!(A < 0.0)) return kInf;
    return mg * s.com_m.y() + g_mps2 * (1.0 - mass * zp * zp / M) / (-A);
  };
  WalkingLimit w;
  double E_lim = kInf;
  for (int k = 0; k < 2; ++k) {
    if (sm.segment_empty(k)) continue;
    const auto ex = sm.minimum(k, E_star);  // the lowest energy at which a_z reaches -g
    if (ex[0] < E_lim) {
      E_lim = ex[0];
      w.theta_hind_at_rad = ex[1];
      w.segment = k;
      const double a = k == 0 ? -theta_hind_rad : sm.geometry().theta_contact_rad;
      const double b = k == 0 ? sm.geometry().theta_contact_rad : theta_hind_rad;
      w.at_contact = std::abs(ex[1] - a) < 1e-9 || std::abs(ex[1] - b) < 1e-9;
    }
  }
  if (!std::isfinite(E_lim)) {
    throw NumericsError("model", "the vertical acceleration never reaches -g: no walking limit");
  }
  if (!(E_lim > mg * sm.z_max_m())) {
    throw NumericsError("model", "a_z reaches -g below the energy needed to walk at all");
  }
  const double t_step = sm.step_time(E_lim, Strategy::immediate);
  if (!std::isfinite(t_step)) throw NumericsError("model", "walking limit: no step time");
  w.E_total_J = E_lim;
  w.V_mps = sm.geometry().step_m / t_step;
  w.T_s = 2.0 * t_step;
  w.froude_limit = w.V_mps * w.V_mps / (g_mps2 * m.hindlimb_m);
  return w;
}

}  // namespace quadwalk::model
