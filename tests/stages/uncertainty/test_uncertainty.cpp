// The uncertainty core against independent expectations: the normal sampler against the normal
// distribution, the residual-variance fraction against the real filter run on white noise, the
// noise estimate on a record of known noise, and the intervals against hand calculations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/filter/filter.hpp"
#include "stages/filter/zero_lag.hpp"
#include "stages/uncertainty/uncertainty.hpp"

using namespace quadwalk;
using namespace quadwalk::uncertainty;

namespace {

constexpr double kPi = 3.14159265358979323846;

double sample_sd(const std::vector<double>& v) {
  double m = 0, s = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

// The normal sampler (the ziggurat of uncertainty.cpp) against the normal distribution itself:
// moments, the CDF (Kolmogorov-Smirnov and chi-square, the CDF from std::erfc), the tails, and
// the stream's numbers for one seed. Each bound is stated in standard errors or as the
// statistic's 99.9-99.99 % point; the seeds are fixed, so a pass is reproducible.
namespace {

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

std::vector<double> deviates(std::uint64_t seed, std::size_t n) {
  NormalStream rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = rng.normal();
  return v;
}

}  // namespace

TEST(NormalStream, SameSeedSameNumbersOtherSeedOthers) {
  NormalStream a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100000; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal());
    differs = differs || x != c.normal();
  }
  EXPECT_TRUE(differs);
}

// The answer file of the stream: seed 42's first deviates and its first one from the tail
// beyond r = 3.654 (number 4982), as bench/baseline_chain.py's QuadwalkStream, an independent
// transcription in Python, computes them. A change of the sampler, the bits it takes or the
// tables changes these.
TEST(NormalStream, GoldenValuesOfSeed42) {
  const std::vector<double> v = deviates(42, 5000);
  EXPECT_DOUBLE_EQ(v[0], 1.0340455945312261);
  EXPECT_DOUBLE_EQ(v[1], -0.5309416398358514);
  EXPECT_DOUBLE_EQ(v[2], -0.5210044294699829);
  EXPECT_DOUBLE_EQ(v[3], -0.48224381062827776);
  EXPECT_DOUBLE_EQ(v[4], -0.022860109923580604);
  EXPECT_DOUBLE_EQ(v[4982], -4.039835898459503);
  for (std::size_t i = 0; i < 4982; ++i) ASSERT_LT(std::fabs(v[i]), 3.6541528853610088) << i;
}

TEST(NormalStream, MomentsOfAMillionDeviates) {
  const std::vector<double> v = deviates(1, 1000000);
  const double n = static_cast<double>(v.size());
  double mean = 0;
  for (const double x : v) mean += x;
  mean /= n;
  double m2 = 0, m3 = 0, m4 = 0;
  for (const double x : v) {
    const double d = x - mean, d2 = d * d;
    m2 += d2;
    m3 += d2 * d;
    m4 += d2 * d2;
  }
  m2 /= n;
  m3 /= n;
  m4 /= n;
  // Standard errors for a normal sample: mean 1/sqrt(n), variance sqrt(2/n), skewness
  // sqrt(6/n), excess kurtosis sqrt(24/n); each bound is 5 of them.
  EXPECT_NEAR(mean, 0.0, 5 * std::sqrt(1 / n));
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2 / n));
  EXPECT_NEAR(m3 / std::pow(m2, 1.5), 0.0, 5 * std::sqrt(6 / n));
  EXPECT_NEAR(m4 / (m2 * m2) - 3.0, 0.0, 5 * std::sqrt(24 / n));
}

TEST(NormalStream, MatchesTheNormalCdf) {
  std::vector<double> v = deviates(2, 1000000);
  const double n = static_cast<double>(v.size());
  // Chi-square over 162 cells: 0.05 wide from -4 to 4 (160, about 40 of them per strip of the
  // ziggurat's wedges at the top) and the two tails. With 161 degrees of freedom the 99.99 %
  // point is 236.4.
  const double lo = -4.0, width = 0.05;
  std::vector<double> count(162, 0.0);
  for (const double x : v) {
    const double cell = std::floor((x - lo) / width);
    count[x < lo ? 0 : x >= 4.0 ? 161 : 1 + static_cast<std::size_t>(cell)] += 1;
  }
  double chi2 = 0;
  for (std::size_t c = 0; c < count.size(); ++c) {
    const double a = c == 0 ? -kInf : lo + width * static_cast<double>(c - 1);
    const double b = c == 161 ? kInf : lo + width * static_cast<double>(c);
    const double expected = n * (normal_cdf(b) - normal_cdf(a));
    chi2 += (count[c] - expected) * (count[c] - expected) / expected;
  }
  EXPECT_LT(chi2, 236.4);
  // Kolmogorov-Smirnov: the 99.9 % point of sqrt(n) D is 1.95.
  std::sort(v.begin(), v.end());
  double d = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double cdf = normal_cdf(v[i]);
    d = std::max({d, static_cast<double>(i + 1) / n - cdf, cdf - static_cast<double>(i) / n});
  }
  EXPECT_LT(std::sqrt(n) * d, 1.95);
}

