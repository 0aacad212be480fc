// Speed of the kernels behind a trial (issue 7; numbers in docs/performance.md):
//   - the zero-lag filter on 3 channels x 10^6 samples for both readings, in samples per
//     second, beside two references measured in the same binary: a plain second-order
//     section run forward and backward over interleaved channels (the reference)
//     and the memory-bandwidth bound (the same two in-place passes with
//     no arithmetic to speak of);
//   - COM integration (run_com) and energetics (run_energetics) of a real sample trial;
//   - loading a trial folder, and one trial's full stage chain in process
//     (process_trial with --force semantics, HDF5 file written), start-up excluded;
//   - one child process started and waited for by run_process (`true`): what each of the
//     figures' gnuplot calls costs quadwalk beyond gnuplot's own time.
// Run: build-bench/bench/bench_kernels [--benchmark_filter=...]

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <vector>

#include "pipeline/lib/chain.hpp"
#include "pipeline/lib/config.hpp"
#include "pipeline/lib/subprocess.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "pipeline/lib/uncertainty_stage.hpp"
#include "stages/com/com.hpp"
#include "stages/energetics/energetics.hpp"
#include "stages/events/events.hpp"
#include "stages/filter/filter.hpp"
#include "stages/filter/zero_lag.hpp"
#include "stages/load/trial_folder.hpp"
#include "stages/uncertainty/uncertainty.hpp"

#ifndef QUADWALK_SOURCE_DIR
#error "QUADWALK_SOURCE_DIR must be defined"
#endif

namespace {

using namespace quadwalk;
namespace fs = std::filesystem;

constexpr Eigen::Index kSamples = 1'000'000;
constexpr int kChannels = 3;

// Three channels of force-like noise around body weight.
Eigen::MatrixXd force_like(Eigen::Index n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 5.0);
  Eigen::MatrixXd x(n, kChannels);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / 1000.0;
    x(i, 0) = 20.0 * std::sin(2 * std::numbers::pi * 1.3 * t) + noise(rng);
    x(i, 1) = 5.0 * std::sin(2 * std::numbers::pi * 0.7 * t) + noise(rng);
    x(i, 2) = 210.0 + 60.0 * std::sin(2 * std::numbers::pi * 2.6 * t) + noise(rng);
  }
  return x;
}

void BM_ZeroLagFilter(benchmark::State& state) {
  const auto reading =
      state.range(0) == 0 ? FilterReading::second_order_twice : FilterReading::fourth_order_design;
  const FilterDesign d = design_filter(reading, 25.0, 1000.0);
  const ZeroLagFilter f(d.sos, d.padlen);
  const Eigen::MatrixXd x0 = force_like(kSamples);
  Eigen::MatrixXd x = x0;
  const std::array<double*, kChannels> ch = {x.col(0).data(), x.col(1).data(), x.col(2).data()};
  for (auto _ : state) {
    state.PauseTiming();
    x = x0;  // same input every time (a copy of 24 MB, not timed)
    state.ResumeTiming();
    f.apply_inplace(ch, kSamples);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kSamples * kChannels);
  state.SetLabel(std::string(to_string(reading)) + ", " + std::to_string(d.sos.size()) +
                 " section(s) per pass, 3 x 1e6 samples");
}
BENCHMARK(BM_ZeroLagFilter)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The reference: one second-order section (transposed direct form II), forward then
// backward, over 3 interleaved channels, no padding, no initial conditions.
void BM_PlainSosInterleaved(benchmark::State& state) {
  const FilterDesign d = design_filter(FilterReading::second_order_twice, 25.0, 1000.0);
  const Biquad q = d.sos.at(0);
  const Eigen::MatrixXd cols = force_like(kSamples);
  std::vector<double> x0(static_cast<std::size_t>(kSamples * kChannels));
  for (Eigen::Index i = 0; i < kSamples; ++i) {
    for (int c = 0; c < kChannels; ++c)
      x0[static_cast<std::size_t>(i * kChannels + c)] = cols(i, c);
  }
  std::vector<double> x = x0;
  for (auto _ : state) {
    state.PauseTiming();
    x = x0;
    state.ResumeTiming();
    double* p = x.data();
    for (int pass = 0; pass < 2; ++pass) {
      double z1[kChannels] = {0, 0, 0}, z2[kChannels] = {0, 0, 0};
      for (Eigen::Index k = 0; k < kSamples; ++k) {
        const Eigen::Index i = pass == 0 ? k : kSamples - 1 - k;
        for (int c = 0; c < kChannels; ++c) {
          double& v = p[i * kChannels + c];
          const double y = z1[c] + q.b0 * v;
          z1[c] = z2[c] + q.b1 * v - q.a1 * y;
          z2[c] = q.b2 * v - q.a2 * y;
          v = y;
        }
      }
    }
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kSamples * kChannels);
  state.SetLabel("reference: 1 biquad fwd+bwd, interleaved");
}
BENCHMARK(BM_PlainSosInterleaved)->Unit(benchmark::kMillisecond)->UseRealTime();

