#pragma once
// Shared inputs of the model tests: Dog 3 of the paper's Table 1 and its 'moderate' trial.

#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/model/model.hpp"

namespace quadwalk::model::testing {

inline Morphology dog3() {
  return Morphology{0.46, 0.47, 0.52, 21.7, 0.6};
}

inline double deg(double d) {
  return d * pi / 180.0;
}

// A matched-run input at Froude number fr with theta_hind held (T from Eq. 2).
inline ModelInput input_at(const Morphology& m, double theta_hind_deg, double phase_pct,
                           double fr) {
  ModelInput in;
  in.morph = m;
  in.V_mps = std::sqrt(fr * g_mps2 * m.hindlimb_m);
  in.T_s = 4.0 * m.hindlimb_m * std::sin(deg(theta_hind_deg)) / in.V_mps;
  in.phase_pct = phase_pct;
  return in;
}

}  // namespace quadwalk::model::testing