// The tails, where the ziggurat's base strip hands over to its tail sampler (beyond 3.654):
// P(|z| > t) = erfc(t / sqrt 2) over ten million deviates, each within 5 binomial s.e., and the
// mean beyond r.
TEST(NormalStream, TailProbabilitiesAreTheNormals) {
  const std::vector<double> v = deviates(3, 10000000);
  const double n = static_cast<double>(v.size());
  for (const double t : {1.0, 2.0, 3.0, 3.6541528853610088, 4.0, 4.5}) {
    const double p = std::erfc(t / std::sqrt(2.0));
    double beyond = 0;
    for (const double x : v) beyond += std::fabs(x) > t;
    EXPECT_NEAR(beyond / n, p, 5 * std::sqrt(p * (1 - p) / n)) << "P(|z| > " << t << ")";
  }
  // The shape of the tail sampler's output: the mean of |z| beyond r is phi(r) / Q(r) = 3.897
  // (its s.d. there sqrt(1 + r m - m^2) = 0.23, about 2,580 deviates). Returning r + t without
  // the rejection step would give r + 1/r = 3.928, 6.8 standard errors off.
  const double r = 3.6541528853610088;
  const double q = 0.5 * std::erfc(r / std::sqrt(2.0));
  const double m = std::exp(-0.5 * r * r) / std::sqrt(2.0 * kPi) / q;
  double sum = 0, count = 0;
  for (const double x : v) {
    if (std::fabs(x) > r) {
      sum += std::fabs(x);
      count += 1;
    }
  }
  EXPECT_NEAR(sum / count, m, 5 * std::sqrt((1 + r * m - m * m) / count));
}

TEST(DrawSeed, EachDrawDogAndTrialHasItsOwnStream) {
  const auto s = draw_seed(1, "dog1", "trial_01", 0);
  EXPECT_EQ(s, draw_seed(1, "dog1", "trial_01", 0));
  EXPECT_NE(s, draw_seed(1, "dog1", "trial_01", 1));
  EXPECT_NE(s, draw_seed(2, "dog1", "trial_01", 0));
  EXPECT_NE(s, draw_seed(1, "dog2", "trial_01", 0));
  EXPECT_NE(s, draw_seed(1, "dog1", "trial_02", 0));
  // The separator keeps "dog1"/"1trial" apart from "dog11"/"trial".
  EXPECT_NE(draw_seed(1, "dog1", "1trial", 0), draw_seed(1, "dog11", "trial", 0));
}

TEST(Quantile, LinearBetweenOrderStatisticsAsNumpy) {
  // numpy.quantile([4, 1, 3, 2], [0, 0.25, 0.5, 0.975, 1]) = [1, 1.75, 2.5, 3.925, 4]
  const std::vector<double> v = {4, 1, 3, 2, std::nan("")};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.975), 3.925);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(Quantile, BothQuantilesFromOneCopyAreEachOnesOwn) {
  // quantiles(v, lo, hi) selects hi's order statistics first, then lo's among the values
  // below: for every size, and for positions with the same order statistic (n = 2, where both
  // 2.5 and 97.5 % fall between the two values), each equals quantile(v, p) bit for bit.
  NormalStream rng(11);
  for (const std::size_t n : {1, 2, 3, 5, 40, 41, 1000, 2000}) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(std::floor(4.0 * rng.normal()));  // ties
    for (const auto& [lo, hi] : {std::pair{0.025, 0.975}, std::pair{0.5, 0.5}, std::pair{0.0, 1.0},
                                 std::pair{0.3, 0.31}}) {
      const auto both = quantiles(v, lo, hi);
      EXPECT_EQ(both.first, quantile(v, lo)) << n << " " << lo;
      EXPECT_EQ(both.second, quantile(v, hi)) << n << " " << hi;
    }
  }
  // numpy.quantile([4, 1, 3, 2], [0.025, 0.975]) = [1.075, 3.925]; NaN dropped.
  EXPECT_EQ(quantiles({4, 1, std::nan(""), 3, 2}, 0.025, 0.975), std::pair(1.075, 3.925));
  EXPECT_TRUE(std::isnan(quantiles({std::nan("")}, 0.025, 0.975).second));
}

