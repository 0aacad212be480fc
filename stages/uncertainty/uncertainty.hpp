#pragma once
// The uncertainty analysis' pure parts (docs/stages/uncertainty.md): the measurement model
// (its parts estimated from the trial, the seeded perturbation of a trial's inputs), the
// processing choices and the intervals. No I/O. Re-running the stage chain on a perturbed
// input is the pipeline's part (pipeline/lib/uncertainty_stage.cpp): stages/ cannot call the
// chain, which the pipeline owns.

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "stages/common/subject.hpp"
#include "stages/filter/filter.hpp"
#include "stages/load/raw.hpp"
#include "stages/uncertainty/params.hpp"

namespace quadwalk::uncertainty {

// The quantities every draw reports, in this order, with their units (their names are the
// trials.csv columns they come from; dE_step_mod_J = dE_hind_mod_J + dE_fore_mod_J).
struct Quantity {
  const char* name;
  const char* unit;
};
inline constexpr std::array<Quantity, 9> kQuantities = {{{"ER", "1"},
                                                         {"CR", "1"},
                                                         {"phase_pct", "%"},
                                                         {"theta_hind_deg", "deg"},
                                                         {"V_mps", "m/s"},
                                                         {"froude", "1"},
                                                         {"Ep_amp_obs_J", "J"},
                                                         {"Ep_amp_mod_J", "J"},
                                                         {"dE_step_mod_J", "J"}}};
inline constexpr std::size_t kQuantityCount = kQuantities.size();
// The index of the quantity named `name` in kQuantities; std::invalid_argument for no such
// name (a compile error where it is evaluated as a constant).
constexpr std::size_t quantity_index(std::string_view name) {
  for (std::size_t q = 0; q < kQuantityCount; ++q) {
    if (name == kQuantities[q].name) return q;
  }
  throw std::invalid_argument("no uncertainty quantity '" + std::string(name) + "'");
}

// Deterministic, portable normal deviates: a SplitMix64 stream turned into exact N(0, 1)
// deviates by the ziggurat method (Marsaglia & Tsang 2000, 256 layers, with the exact wedge and
// tail tests). The same numbers with every compiler and standard library, unlike
// std::normal_distribution: the fast path (98.5 % of the words) is integer and
// multiplication only, and the tables are built once from their closed form
// (docs/stages/uncertainty.md). The fast path is inline: the draw loop takes 12,577 deviates.
class NormalStream {
 public:
  // The layers' tables (built in uncertainty.cpp, which says how).
  struct Ziggurat {
    static constexpr double r = 3.6541528853610088;  // the base strip's right edge
    std::array<double, 256> w{};         // x_i / 2^52: the strip's width per step of 52 bits
    std::array<std::uint64_t, 256> k{};  // floor(2^52 x_{i+1} / x_i): below it, under the curve
    std::array<double, 257> f{};         // exp(-x_i^2 / 2); f[0] unused (the base has no wedge)
  };

  explicit NormalStream(std::uint64_t seed);
  static constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;  // SplitMix64's increment
  std::uint64_t next_u64() {
    std::uint64_t z = (state_ += kGolden);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // In (0, 1): 53 random bits, shifted off 0 so a logarithm of it is finite.
  double uniform() { return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53; }
  // A uniform index in [0, size), size > 0: the bootstraps' resampling. Of one value there is
  // nothing to choose, but the word is still used up (the state advanced as next_u64 does), so
  // that the stream's later words do not depend on which trials have draws.
  std::size_t index(std::size_t size) {
    if (size == 1) {
      state_ += kGolden;
      return 0;
    }
    return std::min(size - 1, static_cast<std::size_t>(uniform() * static_cast<double>(size)));
  }
  // N(0, 1). One 64-bit word: the strip from its low 8 bits, the sign from bit 8 and the
  // position across the strip from its top 52 bits (bits 9-11 unused), so the three are
  // independent. A point left of the next strip's edge lies under the curve: returned at once.
  double normal() {
    const std::uint64_t bits = next_u64();
    const std::size_t i = bits & 0xffU;
    const std::uint64_t m = bits >> 12;
    // m < 2^52: exact as a signed integer, whose conversion is one instruction.
    const double x = static_cast<double>(static_cast<std::int64_t>(m)) * zig_->w[i];
    if (m < zig_->k[i]) [[likely]]
      // The sign bit set from bit 8 without a branch (a coin flip the processor cannot
      // predict): the same value as (bits & 0x100) ? -x : x.
      return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) ^ ((bits & 0x100U) << 55));
    // The state goes to the slow path and comes back by value: the stream's address is not
    // passed on, so a loop over a local NormalStream keeps its state in a register.
    const Slow r = beyond_inner(zig_, state_, i, (bits & 0x100U) != 0, x);
    state_ = r.state;
    return r.z;
  }

