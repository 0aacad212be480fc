// Speed of the model stage, against the targets of issue 3 (docs/stages/model.md): one matched
// run including the energy root find, and the full Fig. 5 sweep (4 panels x 101 phases x 3
// strategies) on one core.

#include <benchmark/benchmark.h>

#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/model/limit.hpp"
#include "stages/model/model.hpp"
#include "stages/model/sweep.hpp"

namespace {

using namespace quadwalk;
using namespace quadwalk::model;

ModelInput moderate_trial() {
  // Dog 3, theta_hind 24.8 deg, phase 13%, Fr 0.25.
  ModelInput in;
  in.morph = Morphology{0.46, 0.47, 0.52, 21.7, 0.6};
  in.V_mps = std::sqrt(0.25 * g_mps2 * 0.46);
  in.T_s = 4 * 0.46 * std::sin(24.8 * pi / 180) / in.V_mps;
  in.phase_pct = 13.0;
  return in;
}

void BM_MatchedRun(benchmark::State& state) {
  const ModelInput in = moderate_trial();
  ModelParams p;
  p.integrator = state.range(0) == 0 ? Integrator::increments : Integrator::cvode;
  for (auto _ : state) {
    ModelOutput o = run_model(in, p);
    benchmark::DoNotOptimize(o.Ep_amp_mod_J);
  }
  state.SetLabel(to_string(p.integrator) + ", series at 1 kHz");
}
BENCHMARK(BM_MatchedRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FullSweep(benchmark::State& state) {
  const auto phases = sweep_phases(1.0);
  for (auto _ : state) {
    std::size_t n = 0;
    for (char panel : {'A', 'B', 'C', 'D'}) {
      const auto rows = collision_sweep(fig5_panel(panel), kSweepDefaultThetaHindDeg * pi / 180,
                                        kSweepDefaultFroude, phases, ModelParams{});
      n += rows.size();
    }
    benchmark::DoNotOptimize(n);
  }
  state.SetLabel("4 panels x 101 phases x 3 strategies");
}
BENCHMARK(BM_FullSweep)->Unit(benchmark::kMillisecond);

void BM_WalkingLimit(benchmark::State& state) {
  const Morphology m{0.46, 0.47, 0.52, 21.7, 0.6};
  for (auto _ : state) benchmark::DoNotOptimize(froude_limit(m, 24.8 * pi / 180, 13.0));
}
BENCHMARK(BM_WalkingLimit)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
