// The model series on an observed time base.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/model.hpp"
#include "test_helpers.hpp"

namespace quadwalk::model {
namespace {

using testing::dog3;
using testing::input_at;

double mean_first(const std::vector<double>& v, std::size_t n) {
  return std::accumulate(v.begin(), v.begin() + static_cast<long>(n), 0.0) / static_cast<double>(n);
}

// dog3's matched run with one of the model's optional outputs asked for (the default) and
// without it.
std::pair<ModelOutput, ModelOutput> with_and_without(bool ModelInput::*option) {
  const ModelInput with = input_at(dog3(), 24.8, 13.0, 0.25);
  ModelInput without = with;
  without.*option = false;
  return {run_model(with, ModelParams{}), run_model(without, ModelParams{})};
}

TEST(UniformTimeBase, FromZeroToThePeriod) {
  const auto t = uniform_time_base(0.5, 1000.0);
  ASSERT_EQ(t.size(), 501u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 0.5);
  EXPECT_EQ(uniform_time_base(0.5005, 1000.0).size(), 501u);
}

TEST(SampleStride, MeanForcesAreWeightAndZeroOverAStride) {
  for (Strategy st : {Strategy::immediate, Strategy::after_fore}) {
    ModelParams p;
    p.strategy = st;
    const ModelOutput o = run_model(input_at(dog3(), 24.8, 13.0, 0.25), p);
    // n samples spanning exactly one stride (the period's end is the next stride's start).
    const std::size_t n = 997;
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = o.T_model_s * static_cast<double>(i) / n;
    const StrideSeries s = sample_stride(o, t);
    const double W = o.morph.mass_kg * g_mps2;
    EXPECT_NEAR(mean_first(s.Fz_N, n) / W, 1.0, 2e-3);
    EXPECT_NEAR(mean_first(s.Fx_N, n) / W, 0.0, 2e-3);
    EXPECT_NEAR(mean_first(s.vx_mps, n) / o.V_mps, 1.0, 5e-2);  // time mean of sampled vx
  }
}

// A sample at a contact instant is the state after the contact, whichever side of the
// computed instant its time falls by the last bit: at the second hind contact the hind leg has
// swung back to -theta_hind (Eq. 2's sweep starts again), at the fore contact the fore foot has
// changed (the COM velocity jumps there), and at the stride's end the next stride has begun.
TEST(SampleStride, ASampleAtAContactIsTheStateAfterIt) {
  ModelParams p;
  p.strategy = Strategy::after_fore;
  const ModelOutput o = run_model(input_at(dog3(), 24.8, 13.0, 0.25), p);
  const double tF = o.segments[0].duration_s;
  const double t_step = tF + o.segments[1].duration_s;
  const double T = 2.0 * t_step;
  const double th = o.geometry.theta_hind_rad;
  auto at = [&](double t) { return sample_stride(o, {t}); };
  for (const double t : {t_step, std::nextafter(t_step, 0.0), std::nextafter(t_step, 1.0)}) {
    EXPECT_NEAR(at(t).hind_angle_rad[0], -th, 1e-12) << t - t_step;
  }
  // Well before the contact the leg is still near +theta_hind.
  EXPECT_GT(at(t_step - 1e-4 * T).hind_angle_rad[0], th - 1e-2);
  // After the fore contact vx has jumped; a sample at the instant has the jumped value.
  const double vx_after = at(tF + 1e-7 * T).vx_mps[0];
  const double vx_before = at(tF - 1e-7 * T).vx_mps[0];
  ASSERT_GT(std::abs(vx_after - vx_before), 1e-3);
  for (const double t : {tF, std::nextafter(tF, 0.0), std::nextafter(tF, 1.0)}) {
    EXPECT_NEAR(at(t).vx_mps[0], vx_after, 1e-4) << t - tF;
  }
  for (const double t : {T, std::nextafter(T, 0.0), std::nextafter(T, 10.0)}) {
    EXPECT_NEAR(at(t).hind_angle_rad[0], -th, 1e-12) << t - T;
  }
}

// Without its own series the run gives the same results (the series is sampled last, from
// them) and the same samples when the caller asks sample_stride for them.
TEST(SampleStride, OwnSeriesIsOptionalAndChangesNothingElse) {
  const auto [a, b] = with_and_without(&ModelInput::sample_own_series);
  EXPECT_FALSE(a.series.t_s.empty());
  EXPECT_TRUE(b.series.t_s.empty());
  EXPECT_EQ(a.Ep_amp_mod_J, b.Ep_amp_mod_J);
  EXPECT_EQ(a.dE_step_J, b.dE_step_J);
  EXPECT_EQ(a.az_min_mps2, b.az_min_mps2);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].dvz_mps, b.contacts[i].dvz_mps);
  }
  const StrideSeries s = sample_stride(b, a.series.t_s);
  EXPECT_EQ(s.Fz_N, a.series.Fz_N);
  EXPECT_EQ(s.z_m, a.series.z_m);
}