// The memory-bandwidth bound of an in-place forward + backward pass over 3 channels (the same
// loads and stores as the filter, one multiply-add each): 3 x 1e6 samples (24 MB, the filter
// benchmark's size, which may sit in the last-level cache) and 3 x 1e7 (240 MB, main memory).
void BM_BandwidthBound(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(n, kChannels, 1.0);
  for (auto _ : state) {
    for (int c = 0; c < kChannels; ++c) {
      double* p = x.col(c).data();
      for (Eigen::Index i = 0; i < n; ++i) p[i] = p[i] * 0.999 + 0.001;
      for (Eigen::Index i = n - 1; i >= 0; --i) p[i] = p[i] * 0.999 + 0.001;
    }
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n * kChannels);
  state.SetBytesProcessed(state.iterations() * n * kChannels * 2 * 2 * 8);
  state.SetLabel("in-place read+write, fwd+bwd: the bandwidth bound in samples/s");
}
BENCHMARK(BM_BandwidthBound)
    ->Arg(kSamples)
    ->Arg(10 * kSamples)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A real trial, loaded and run to the COM stage once, for the per-stage benchmarks.
struct Trial {
  DogConfig dog;
  fs::path dir;
  Raw raw;
  FilterOutput filter;
  Gait gait;
  ComInput com_in;
  ComOutput com;
};

const Trial& sample_trial() {
  static const Trial trial = [] {
    Trial t;
    const fs::path root = QUADWALK_SOURCE_DIR;
    const StudyConfig study = load_run_config(root / "config" / "study.yaml");
    t.dog = study.dogs.at(0);
    t.dir = trial_folders(t.dog).at(0);
    t.raw = load_trial_folder(t.dir);
    t.filter = run_filter(
        FilterInput{t.raw.force_rate_hz, t.raw.force_N, t.raw.marker_rate_hz, t.raw.markers_m},
        t.dog.params.get<FilterParams>("filter"));
    EventsInput ein;
    ein.marker_rate_hz = t.raw.marker_rate_hz;
    ein.marker_t0_s = t.raw.marker_t0_s;
    auto m = [&](const std::string& role) {
      return t.filter.markers_m.at(*t.raw.marker_index(t.dog.markers.at(role)));
    };
    ein.trunk_m = m("trunk");
    ein.LH_m = m("LH");
    ein.RH_m = m("RH");
    ein.LF_m = m("LF");
    ein.RF_m = m("RF");
    ein.force_t0_s = t.raw.force_t0_s;
    ein.force_t_end_s = t.raw.force_t_end_s();
    ein.hindlimb_m = t.dog.hindlimb_m;
    t.gait = run_events(ein, t.dog.params.get<EventsParams>("events"));
    t.com_in.force_rate_hz = t.raw.force_rate_hz;
    t.com_in.force_t0_s = t.raw.force_t0_s;
    t.com_in.force_N = t.filter.force_N;
    t.com_in.direction = t.gait.direction;
    t.com_in.H1_s = t.gait.H1_s;
    t.com_in.H2_s = t.gait.H2_s;
    t.com_in.V_mps = t.gait.V_mps;
    t.com_in.mass_kg = t.dog.mass_kg;
    t.com = run_com(t.com_in, t.dog.params.get<ComParams>("com"));
    return t;
  }();
  return trial;
}

void BM_ComIntegration(benchmark::State& state) {
  const Trial& t = sample_trial();
  for (auto _ : state) {
    ComOutput o = run_com(t.com_in, t.dog.params.get<ComParams>("com"));
    benchmark::DoNotOptimize(o.vx_mps.data());
  }
  state.SetLabel(std::to_string(t.com.step_samples) + " samples in the step");
}
BENCHMARK(BM_ComIntegration)->Unit(benchmark::kMicrosecond);

void BM_Energetics(benchmark::State& state) {
  const Trial& t = sample_trial();
  const EnergeticsInput in{t.dog.mass_kg, t.com.dt_s, t.com.z_m, t.com.vx_mps, t.com.vz_mps};
  for (auto _ : state) {
    EnergeticsOutput o = run_energetics(in);
    benchmark::DoNotOptimize(o.energy_recovery);
  }
}
BENCHMARK(BM_Energetics)->Unit(benchmark::kMicrosecond);

