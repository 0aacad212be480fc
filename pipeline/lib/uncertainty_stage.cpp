#include "pipeline/lib/uncertainty_stage.hpp"

#include <cmath>
#include <limits>

#include "pipeline/lib/chain.hpp"
#include "pipeline/lib/params.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/filter/filter.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {
namespace {

using U = uncertainty::UncertaintyOutput;
using P = UncertaintyParams;
using uncertainty::Values;

// The chain re-run from `data` on; a fault in the data (the draw's trial would fail) is NaN.
bool run_draw(const Registry& chain, const ParamSet& params, const StageContext& context,
              const uncertainty::QuantityColumns& columns, StageData& data, Values& out) {
  try {
    run_chain(chain, params, context, data);
  } catch (const InputError&) {
    out.fill(kNaN);
    return false;
  } catch (const NumericsError&) {
    out.fill(kNaN);
    return false;
  } catch (const ConfigError&) {
    out.fill(kNaN);
    return false;
  }
  out = columns.of(data);
  return true;
}

void append(std::array<std::vector<double>, uncertainty::kQuantityCount>& to, const Values& v) {
  for (std::size_t q = 0; q < v.size(); ++q) to[q].push_back(v[q]);
}

std::string trial_of(const StageContext& c) {
  std::filesystem::path p = c.trial_dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

U compute(const StageContext& c, const StageData& in, const P& p) {
  if (!c.params || !c.dog) throw std::logic_error("uncertainty: computed outside run_chain");
  const ParamSet& params = *c.params;
  const Registry chain = uncertainty::draw_chain(params.registry());
  const uncertainty::QuantityColumns columns(chain);

  U out;
  out.estimate = columns.of(in);
  out.draws = p.draws;
  out.seed = p.seed;
  const Raw& raw = in.get<Raw>("raw");
  out.noise = uncertainty::estimate_noise(raw, in.get<FilterOutput>("filter"), p);

  uncertainty::MeasurementDraws draws(chain, params, c, raw, out.noise, p.seed, trial_of(c));
  for (auto& q : out.measurement) q.reserve(static_cast<std::size_t>(p.draws));
  Values v;
  for (long d = 0; d < p.draws; ++d) {
    if (!draws.draw(d, v)) ++out.failed_draws;
    append(out.measurement, v);
  }

  if (p.processing) {
    StageContext context = c;
    context.summary_only = true;  // only the quantities are kept
    std::string labels, choices;
    for (const auto& choice : uncertainty::processing_choices(p)) {
      const StageDecl* stage = chain.find(choice.section);
      const ParamField* field = stage ? stage->param(choice.key) : nullptr;
      if (!field) continue;  // a registry without that stage or key
      const std::string current = field->get(params.at(choice.section));
      for (const auto& value : choice.values) {
        if (value == current) continue;
        ParamSet varied = params;
        field->set(varied.at(choice.section),
                   ParamValue{value, "uncertainty", choice.section + "." + choice.key});
        // The stages before the varied one keep their default outputs.
        StageData data;
        for (const StageDecl* s : chain.stages()) {
          if (s->name == choice.section) break;
          data.put(s->name, in.at(s->name));
        }
        run_draw(chain, varied, context, columns, data, v);
        append(out.processing, v);
        const std::string label = choice.section + "." + choice.key + "=" + value;
        labels += (labels.empty() ? "" : ";") + label;
        choices += (choices.empty() ? "" : ";") + choice.name;
      }
    }
    out.processing_labels = labels;
    out.processing_choices = choices;
  }
  return out;
}

h5::Layout<U> layout() {
  h5::Layout<U> l;
  std::vector<h5::Layout<U>::TableColumn> measurement, processing;
  for (std::size_t q = 0; q < uncertainty::kQuantityCount; ++q) {
    const std::string name = uncertainty::kQuantities[q].name;
    const std::string unit = uncertainty::kQuantities[q].unit;
    l.scalar(
        "estimate_" + name, unit, [q](U& u) -> double& { return u.estimate[q]; },
        "the default processing's value");
    measurement.push_back(
        {name, unit, [q](U& u) -> std::vector<double>& { return u.measurement[q]; }});
    processing.push_back(
        {name, unit, [q](U& u) -> std::vector<double>& { return u.processing[q]; }});
  }
  l.table("measurement", measurement, "one row per Monte Carlo draw; NaN: the draw failed")
      .table("processing", processing,
             "one row per processing variation (processing_labels); NaN: it failed")
      .text("processing_labels", &U::processing_labels, "section.key=value of each variation")
      .text("processing_choices", &U::processing_choices, "the choice each variation belongs to")
      .scalar("force_noise_Fx_N", "N", [](U& u) -> double& { return u.noise.force_N[0]; })
      .scalar("force_noise_Fy_N", "N", [](U& u) -> double& { return u.noise.force_N[1]; })
      .scalar("force_noise_Fz_N", "N", [](U& u) -> double& { return u.noise.force_N[2]; })
      .scalar("marker_noise_m", "m", [](U& u) -> double& { return u.noise.marker_m; })
      .scalar("plate_drift_N", "N", [](U& u) -> double& { return u.noise.plate_drift_N; })
      .scalar("mass_rel", "1", [](U& u) -> double& { return u.noise.mass_rel; })
      .scalar("length_m", "m", [](U& u) -> double& { return u.noise.length_m; })
      .integer("draws", &U::draws)
      .integer("failed_draws", &U::failed_draws)
      .integer("seed", &U::seed)
      .note("method",
            "measurement: the trial's inputs perturbed by the measurement model above and every "
            "stage re-run per draw; processing: each choice varied one at a time "
            "(docs/stages/uncertainty.md)");
  return l;
}

// Both ends of every processing range, in kProcessingRanges' order (low, then high).
std::vector<ParamField> range_params() {
  std::vector<ParamField> out;
  for (const ProcessingRange& r : kProcessingRanges) {
    for (const bool low : {true, false}) {
      out.push_back(number_param<P>(
          std::string(r.name) + (low ? "_lo_" : "_hi_") + r.suffix, low ? r.lo : r.hi, r.unit,
          std::string(r.what) + " range, " + (low ? "low" : "high") + " end", Range::above(0)));
    }
  }
  return out;
}

}  // namespace

namespace uncertainty {

Registry draw_chain(const Registry& registry) {
  std::vector<const StageDecl*> before;
  for (const StageDecl* s : registry.stages()) {
    if (s->name == "uncertainty") break;
    before.push_back(s);
  }
  return Registry(before);
}

QuantityColumns::QuantityColumns(const Registry& chain) {
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    const std::string name = kQuantities[q].name;
    std::vector<std::string> wanted{name};
    if (name == "dE_step_mod_J") wanted = {"dE_hind_mod_J", "dE_fore_mod_J"};
    for (const std::string& w : wanted) {
      for (const StageDecl* st : chain.stages()) {
        for (const SummaryColumn& col : st->columns) {
          if (!col.text && col.name == w) sources_[q].emplace_back(st, &col);
        }
      }
    }
    // A quantity with a missing column stays NaN, as an empty trials.csv field would.
    if (sources_[q].size() != wanted.size()) sources_[q].clear();
  }
}

Values QuantityColumns::of(const StageData& data) const {
  Values v;
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    double sum = kNaN;
    for (std::size_t i = 0; i < sources_[q].size(); ++i) {
      const auto& [stage, column] = sources_[q][i];
      const std::optional<double> x =
          data.has(stage->name) ? column->number(data.at(stage->name)) : std::nullopt;
      const double value = x && std::isfinite(*x) ? *x : kNaN;
      sum = i == 0 ? value : sum + value;
    }
    v[q] = sum;
  }
  return v;
}