 private:
  struct Slow {
    double z;
    std::uint64_t state;
  };
  NormalStream(std::uint64_t state, const Ziggurat* zig) : state_(state), zig_(zig) {}
  // The wedge test of strip i or the tail for the base, from the stream at `state`; a new word
  // when the point is rejected. The deviate and the state after it.
  static Slow beyond_inner(const Ziggurat* zig, std::uint64_t state, std::size_t i, bool negative,
                           double x);
  double wedge_or_tail(std::size_t i, bool negative, double x);
  double tail();  // |z| beyond the base strip's edge r, from the exact tail of the normal
  std::uint64_t state_;
  const Ziggurat* zig_;
};

// The bootstraps' resampling pick over groups of samples laid end to end, group k's at
// [start[k], start[k + 1]) (start.front() == 0, no group empty): a group at random, then one of
// its samples at random. Returns the sample's index.
inline std::size_t pick_grouped(NormalStream& rng, const std::vector<std::size_t>& start) {
  const std::size_t g = rng.index(start.size() - 1);
  return start[g] + rng.index(start[g + 1] - start[g]);
}

// The seed of draw `draw` of one trial: the configured seed mixed with the dog's and the
// trial's names (FNV-1a), so trials get independent streams whatever order they run in.
std::uint64_t draw_seed(long seed, std::string_view dog, std::string_view trial, long draw);

// The measurement model of one trial.
struct NoiseModel {
  std::array<double, 3> force_N{};  // white noise s.d. per force channel (Fx, Fy, Fz)
  double marker_m = 0.0;            // white noise s.d. per marker coordinate
  double plate_drift_N = 0.0;       // s.d. of each channel's end-to-end zero drift
  double mass_rel = 0.0;
  double length_m = 0.0;
};

// s.d. from the median absolute deviation (1.4826 MAD), NaN ignored; NaN when empty. Robust to
// the few large residuals a foot strike or a swing leaves above the cutoff.
double robust_sd(std::vector<double> values);

// The fraction of white noise's variance left in (x - lowpass(x)) by the zero-lag filter
// `design`: mean over [0, fs/2] of (1 - |H(f)|^2)^2, |H|^2 the digital Butterworth magnitude
// of one pass (bilinear transform). Dividing a residual's variance by it gives the noise's.
double residual_variance_fraction(const FilterDesign& design);

// The noise of the raw record estimated from its residual about the filtered one: per force
// channel, and one value over every marker coordinate (the median of the per-channel robust
// s.d.s), each corrected by residual_variance_fraction. A value that cannot be estimated (no
// samples, filtering off) falls back to the configured one.
NoiseModel estimate_noise(const Raw& raw, const FilterOutput& filtered,
                          const UncertaintyParams& params);
// The configured model, nothing estimated.
NoiseModel configured_noise(const UncertaintyParams& params);

// The measurement model applied to one record, draw after draw: what every draw shares (the
// drift's shape over the record) is computed once. The record is referred to, not copied: it
// must outlive the perturbation.
class Perturbation {
 public:
  Perturbation(const Raw& raw, const NoiseModel& model);
  // A copy of the record with the model's noise and drift added to the force record and its
  // noise to every present marker coordinate (missing samples stay missing), into `out`, whose
  // buffers are reused when their sizes match (the draw loop keeps one Raw for all of a trial's
  // draws instead of allocating and faulting in a fresh copy per draw).
  void draw(NormalStream& rng, Raw& out) const;
  const NoiseModel& model() const { return model_; }

