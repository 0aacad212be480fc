#pragma once
// The model stage's declaration (stages/common/stage.hpp): the stiff-limbed passive 4-bar
// linkage model matched to the trial's speed, stride period and phase, its collision losses
// (Eqs 4-6) and the compression ratios CR (Eq. 9) and CR_biped (Eq. 10) against the observed
// Ep amplitude. Group /model; docs/stages/model.md.

#include <limits>
#include <string>
#include <vector>

#include "stages/common/stage.hpp"
#include "stages/model/model.hpp"

namespace quadwalk {

// The model stage's settings: the model's own (ModelParams) and where the COM sits on the back.
struct ModelStageParams {
  model::ModelParams model;
  // Fraction of the back length from hip to the COM (the paper's p = 0.6, after Jayes and
  // Alexander 1978; Lee et al. 1999; Griffin et al. 2004). Set at the top of a dog file or of
  // a study's defaults (key mass_bias_p), as the dog's property it is.
  double mass_bias_p = 0.6;

  std::vector<std::string> validate() const;
};

// What the model stage stores in /model and reads back: the matched run's results, its
// contacts and its series on the observed stride's time base (/com's t_s).
struct MatchedModel {
  model::Strategy strategy = model::Strategy::immediate;
  model::Integrator integrator = model::Integrator::increments;
  double I_kgm2 = 0, E_total_J = 0;
  double theta_hind_rad = 0, theta_fore_rad = 0;
  double phase_geom_pct = 0, phase_time_pct = 0;
  double V_model_mps = 0;
  double Ep_amp_mod_J = 0, Ek_amp_J = 0, Erot_amp_J = 0;
  double dE_hind_J = 0, dE_fore_J = 0, dE_step_J = 0;
  double az_min_mps2 = 0;
  std::vector<model::ContactEvent> contacts;
  model::StrideSeries series;
  std::vector<double> P_com_W;  // Eq. 7 on the model's stride (energetics' com_power_W)
  // Eq. 9 and Eq. 10 against the observed Ep amplitude; NaN when the model was run alone.
  double compression_ratio = std::numeric_limits<double>::quiet_NaN();
  double compression_ratio_biped = std::numeric_limits<double>::quiet_NaN();
  // The walking limit's Froude number at this trial's theta_hind and phase (`quadwalk limit`),
  // found only when the matched model ran past it (az_min_mps2 <= -g: gravity could no longer
  // keep the stiff-legged body on its feet); NaN otherwise.
  double froude_limit = std::numeric_limits<double>::quiet_NaN();
};

// The warning for a model run past the walking limit, or "" when it stayed within it.
std::string walking_limit_warning(const MatchedModel& m);

// The stored form of a model run sampled on `series` (its own or another time base); the
// compression ratios are left NaN (`quadwalk model` writes its runs through the same layout).
MatchedModel matched_model(const model::ModelOutput& run, model::StrideSeries series);

const StageDecl& model_stage();

}  // namespace quadwalk