MeasurementDraws::MeasurementDraws(const Registry& chain, const ParamSet& params,
                                   const StageContext& context, const Raw& raw,
                                   const NoiseModel& noise, long seed, std::string trial)
    : chain_(chain),
      params_(params),
      context_(context),
      perturbation_(raw, noise),
      seed_(seed),
      trial_(std::move(trial)),
      columns_(chain),
      dog_(context.dog ? *context.dog : throw std::logic_error("uncertainty: draws need the dog")) {
  context_.summary_only = true;  // only the quantities are kept
}

bool MeasurementDraws::draw(long d, Values& out) {
  NormalStream rng(draw_seed(seed_, dog_.id, trial_, d));
  perturbation_.draw(rng, perturbed_);
  // The dog is perturbed after the record, from the same stream.
  const Subject perturbed_dog = perturbed_subject(dog_, perturbation_.model(), rng);
  context_.dog = &perturbed_dog;
  StageData data;
  data.put("raw", std::move(perturbed_));
  const bool ok = run_draw(chain_, params_, context_, columns_, data, out);
  context_.dog = &dog_;
  perturbed_ = data.take<Raw>("raw");  // its buffers serve the next draw
  return ok;
}

}  // namespace uncertainty

const StageDecl& uncertainty_stage() {
  static const StageDecl decl = [] {
    StageBuilder<P, U> b("uncertainty", 2,
                         "Monte Carlo measurement uncertainty and processing sensitivity");
    b.reads({"raw", "filter", "events", "com", "energetics", "model"})
        .reads_dog({"mass_kg", "hindlimb_m", "back_m", "forelimb_m", "markers"})
        .enabled_when([](const P& p) { return p.enabled(); })
        .on_section([](P& p) { p.requested = true; })
        .param(integer_param<P>("draws", &P::draws, "1",
                                "Monte Carlo draws per trial (0: off; only run when the "
                                "uncertainty section is present)",
                                Range::between(0, 100000)))
        .param(
            integer_param<P>("seed", &P::seed, "1", "base seed of the draws", Range::at_least(0)))
        .param(boolean_param<P>("estimate_noise", &P::estimate_noise,
                                "estimate force and marker noise from the trial's residuals"))
        .param(number_param<P>("force_noise_N", &P::force_noise_N, "N",
                               "force noise per channel (RMS) when not estimated",
                               Range::at_least(0)))
        .param(number_param<P>("marker_noise_m", &P::marker_noise_m, "m",
                               "marker noise per coordinate (RMS) when not estimated",
                               Range::at_least(0)))
        .param(number_param<P>("plate_drift_N", &P::plate_drift_N, "N",
                               "s.d. of each force channel's zero drift over the record",
                               Range::at_least(0)))
        .param(number_param<P>("mass_rel", &P::mass_rel, "1", "relative s.d. of the mass",
                               Range::between(0, 0.5)))
        .param(number_param<P>("length_m", &P::length_m, "m", "s.d. of each morphology length",
                               Range::between(0, 0.1)))
        .param(boolean_param<P>("processing", &P::processing,
                                "vary each processing choice one at a time"));
    for (ParamField& f : range_params()) b.param(std::move(f));
    return b.compute(compute)
        .layout(layout())
        .warnings([](const U& u) {
          if (u.failed_draws == 0) return std::vector<std::string>{};
          return std::vector<std::string>{
              "uncertainty: " + std::to_string(u.failed_draws) + " of " + std::to_string(u.draws) +
              " draws failed the trial (left out of the intervals; docs/stages/uncertainty.md)"};
        })
        .build();
  }();
  return decl;
}

}  // namespace quadwalk