TEST(NormalStream, AnIndexOfOneUsesUpAWordWithoutDrawingIt) {
  // index(1) has nothing to choose, yet the stream after it is the stream after one word:
  // the bootstraps' later picks do not depend on which trials have one value.
  NormalStream a(21), b(21);
  EXPECT_EQ(a.index(1), 0U);
  (void)b.next_u64();
  EXPECT_EQ(a.next_u64(), b.next_u64());
  // An index of n is floor(u n) of the word's uniform.
  NormalStream c(21), d(21);
  EXPECT_EQ(c.index(7), static_cast<std::size_t>(d.uniform() * 7.0));
}

TEST(RobustSd, IsTheSdOfNormalDataAndIgnoresAFewOutliers) {
  NormalStream rng(7);
  std::vector<double> v;
  for (int i = 0; i < 100000; ++i) v.push_back(3.0 * rng.normal());
  EXPECT_NEAR(robust_sd(v), 3.0, 0.05);
  for (int i = 0; i < 500; ++i) v[static_cast<std::size_t>(i) * 200] = 1000.0;  // 0.5 % spikes
  EXPECT_NEAR(robust_sd(v), 3.0, 0.1);
}

// The fraction against the filter itself run on white noise: an independent measurement.
TEST(ResidualVarianceFraction, MatchesTheFilterOnWhiteNoise) {
  for (const auto reading :
       {FilterReading::second_order_twice, FilterReading::fourth_order_design}) {
    for (const auto& [cutoff, rate] : {std::pair{25.0, 1000.0}, std::pair{10.0, 240.0}}) {
      const FilterDesign d = design_filter(reading, cutoff, rate);
      NormalStream rng(3);
      const Eigen::Index n = 200000;
      Eigen::VectorXd x(n);
      for (Eigen::Index i = 0; i < n; ++i) x(i) = rng.normal();
      const Eigen::VectorXd y = filtfilt(d.sos, x, d.padlen);
      const Eigen::VectorXd r = x - y;
      const double measured = r.squaredNorm() / x.squaredNorm();
      EXPECT_NEAR(residual_variance_fraction(d), measured, 0.01 * measured)
          << to_string(reading) << " " << cutoff << " Hz at " << rate << " Hz";
    }
  }
}

TEST(EstimateNoise, RecoversTheNoiseOfAKnownRecord) {
  // A slow force and marker signal (far below the cutoffs) plus white noise of known s.d.
  Raw raw;
  raw.force_rate_hz = 1000;
  raw.marker_rate_hz = 240;
  NormalStream rng(11);
  const Eigen::Index nf = 20000, nm = 4800;
  raw.force_N.resize(nf, 3);
  const std::array<double, 3> sd_N = {1.0, 2.0, 3.0};
  for (Eigen::Index i = 0; i < nf; ++i) {
    const double t = static_cast<double>(i) / raw.force_rate_hz;
    for (Eigen::Index c = 0; c < 3; ++c) {
      raw.force_N(i, c) =
          100.0 * std::sin(2 * kPi * 1.5 * t) + sd_N[static_cast<std::size_t>(c)] * rng.normal();
    }
  }
  for (int k = 0; k < 5; ++k) {
    Eigen::MatrixXd m(nm, 3);
    for (Eigen::Index i = 0; i < nm; ++i) {
      const double t = static_cast<double>(i) / raw.marker_rate_hz;
      for (Eigen::Index c = 0; c < 3; ++c)
        m(i, c) = 0.1 * std::sin(2 * kPi * t) + 0.002 * rng.normal();
    }
    m(100, 0) = std::nan("");  // a missing sample is skipped
    raw.markers_m.push_back(m);
  }
  FilterParams fp;
  FilterInput in{raw.force_rate_hz, raw.force_N, raw.marker_rate_hz, raw.markers_m};
  const FilterOutput filtered = run_filter(in, fp);
  UncertaintyParams p;
  const NoiseModel m = estimate_noise(raw, filtered, p);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(m.force_N[c], sd_N[c], 0.03 * sd_N[c]);
  EXPECT_NEAR(m.marker_m, 0.002, 0.00006);
  // Off: the configured values.
  p.estimate_noise = false;
  const NoiseModel fixed = estimate_noise(raw, filtered, p);
  EXPECT_EQ(fixed.force_N[1], p.force_noise_N);
  EXPECT_EQ(fixed.marker_m, p.marker_noise_m);
}

