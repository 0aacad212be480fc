#pragma once
// The uncertainty stage (docs/stages/uncertainty.md): per trial, the Monte Carlo draws of the
// measurement model and the processing choices varied one at a time, each a re-run of the
// stages before it in memory (run_chain). Declared here rather than in stages/ because a draw
// runs the pipeline's chain, which stages/ may not call; its pure parts (the measurement model,
// the intervals) are in stages/uncertainty. An optional stage: off unless a configuration file
// has an `uncertainty:` section or `quadwalk run --uncertainty DRAWS` asks for it.

#include <string>
#include <utility>
#include <vector>

#include "pipeline/lib/params.hpp"
#include "pipeline/lib/registry.hpp"
#include "stages/common/stage.hpp"
#include "stages/load/raw.hpp"
#include "stages/uncertainty/uncertainty.hpp"

namespace quadwalk {

const StageDecl& uncertainty_stage();

namespace uncertainty {

using Values = std::array<double, kQuantityCount>;

// The stages a draw re-runs: every stage of `registry` before the uncertainty stage.
Registry draw_chain(const Registry& registry);

// The quantities (kQuantities, NaN where missing) from the chain's outputs, through the stages'
// declared summary columns (one fact, one place): the same numbers trials.csv shows.
class QuantityColumns {
 public:
  explicit QuantityColumns(const Registry& chain);
  Values of(const StageData& data) const;

 private:
  // Per quantity the (stage, column) pairs whose values it adds up (dE_step_mod_J is the sum
  // of the hind and fore columns; the others one column each).
  std::array<std::vector<std::pair<const StageDecl*, const SummaryColumn*>>, kQuantityCount>
      sources_;
};

// One trial's Monte Carlo draws of the measurement model. It owns what the draws reuse: the
// chain, the column lookup and one Raw that each draw's perturbed record is written into (its
// buffers keep their size from draw to draw). Each draw re-runs the stages through run_chain
// with StageContext::summary_only, so the stages are the same code as for a stored result.
// The chain, the settings, the record and the context's dog are referred to, not copied: they
// must outlive it.
class MeasurementDraws {
 public:
  MeasurementDraws(const Registry& chain, const ParamSet& params, const StageContext& context,
                   const Raw& raw, const NoiseModel& noise, long seed, std::string trial);
  // Draw `d` into `out`; false, with every value NaN, when the draw fails the trial (InputError,
  // NumericsError or ConfigError from a stage).
  bool draw(long d, Values& out);

 private:
  const Registry& chain_;
  const ParamSet& params_;
  StageContext context_;
  Perturbation perturbation_;
  long seed_;
  std::string trial_;
  QuantityColumns columns_;
  const Subject& dog_;  // the unperturbed dog
  Raw perturbed_;
};

}  // namespace uncertainty

}  // namespace quadwalk