 private:
  const Raw* raw_;
  NoiseModel model_;
  // The drift is a ramp from -d/2 to +d/2 over the record: d times this shape, the same for
  // every channel and every draw, i / (n - 1) - 0.5 at sample i.
  std::vector<double> shape_;
};

// One draw of Perturbation(raw, model), as a new Raw.
Raw perturbed_raw(const Raw& raw, const NoiseModel& model, NormalStream& rng);
// A copy of the dog with its mass scaled by (1 + mass_rel N) and each length moved by
// length_m N.
Subject perturbed_subject(const Subject& dog, const NoiseModel& model, NormalStream& rng);

// One processing choice varied over its documented range: the settings tried in place of the
// configured one (a value equal to the configured one is skipped by the caller).
struct ProcessingChoice {
  std::string name;     // "grf_cutoff", "filter_reading", ...
  std::string section;  // the stage's YAML section
  std::string key;      // the key in it
  std::vector<std::string> values;
};
std::vector<ProcessingChoice> processing_choices(const UncertaintyParams& params);

// What the intervals of one quantity are.
struct Interval {
  double estimate = 0.0;  // the default processing of the unperturbed trial
  double mean = 0.0, sd = 0.0;
  double lo95 = 0.0, hi95 = 0.0;
  long n = 0;  // draws (or variations) that gave a value
};

// The p-th quantile (0..1) of the finite values, linear between order statistics (numpy's
// default); NaN when there is none.
double quantile(std::vector<double> values, double p);
// quantile(values, p_lo) and quantile(values, p_hi), p_lo <= p_hi, from one copy.
std::pair<double, double> quantiles(std::vector<double> values, double p_lo, double p_hi);
// Measurement: the draws' mean and s.d.; lo95/hi95 the basic bootstrap interval
// [2 estimate - q97.5, 2 estimate - q2.5] of the draws' 2.5/97.5 % quantiles.
Interval measurement_interval(double estimate, const std::vector<double>& draws);
// Processing: `values[i]` is the quantity under variation i, `choice_of[i]` its choice's name.
// Per choice the largest change down and up from the estimate; the interval adds the choices'
// changes in quadrature on each side (independent choices, each range read as a 95 % bound).
// sd = the quadrature sum of each choice's largest |change| / 1.96; mean = the estimate.
Interval processing_interval(double estimate, const std::vector<double>& values,
                             const std::vector<std::string>& choice_of);
// Total: measurement and processing half-widths added in quadrature on each side.
Interval total_interval(const Interval& measurement, const Interval& processing);

// The /uncertainty group of a trial: every draw of every quantity, the processing variations,
// and the measurement model the draws used.
struct UncertaintyOutput {
  std::array<double, kQuantityCount> estimate{};                  // the default result
  std::array<std::vector<double>, kQuantityCount> measurement{};  // one value per draw; NaN: failed
  // One value per processing variation (NaN: the variation failed the trial).
  std::array<std::vector<double>, kQuantityCount> processing{};
  std::string processing_labels;   // "section.key=value" per variation, ';'-separated
  std::string processing_choices;  // the choice (ProcessingChoice::name) per variation, ';'
  NoiseModel noise;                // the model the draws used
  long draws = 0, failed_draws = 0, seed = 0;
};

// Per dog: the 95 % bootstrap interval (2.5/97.5 % quantiles) of the mean over its trials.
// Each of `resamples` resamples draws the trials with replacement, and each drawn trial gives
// one of its own values, picked at random: its Monte Carlo draws, or its one estimate when it
// has none. So the interval carries both the trial-to-trial scatter and each trial's own
// measurement uncertainty. Seeded: the same interval every time. NaN when no trial has a value.
std::pair<double, double> bootstrap_mean_interval(const std::vector<std::vector<double>>& trials,
                                                  std::uint64_t seed, int resamples = 2000);

// The ';'-separated fields of a label list ("" gives none).
std::vector<std::string> split_list(const std::string& text);

// The three intervals of quantity q.
struct QuantityIntervals {
  Interval measurement, processing, total;
};
QuantityIntervals intervals(const UncertaintyOutput& u, std::size_t q);

}  // namespace quadwalk::uncertainty