TEST(PerturbedRaw, AddsTheModelsNoiseAndDriftKeepingGaps) {
  Raw raw;
  raw.force_N = Eigen::MatrixXd::Zero(50001, 3);
  raw.markers_m = {Eigen::MatrixXd::Zero(20000, 3)};
  raw.markers_m[0](5, 1) = std::nan("");
  NoiseModel m;
  m.force_N = {0.0, 0.0, 2.0};
  m.marker_m = 0.001;
  m.plate_drift_N = 4.0;
  NormalStream rng(5);
  const Raw out = perturbed_raw(raw, m, rng);
  // Fx: pure drift, a straight line through 0 at the record's middle.
  const double d = out.force_N(50000, 0) - out.force_N(0, 0);
  EXPECT_NEAR(out.force_N(25000, 0), 0.0, 1e-12);
  EXPECT_NEAR(out.force_N(12500, 0), -d / 4, 1e-12);
  std::vector<double> fz, mk;
  for (Eigen::Index i = 0; i < 50001; ++i) fz.push_back(out.force_N(i, 2));
  for (Eigen::Index i = 0; i < 20000; ++i) mk.push_back(out.markers_m[0](i, 0));
  // Fz: noise of s.d. 2 about its own drift, a straight line through 0 at the middle. The line
  // fitted by least squares (x centred, so intercept and slope are independent) leaves the
  // noise: its s.d. within 5 standard errors (2 / sqrt(2 n) = 0.0063), the line's value at the
  // middle within 5 of its standard error (2 / sqrt(n) = 0.0089) of 0.
  const double mid = 25000.0;
  double sxy = 0, sxx = 0, sy = 0;
  for (std::size_t i = 0; i < fz.size(); ++i) {
    const double x = static_cast<double>(i) - mid;
    sxy += x * fz[i];
    sxx += x * x;
    sy += fz[i];
  }
  const double at_mid = sy / static_cast<double>(fz.size()), slope = sxy / sxx;
  std::vector<double> residual;
  for (std::size_t i = 0; i < fz.size(); ++i) {
    residual.push_back(fz[i] - at_mid - slope * (static_cast<double>(i) - mid));
  }
  EXPECT_NEAR(sample_sd(residual), 2.0, 5 * 2.0 / std::sqrt(2.0 * 50001));
  EXPECT_NEAR(at_mid, 0.0, 5 * 2.0 / std::sqrt(50001.0));
  EXPECT_NEAR(sample_sd(mk), 0.001, 0.00002);
  EXPECT_TRUE(std::isnan(out.markers_m[0](5, 1)));
}

// The draw loop's buffer: the same numbers as a fresh copy, written into the storage it had.
TEST(PerturbedRaw, IntoAKeptBufferGivesAFreshCopysNumbersInTheSameStorage) {
  Raw raw;
  raw.force_N = Eigen::MatrixXd::Constant(1000, 3, 200.0);
  raw.markers_m = {Eigen::MatrixXd::Constant(240, 3, 0.5), Eigen::MatrixXd::Zero(240, 3)};
  raw.markers_m[1](7, 2) = std::nan("");
  NoiseModel m;
  m.force_N = {1.0, 2.0, 3.0};
  m.marker_m = 0.001;
  m.plate_drift_N = 0.5;
  const Perturbation perturbation(raw, m);
  Raw kept;
  NormalStream warm(1);
  perturbation.draw(warm, kept);  // the first draw sizes the buffers
  const double* force_storage = kept.force_N.data();
  const double* marker_storage = kept.markers_m[1].data();
  for (const std::uint64_t seed : {2u, 3u}) {
    NormalStream a(seed), b(seed);
    Raw fresh = perturbed_raw(raw, m, a);
    perturbation.draw(b, kept);
    EXPECT_EQ(kept.force_N.data(), force_storage);  // refilled, not reallocated
    EXPECT_EQ(kept.markers_m[1].data(), marker_storage);
    EXPECT_TRUE(kept.force_N.cwiseEqual(fresh.force_N).all());
    ASSERT_EQ(kept.markers_m.size(), 2u);
    EXPECT_TRUE(kept.markers_m[0].cwiseEqual(fresh.markers_m[0]).all());
    EXPECT_TRUE(std::isnan(kept.markers_m[1](7, 2)));  // still missing, not the last draw's
    kept.markers_m[1](7, 2) = fresh.markers_m[1](7, 2) = 0.0;
    EXPECT_TRUE(kept.markers_m[1].cwiseEqual(fresh.markers_m[1]).all());
    // The draws differ from the record by the noise (Fz s.d. 3 N), not by nothing.
    EXPECT_GT((kept.force_N - raw.force_N).col(2).cwiseAbs().maxCoeff(), 3.0);
  }
}