TEST(MatchedRun, KineticAmplitudesAreOptionalAndChangeNothingElse) {
  const auto [a, b] = with_and_without(&ModelInput::kinetic_amplitudes);
  EXPECT_TRUE(std::isnan(b.Ek_amp_J));
  EXPECT_TRUE(std::isnan(b.Erot_amp_J));
  EXPECT_EQ(a.Ep_amp_mod_J, b.Ep_amp_mod_J);
  EXPECT_EQ(a.E_total_J, b.E_total_J);
  EXPECT_EQ(a.dE_step_J, b.dE_step_J);
  EXPECT_EQ(a.az_min_mps2, b.az_min_mps2);
  EXPECT_EQ(a.az_min_t_s, b.az_min_t_s);
  EXPECT_EQ(a.phase_time_pct, b.phase_time_pct);
  EXPECT_EQ(a.series.Ek_J, b.series.Ek_J);
  // The amplitude on the continuous model (scan and refinement) against the series sampled
  // densely over the stride: at least the samples' range (an extremum lies between samples),
  // and no more than a sampling step's worth above it.
  const double sampled_J = *std::max_element(a.series.Ek_J.begin(), a.series.Ek_J.end()) -
                           *std::min_element(a.series.Ek_J.begin(), a.series.Ek_J.end());
  const StrideSeries dense = sample_stride(a, uniform_time_base(a.T_model_s, 20000.0));
  const double dense_J = *std::max_element(dense.Ek_J.begin(), dense.Ek_J.end()) -
                         *std::min_element(dense.Ek_J.begin(), dense.Ek_J.end());
  EXPECT_GT(a.Ek_amp_J, 0.0);
  EXPECT_GE(a.Ek_amp_J, dense_J - 1e-9);
  EXPECT_NEAR(a.Ek_amp_J, dense_J, 1e-4 * a.Ek_amp_J);
  EXPECT_GE(dense_J, sampled_J - 1e-9);
}

TEST(SampleStride, RepeatsEveryStride) {
  const ModelOutput o = run_model(input_at(dog3(), 24.8, 13.0, 0.25), ModelParams{});
  const double T = o.T_model_s;
  const StrideSeries a = sample_stride(o, {0.1, 0.3});
  const StrideSeries b = sample_stride(o, {0.1 + T, 0.3 + T});
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(a.z_m[i], b.z_m[i], 1e-12);
    EXPECT_NEAR(a.vx_mps[i], b.vx_mps[i], 1e-12);
    EXPECT_NEAR(b.x_m[i] - a.x_m[i], 2 * o.geometry.step_m, 1e-12);
  }
  // The two steps of a stride are the same motion, one step apart.
  const StrideSeries c = sample_stride(o, {0.1 + 0.5 * T});
  EXPECT_NEAR(c.z_m[0], a.z_m[0], 1e-12);
  EXPECT_NEAR(c.x_m[0] - a.x_m[0], o.geometry.step_m, 1e-12);
  EXPECT_THROW(sample_stride(o, {0.2, 0.1}), NumericsError);
}

}  // namespace
}  // namespace quadwalk::model
