#include "pipeline/lib/chain.hpp"

#include "pipeline/lib/interrupt.hpp"

namespace quadwalk {

void run_chain(const Registry& registry, const ParamSet& params, const StageContext& context,
               StageData& data, const StageHook& after_stage) {
  StageContext with_params = context;
  with_params.params = &params;
  for (const StageDecl* stage : registry.stages()) {
    if (data.has(stage->name)) continue;
    const std::any& p = params.at(stage->name);
    if (!stage->is_enabled(p)) continue;
    throw_if_interrupted();  // a stage boundary: nothing half-made
    data.put(stage->name, stage->compute(with_params, data, p));
    if (after_stage) after_stage(*stage, data);
  }
}

void fill_summary(TrialSummary& summary, const Registry& registry, const StageData& data) {
  std::string flags;
  for (const StageDecl* st : registry.stages()) {
    if (!data.has(st->name)) continue;
    const std::any& out = data.at(st->name);
    for (const auto& c : st->columns) {
      if (c.text) {
        summary.texts[c.name] = c.text_value(out);
      } else {
        summary.set_number(c.name, c.number(out));
      }
    }
    if (st->flags) {
      for (const auto& f : st->flags(out)) flags += (flags.empty() ? "" : ";") + f;
    }
  }
  summary.flags = flags;
}

std::vector<std::string> chain_warnings(const Registry& registry, const StageData& data) {
  std::vector<std::string> out;
  for (const StageDecl* st : registry.stages()) {
    if (!st->warnings || !data.has(st->name)) continue;
    for (auto& w : st->warnings(data.at(st->name))) out.push_back(std::move(w));
  }
  return out;
}

}  // namespace quadwalk