TEST(Intervals, ProcessingAddsEachChoicesLargestChangeInQuadrature) {
  // estimate 10; choice a: 9 and 12; choice b: 10.5; choice c failed (NaN).
  const Interval p =
      processing_interval(10.0, {9.0, 12.0, 10.5, std::nan("")}, {"a", "a", "b", "c"});
  EXPECT_DOUBLE_EQ(p.lo95, 10.0 - 1.0);                    // only a moves it down
  EXPECT_DOUBLE_EQ(p.hi95, 10.0 + std::sqrt(4.0 + 0.25));  // a up 2, b up 0.5
  EXPECT_DOUBLE_EQ(p.sd, std::sqrt(4.0 + 0.25) / 1.96);
  EXPECT_EQ(p.n, 3);

  // Measurement: 1..5 -> mean 3, s.d. sqrt(2.5), quantiles 1.1 and 4.9, reflected about the
  // estimate 3.5: [7 - 4.9, 7 - 1.1].
  const Interval m = measurement_interval(3.5, {1, 2, 3, 4, 5, std::nan("")});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(m.lo95, 2.1);
  EXPECT_DOUBLE_EQ(m.hi95, 5.9);
  EXPECT_EQ(m.n, 5);

  const Interval t = total_interval(m, processing_interval(3.5, {3.0, 4.7}, {"x", "y"}));
  EXPECT_DOUBLE_EQ(t.lo95, 3.5 - std::hypot(3.5 - 2.1, 0.5));
  EXPECT_DOUBLE_EQ(t.hi95, 3.5 + std::hypot(5.9 - 3.5, 1.2));
}

TEST(ProcessingChoices, CoverTheIssuesList) {
  UncertaintyParams p;
  std::vector<std::string> keys;
  for (const auto& c : processing_choices(p)) keys.push_back(c.section + "." + c.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"filter.cutoff_hz", "filter.reading",
                                            "filter.marker_cutoff_hz", "events.contact_speed_mps",
                                            "events.contact_height_m", "events.phase_window",
                                            "model.phase_input"}));
  EXPECT_EQ(processing_choices(p)[0].values, (std::vector<std::string>{"15", "35"}));
  EXPECT_EQ(split_list("a;b;"), (std::vector<std::string>{"a", "b", ""}));
  EXPECT_TRUE(split_list("").empty());
}

TEST(BootstrapMean, ResamplesTrialsAndTheirOwnDraws) {
  // Two trials of one value each, 1 and 3: a resampled mean is 1, 2 or 3 with probabilities
  // 1/4, 1/2, 1/4, so the 2.5 and 97.5 % quantiles are 1 and 3.
  const auto two = bootstrap_mean_interval({{1.0}, {3.0}}, 9);
  EXPECT_DOUBLE_EQ(two.first, 1.0);
  EXPECT_DOUBLE_EQ(two.second, 3.0);
  // One trial whose draws are +-1 about 5 (each equally often): the mean of one pick is 4 or 6.
  const auto one = bootstrap_mean_interval({{4.0, 6.0, std::nan("")}}, 9);
  EXPECT_DOUBLE_EQ(one.first, 4.0);
  EXPECT_DOUBLE_EQ(one.second, 6.0);
  // Many trials from N(10, 2^2), no draws: the interval of the mean is about 10 +- 1.96 * 2 /
  // sqrt(n).
  NormalStream rng(4);
  std::vector<std::vector<double>> trials;
  for (int i = 0; i < 400; ++i) trials.push_back({10.0 + 2.0 * rng.normal()});
  const auto many = bootstrap_mean_interval(trials, 9);
  EXPECT_NEAR(many.second - many.first, 2 * 1.96 * 2.0 / 20.0, 0.03);
  EXPECT_TRUE(std::isnan(bootstrap_mean_interval({{std::nan("")}}, 1).first));
  EXPECT_EQ(bootstrap_mean_interval(trials, 9), many);  // seeded
}
