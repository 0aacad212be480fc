#pragma once
// The walking limit (Results): raising speed at fixed theta_hind and phase, the Froude number
// at which the model's vertical acceleration between contacts first reaches -g, so gravity can
// no longer keep the stiff-legged body on its feet.

#include "stages/model/linkage.hpp"
#include "stages/model/params.hpp"

namespace quadwalk::model {

struct WalkingLimit {
  double froude_limit = 0;       // Fr = V^2 / (g L_hind) at the limit
  double V_mps = 0, T_s = 0;     // speed there; T from Eq. 2 at the held theta_hind
  double E_total_J = 0;          // constant total energy there (immediate recovery)
  double theta_hind_at_rad = 0;  // hind angle where a_z first reaches -g
  int segment = 0;               // 0: between hind and fore contact; 1: after the fore contact
  bool at_contact = false;       // the limiting point is just before or after a contact
};

// Uses the immediate-recovery (constant energy) model, as the paper's Fig. 3 does.
// The vertical acceleration between contacts is affine in the total energy E,
// a_z = (E - m g z) A(theta) - m g z'^2 / M, so the limit is the smallest E over theta at which
// it equals -g; the speed then follows from the step time at that E.
WalkingLimit walking_limit(const Morphology& m, double theta_hind_rad, double phase_pct,
                           const ModelParams& params);

inline double froude_limit(const Morphology& m, double theta_hind_rad, double phase_pct,
                           const ModelParams& params = {}) {
  return walking_limit(m, theta_hind_rad, phase_pct, params).froude_limit;
}

}  // namespace quadwalk::model
