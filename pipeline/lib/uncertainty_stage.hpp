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

// Keeps freed memory in the process (glibc: no trimming, no mmap for blocks below 64 MiB): a
// draw allocates and frees the same few MiB hundreds of times, and returning them to the
// system each time cost as much as the model (page faults; docs/performance.md). Called once
// before the first draw; the process keeps its peak heap, a few MiB.
void keep_freed_memory_for_draws();

}  // namespace quadwalk
