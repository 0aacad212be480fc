#pragma once
// Collision losses per step against limb phase for the three powering strategies (Fig. 5).

#include <string>
#include <vector>

#include "stages/model/linkage.hpp"
#include "stages/model/params.hpp"

namespace quadwalk::model {

// Fr used by the sweep when none is given: the paper does not state Fig. 5's speed; 0.25 is
// mid-range of its walking dogs (docs/stages/model.md, "Choices").
inline constexpr double kSweepDefaultFroude = 0.25;
inline constexpr double kSweepDefaultThetaHindDeg = 24.8;

// Fig. 5 panels, from Dog 3 (21.7 kg, back 0.52 m, hind leg 0.46 m):
// A fore-aft symmetric (fore leg 0.46 m, p = 0.5); B fore leg 0.47 m; C p = 0.6; D both.
// Throws std::invalid_argument for another letter.
Morphology fig5_panel(char panel);

struct SweepPoint {
  double phase_pct = 0;
  Strategy strategy = Strategy::immediate;
  double dE_hind_J = 0, dE_fore_J = 0, dE_step_J = 0;
  double E_total_J = 0;  // E0 of that strategy (same mean speed for all three)
};

// For each phase, every strategy (immediate, after_fore, after_hind) at the speed of the
// Froude number (V = sqrt(Fr g L_hind), T from Eq. 2). params.strategy is ignored.
std::vector<SweepPoint> collision_sweep(const Morphology& m, double theta_hind_rad, double froude,
                                        const std::vector<double>& phases_pct,
                                        const ModelParams& params);

// Phases from -50% to +50% in steps of step_pct (both ends included when they fall on a step).
std::vector<double> sweep_phases(double step_pct);

}  // namespace quadwalk::model
