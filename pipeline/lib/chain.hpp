#pragma once
// The trial stages in memory, no files: what process_trial (which adds the HDF5 file, reuse and
// the trial's status), the Python module and repeated draws share. The stages and their order
// come from the registry; each stage's pure core runs on the outputs of the stages before it.

#include <functional>

#include "pipeline/lib/params.hpp"
#include "pipeline/lib/registry.hpp"
#include "pipeline/lib/summary.hpp"
#include "stages/common/stage.hpp"

namespace quadwalk {

// Called after each stage the chain computed, with that stage and every output so far.
using StageHook = std::function<void(const StageDecl&, const StageData&)>;

// Computes, in registry order, every stage whose output `data` does not already hold, so a
// caller may supply any stage's output instead (a Raw already in memory, a perturbed copy of
// it, outputs read back from a file). Throws what the stages throw (InputError, ConfigError,
// NumericsError); `data` then holds the outputs of the stages that completed.
void run_chain(const Registry& registry, const ParamSet& params, const StageContext& context,
               StageData& data, const StageHook& after_stage = {});

// The summary row's stage columns and flags from the outputs `data` holds (each stage's
// declared columns and flags; stages without output leave their columns empty).
void fill_summary(TrialSummary& summary, const Registry& registry, const StageData& data);

// The stages' non-fatal findings (StageDecl::warnings), in registry order.
std::vector<std::string> chain_warnings(const Registry& registry, const StageData& data);

}  // namespace quadwalk
