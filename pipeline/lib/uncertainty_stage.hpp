#pragma once
// The uncertainty stage (docs/stages/uncertainty.md): per trial, the Monte Carlo draws of the
// measurement model and the processing choices varied one at a time, each a re-run of the
// stages before it in memory (run_chain). Declared here rather than in stages/ because a draw
// runs the pipeline's chain, which stages/ may not call; its pure parts (the measurement model,
// the intervals) are in stages/uncertainty. An optional stage: off unless a configuration file
// has an `uncertainty:` section or `quadwalk run --uncertainty DRAWS` asks for it.

#include "stages/common/stage.hpp"
#include "stages/uncertainty/uncertainty.hpp"

namespace quadwalk {

const StageDecl& uncertainty_stage();


}  // namespace quadwalk