void BM_FilterTrial(benchmark::State& state) {
  const Trial& t = sample_trial();
  for (auto _ : state) {
    FilterOutput o = run_filter(
        FilterInput{t.raw.force_rate_hz, t.raw.force_N, t.raw.marker_rate_hz, t.raw.markers_m},
        t.dog.params.get<FilterParams>("filter"));
    benchmark::DoNotOptimize(o.force_N.data());
  }
  state.SetLabel("one trial's force and markers");
}
BENCHMARK(BM_FilterTrial)->Unit(benchmark::kMicrosecond);

void BM_LoadTrialFolder(benchmark::State& state) {
  const Trial& t = sample_trial();
  for (auto _ : state) {
    Raw r = load_trial_folder(t.dir);
    benchmark::DoNotOptimize(r.force_N.data());
  }
  state.SetLabel("grf.csv + markers.csv + trial.yaml, SHA-256");
}
BENCHMARK(BM_LoadTrialFolder)->Unit(benchmark::kMicrosecond);

// Where the benchmarks that write trial files put them (removed by each afterwards).
fs::path bench_out_dir() {
  return fs::temp_directory_path() / ("quadwalk_bench_" + std::to_string(::getpid()));
}

// One trial through every stage (load, filter, events, com, energetics, model) with its HDF5
// file written and renamed, as `quadwalk run --force` does per trial.
void BM_TrialChain(benchmark::State& state) {
  const Trial& t = sample_trial();
  const fs::path out = bench_out_dir();
  for (auto _ : state) {
    TrialRun r = process_trial(t.dir, t.dog, out, TrialOptions{.force = true});
    if (!r.summary.ok()) state.SkipWithError(r.summary.status.c_str());
    benchmark::DoNotOptimize(r.summary.number("ER"));
  }
  fs::remove_all(out);
  state.SetLabel(t.dog.id + "/" + trial_name(t.dir) + ", all stages + HDF5 write");
}
BENCHMARK(BM_TrialChain)->Unit(benchmark::kMillisecond);

// One Monte Carlo draw of the uncertainty stage (issue 17): the raw record perturbed by the
// measurement model, then filter -> events -> com -> energetics -> model (with its energy
// match) in memory through run_chain and the draw's quantities read from the summary columns:
// the stage's own draw loop (uncertainty::MeasurementDraws), as pipeline/lib/uncertainty_stage.cpp
// runs it per draw. Measured where the program draws: in a process that has just run the trial's
// chain and written its file (the uncertainty stage comes last in the trial's chain). In a
// process that has done nothing else, glibc hands the model's freed scan storage back to the
// system after every draw and each draw pays about a dozen page faults for it again (~0.2 ms
// here, docs/performance.md); no run of the program is in that state.
void BM_UncertaintyDraw(benchmark::State& state) {
  const Trial& t = sample_trial();
  const fs::path out = bench_out_dir();
  if (!process_trial(t.dir, t.dog, out, TrialOptions{.force = true}).summary.ok()) {
    state.SkipWithError("the trial's chain failed");
  }
  fs::remove_all(out);
  UncertaintyParams up;
  const uncertainty::NoiseModel noise = uncertainty::estimate_noise(t.raw, t.filter, up);
  const Registry chain = uncertainty::draw_chain(builtin_registry());
  StageContext context;
  context.dog = &t.dog;
  context.trial_dir = t.dir;
  context.params = &t.dog.params;
  uncertainty::MeasurementDraws draws(chain, t.dog.params, context, t.raw, noise, 1, "bench");
  uncertainty::Values v;
  long d = 0;
  for (auto _ : state) {
    if (!draws.draw(d++, v)) state.SkipWithError("a draw failed the trial");
    benchmark::DoNotOptimize(v.data());
  }
  state.SetLabel(t.dog.id + "/" + trial_name(t.dir) + ", perturb + 5 stages in memory");
}
BENCHMARK(BM_UncertaintyDraw)->Unit(benchmark::kMicrosecond);

// run_process on a child that exits at once: ends when the child does (a pidfd in the poll
// set), not at the end of run_process's 50 ms poll slice.
void BM_RunProcess(benchmark::State& state) {
  for (auto _ : state) {
    const ProcessResult r = run_process({"true"});
    if (!r.ok()) state.SkipWithError("`true` failed");
  }
}
BENCHMARK(BM_RunProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
