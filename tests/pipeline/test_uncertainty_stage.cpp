// The uncertainty stage in the trial runner: off unless asked for (then nothing changes),
// deterministic draws, cached by provenance (a changed seed recomputes only its group), a
// processing variation equal to running the trial with that setting, and the mass draws'
// closed-form scaling.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/chain.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "pipeline/lib/uncertainty_stage.hpp"
#include "pipeline/lib/uncertainty_summary.hpp"
#include "stages/com/com.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/filter/params.hpp"
#include "stages/load/file_cache.hpp"
#include "stages/model/model_stage.hpp"
#include "tests/pipeline/trial_fixture.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;
using uncertainty::UncertaintyOutput;

namespace {

using Names = std::vector<std::string>;

const fs::path& trial_dir() {
  static const fs::path d = fixture::source_dir() / "sample_trials/dog3/trial_01";
  return d;
}

DogConfig dog3() {
  return load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
}

// dog3 with the analysis on: `draws` draws, processing variations as asked.
DogConfig dog3_with(long draws, bool processing, long seed = 1) {
  DogConfig d = dog3();
  auto& u = d.params.get<UncertaintyParams>("uncertainty");
  u.requested = true;
  u.draws = draws;
  u.processing = processing;
  u.seed = seed;
  return d;
}

std::size_t index_of(const std::string& quantity) {
  for (std::size_t q = 0; q < uncertainty::kQuantityCount; ++q) {
    if (quantity == uncertainty::kQuantities[q].name) return q;
  }
  throw std::logic_error(quantity);
}

std::string root_attr(const fs::path& f, const std::string& name) {
  const h5::File h = h5::open_read(f.string());
  return h5::attr_string(h.open_group("/"), name);
}

std::string group_hash(const fs::path& f, const std::string& group) {
  const h5::File h = h5::open_read(f.string());
  return h5::attr_string(h.open_group(group), "input_hash");
}

}  // namespace

TEST(UncertaintyStage, OffUnlessAskedFor) {
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun run = process_trial(trial_dir(), dog3(), tmp / "out");
  ASSERT_EQ(run.summary.status, "ok");
  EXPECT_EQ(run.recomputed, (Names{"raw", "filter", "events", "com", "energetics", "model"}));
  EXPECT_FALSE(read_trial_uncertainty(run.h5_file).has_value());
  EXPECT_EQ(read_uncertainty_stamp(run.h5_file).input_hash, "");
  // draws: 0 in a file turns it off too.
  DogConfig zero = dog3_with(0, true);
  FileCache files;
  EXPECT_EQ(expected_provenance(trial_dir(), zero, files).size(), 6u);
}

TEST(UncertaintyStage, SectionInADogFileTurnsItOnAndIsChecked) {
  const TempDir tmp = TempDir::for_current_test();
  const std::string dog = fixture::read_text(fixture::source_dir() / "config/dogs/dog3.yaml");
  fixture::write_text(tmp / "on.yaml", dog + "uncertainty: {draws: 7, seed: 3}\n");
  const DogConfig on = load_dog_file(tmp / "on.yaml");
  const auto& u = on.params.get<UncertaintyParams>("uncertainty");
  EXPECT_TRUE(u.enabled());
  EXPECT_EQ(u.draws, 7);
  EXPECT_EQ(u.seed, 3);
  EXPECT_NE(on.params.section_text("uncertainty").find("uncertainty.draws=7"), std::string::npos);
  fixture::write_text(tmp / "empty.yaml", dog + "uncertainty: {}\n");
  EXPECT_EQ(load_dog_file(tmp / "empty.yaml").params.get<UncertaintyParams>("uncertainty").draws,
            200);  // the documented default once the section is there
  fixture::write_text(tmp / "typo.yaml", dog + "uncertainty:\n  draw: 7\n");
  try {
    load_dog_file(tmp / "typo.yaml");
    FAIL() << "a misspelt key was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("typo.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("uncertainty.draw"), std::string::npos) << what;
    EXPECT_NE(what.find("uncertainty.draws"), std::string::npos) << what;  // did you mean
  }
}

TEST(UncertaintyStage, DrawsAreDeterministicAndCachedByProvenance) {
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun plain = process_trial(trial_dir(), dog3(), tmp / "plain");
  const TrialRun a = process_trial(trial_dir(), dog3_with(6, false), tmp / "a");
  ASSERT_EQ(a.summary.status, "ok");
  EXPECT_EQ(a.recomputed.back(), "uncertainty");
  // The row is the row without it: the analysis adds no trials.csv column.
  EXPECT_EQ(summary_csv_row(a.summary), summary_csv_row(plain.summary));
  for (const std::string g : {"raw", "filter", "events", "com", "energetics", "model"}) {
    EXPECT_EQ(group_hash(a.h5_file, g), group_hash(plain.h5_file, g)) << g;
  }
  const auto ua = read_trial_uncertainty(a.h5_file);
  ASSERT_TRUE(ua.has_value());
  EXPECT_EQ(ua->draws, 6);
  EXPECT_EQ(ua->failed_draws, 0);
  ASSERT_EQ(ua->measurement[0].size(), 6u);
  EXPECT_TRUE(ua->processing_labels.empty());
  // The estimate is the trial's own result.
  EXPECT_DOUBLE_EQ(ua->estimate[index_of("ER")], *plain.summary.number("ER"));
  EXPECT_DOUBLE_EQ(ua->estimate[index_of("phase_pct")], *plain.summary.number("phase_pct"));
  // Draws scatter about it.
  const auto& er = ua->measurement[index_of("ER")];
  EXPECT_NE(er[0], er[1]);

  // A fresh run elsewhere: the same numbers, bit for bit.
  const TrialRun b = process_trial(trial_dir(), dog3_with(6, false), tmp / "b");
  const auto ub = read_trial_uncertainty(b.h5_file);
  for (std::size_t q = 0; q < uncertainty::kQuantityCount; ++q) {
    EXPECT_EQ(ub->measurement[q], ua->measurement[q]) << uncertainty::kQuantities[q].name;
  }

  // Another seed: only the uncertainty group is recomputed, the draws change.
  const TrialRun c = process_trial(trial_dir(), dog3_with(6, false, 2), tmp / "a");
  EXPECT_EQ(c.recomputed, (Names{"uncertainty"}));
  EXPECT_EQ(c.reused, (Names{"raw", "filter", "events", "com", "energetics", "model"}));
  EXPECT_NE(read_trial_uncertainty(c.h5_file)->measurement[0], ua->measurement[0]);

  // Off again: the group goes, and the file is the one a run without it makes.
  const TrialRun d = process_trial(trial_dir(), dog3(), tmp / "a");
  EXPECT_TRUE(d.recomputed.empty());
  EXPECT_FALSE(read_trial_uncertainty(d.h5_file).has_value());
  EXPECT_EQ(root_attr(d.h5_file, "run_hash"), root_attr(plain.h5_file, "run_hash"));
}

// A run reports the /uncertainty stamp of the file it wrote or found up to date, the one the
// file holds (the study stages take it from there instead of opening every file again), also
// through a worker process's report.
TEST(UncertaintyStage, ARunReportsItsFilesStamp) {
  const TempDir tmp = TempDir::for_current_test();
  const DogConfig on = dog3_with(4, true);
  const TrialRun fresh = process_trial(trial_dir(), on, tmp / "on");
  ASSERT_EQ(fresh.summary.status, "ok");
  ASSERT_TRUE(fresh.uncertainty.has_value());
  const UncertaintyStamp stored = read_uncertainty_stamp(fresh.h5_file);
  EXPECT_EQ(stored.input_hash, group_hash(fresh.h5_file, "uncertainty"));
  EXPECT_TRUE(stored.processing);
  EXPECT_EQ(*fresh.uncertainty, stored);
  const TrialRun again = process_trial(trial_dir(), on, tmp / "on");
  EXPECT_TRUE(again.up_to_date);
  ASSERT_TRUE(again.uncertainty.has_value());
  EXPECT_EQ(*again.uncertainty, stored);
  const TrialRun off = process_trial(trial_dir(), dog3(), tmp / "off");
  ASSERT_TRUE(off.uncertainty.has_value());
  EXPECT_EQ(*off.uncertainty, UncertaintyStamp{});

  const DogConfig measurement_only = dog3_with(3, false);
  const std::vector<BatchJob> jobs = {{&measurement_only, trial_dir()},
                                      {&measurement_only, trial_dir().parent_path() / "trial_02"}};
  BatchOptions opt;
  opt.out_dir = tmp / "batch";
  opt.jobs = 2;
  const BatchResult r = run_batch(jobs, opt);
  ASSERT_EQ(r.failed, 0);
  for (const TrialRun& run : r.runs) {
    ASSERT_TRUE(run.uncertainty.has_value()) << run.h5_file;
    EXPECT_EQ(*run.uncertainty, read_uncertainty_stamp(run.h5_file)) << run.h5_file;
    EXPECT_FALSE(run.uncertainty->processing);
    EXPECT_FALSE(run.uncertainty->input_hash.empty());
  }
}

// Only the mass varies: the COM's Ep fluctuation m g z does not depend on it (z = the double
// integral of (Fz - mean Fz) / m), nor do the kinematics; the model's energies all scale with
// it at a fixed geometry and speed (Ep, the collision losses, and I = m B^2 p (1 - p) / 3).
TEST(UncertaintyStage, MassDrawsScaleOnlyTheModelsEnergies) {
  const TempDir tmp = TempDir::for_current_test();
  DogConfig dog = dog3_with(12, false);
  auto& u = dog.params.get<UncertaintyParams>("uncertainty");
  u.estimate_noise = false;
  u.force_noise_N = 0;
  u.marker_noise_m = 0;
  u.plate_drift_N = 0;
  u.length_m = 0;
  u.mass_rel = 0.01;
  const TrialRun run = process_trial(trial_dir(), dog, tmp / "out");
  const auto r = read_trial_uncertainty(run.h5_file);
  ASSERT_TRUE(r.has_value());
  const auto& est = r->estimate;
  std::vector<double> rel;
  for (std::size_t d = 0; d < 12; ++d) {
    auto at = [&](const char* q) { return r->measurement[index_of(q)][d]; };
    EXPECT_EQ(at("V_mps"), est[index_of("V_mps")]);
    EXPECT_EQ(at("phase_pct"), est[index_of("phase_pct")]);
    EXPECT_EQ(at("theta_hind_deg"), est[index_of("theta_hind_deg")]);
    EXPECT_NEAR(at("Ep_amp_obs_J"), est[index_of("Ep_amp_obs_J")],
                1e-9 * est[index_of("Ep_amp_obs_J")]);
    const double ratio = at("Ep_amp_mod_J") / at("dE_step_mod_J");
    EXPECT_NEAR(ratio, est[index_of("Ep_amp_mod_J")] / est[index_of("dE_step_mod_J")],
                1e-6 * ratio);
    rel.push_back(at("Ep_amp_mod_J") / est[index_of("Ep_amp_mod_J")] - 1.0);
  }
  // The relative spread of Ep_amp_mod is the mass's: 1 % (12 draws: within 0.5-1.5 %).
  const uncertainty::Interval iv = uncertainty::measurement_interval(0.0, rel);
  EXPECT_GT(iv.sd, 0.005);
  EXPECT_LT(iv.sd, 0.015);
}

// The draw loop's reuse (one kept Raw, the summary-only chain) changes nothing: each draw equals
// the same perturbed trial run through the full chain with fresh buffers and read from its
// summary row, and a draw does not depend on the draws before it.
TEST(MeasurementDraws, EqualTheFullChainOnTheSamePerturbedTrial) {
  const DogConfig dog = dog3();
  const Registry chain = uncertainty::draw_chain(builtin_registry());
  ASSERT_EQ(chain.names(), (Names{"raw", "filter", "events", "com", "energetics", "model"}));
  StageContext context;
  context.dog = &dog;
  context.trial_dir = trial_dir();
  FileCache files;
  context.files = &files;
  StageData base;
  run_chain(chain, dog.params, context, base);
  const Raw& raw = base.get<Raw>("raw");
  const uncertainty::NoiseModel noise = uncertainty::estimate_noise(
      raw, base.get<FilterOutput>("filter"), dog.params.get<UncertaintyParams>("uncertainty"));

  uncertainty::MeasurementDraws draws(chain, dog.params, context, raw, noise, 9, "trial_01");
  std::vector<uncertainty::Values> got(4);
  for (long d = 0; d < 4; ++d) ASSERT_TRUE(draws.draw(d, got[static_cast<std::size_t>(d)]));
  EXPECT_NE(got[0][index_of("ER")], got[1][index_of("ER")]);  // the draws do scatter

  for (long d = 0; d < 4; ++d) {
    // The same draw by hand: a fresh copy of the record, the stored-result chain (series and
    // all), the summary row.
    uncertainty::NormalStream rng(uncertainty::draw_seed(9, dog.id, "trial_01", d));
    StageData data;
    data.put("raw", uncertainty::perturbed_raw(raw, noise, rng));
    const Subject perturbed = uncertainty::perturbed_subject(dog, noise, rng);
    StageContext c = context;
    c.dog = &perturbed;
    run_chain(chain, dog.params, c, data);
    EXPECT_FALSE(data.get<MatchedModel>("model").series.t_s.empty());
    TrialSummary row;
    fill_summary(row, chain, data);
    const auto& v = got[static_cast<std::size_t>(d)];
    for (std::size_t q = 0; q < uncertainty::kQuantityCount; ++q) {
      const std::string name = uncertainty::kQuantities[q].name;
      const double expected = name == "dE_step_mod_J"
                                  ? *row.number("dE_hind_mod_J") + *row.number("dE_fore_mod_J")
                                  : *row.number(name);
      EXPECT_EQ(v[q], expected) << "draw " << d << " " << name;
    }
  }
  // Draw 3 on its own, from a loop that made no draw before it.
  uncertainty::MeasurementDraws alone(chain, dog.params, context, raw, noise, 9, "trial_01");
  uncertainty::Values v3;
  ASSERT_TRUE(alone.draw(3, v3));
  EXPECT_EQ(v3, got[3]);
}

// Only the summary wanted: the model skips its series and every summary column stays.
TEST(MeasurementDraws, SummaryOnlyModelHasTheColumnsWithoutTheSeries) {
  const DogConfig dog = dog3();
  const Registry chain = uncertainty::draw_chain(builtin_registry());
  StageContext context;
  context.dog = &dog;
  context.trial_dir = trial_dir();
  StageData full, summary_only;
  run_chain(chain, dog.params, context, full);
  context.summary_only = true;
  run_chain(chain, dog.params, context, summary_only);
  const auto& a = full.get<MatchedModel>("model");
  const auto& b = summary_only.get<MatchedModel>("model");
  EXPECT_GT(a.series.t_s.size(), 100u);
  EXPECT_EQ(a.series.t_s.size(), full.get<ComOutput>("com").t_s.size());  // on /com's time base
  EXPECT_TRUE(b.series.t_s.empty());
  EXPECT_TRUE(b.P_com_W.empty());
  TrialSummary ra, rb;
  fill_summary(ra, chain, full);
  fill_summary(rb, chain, summary_only);
  EXPECT_EQ(ra.numbers, rb.numbers);
  EXPECT_EQ(ra.flags, rb.flags);
}

// A processing variation is the trial run with that setting: the same numbers by another path.
TEST(UncertaintyStage, ProcessingVariationEqualsRunningWithTheSetting) {
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun run = process_trial(trial_dir(), dog3_with(1, true), tmp / "out");
  const auto r = read_trial_uncertainty(run.h5_file);
  ASSERT_TRUE(r.has_value());
  const auto labels = uncertainty::split_list(r->processing_labels);
  ASSERT_EQ(labels.size(), 11u);  // 5 ranges x 2 ends + 4 alternatives of 1 (the default skipped)
  EXPECT_EQ(uncertainty::split_list(r->processing_choices).size(), 11u);
  ASSERT_EQ(labels[1], "filter.cutoff_hz=35");
  DogConfig at35 = dog3();
  at35.params.get<FilterParams>("filter").force_cutoff_hz = 35.0;
  const TrialRun direct = process_trial(trial_dir(), at35, tmp / "direct");
  for (const char* q : {"ER", "CR", "Ep_amp_obs_J"}) {
    EXPECT_DOUBLE_EQ(r->processing[index_of(q)][1], *direct.summary.number(q)) << q;
  }
  // The intervals contain the estimate, and total is at least as wide as each part.
  const auto iv = uncertainty::intervals(*r, index_of("CR"));
  EXPECT_LE(iv.processing.lo95, iv.processing.estimate);
  EXPECT_GE(iv.processing.hi95, iv.processing.estimate);
  EXPECT_GE(iv.total.hi95 - iv.total.lo95, iv.processing.hi95 - iv.processing.lo95);
}

// Trials exactly on a quadratic, no draws: every resample with three distinct Froude numbers
// fits it exactly, so each interval closes on the true coefficient, maximum and slope.
TEST(UncertaintySummary, Fig4BootstrapOfExactQuadraticClosesOnIt) {
  StudySummary s;
  s.dogs.push_back(DogInfo{"dogA", "", "", 20, 0.5, 0.5, 0.5, false});
  const double c0 = 0.1, c1 = 4.0, c2 = -8.0;  // maximum at Fr 0.25
  for (int i = 0; i < 6; ++i) {
    TrialSummary t;
    t.dog = "dogA";
    t.trial = "trial_0" + std::to_string(i + 1);
    t.status = "ok";
    const double fr = 0.1 + 0.05 * i;
    t.set_number("froude", fr);
    t.set_number("ER", c0 + c1 * fr + c2 * fr * fr);
    s.trials.push_back(t);
  }
  // No trial has draws: each gives its own value.
  const FitBootstrap b = fig4_bootstrap(s, {}, "dogA", "ER", 0.1, 0.35);
  EXPECT_GT(b.resamples, 900);  // 1000 less those with < 3 distinct points
  const std::array<double, 3> c = {c0, c1, c2};
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_NEAR(b.coeffs[j].first, c[j], 1e-9);
    EXPECT_NEAR(b.coeffs[j].second, c[j], 1e-9);
  }
  EXPECT_NEAR(b.froude_at_max.first, 0.25, 1e-9);
  EXPECT_NEAR(b.froude_at_max.second, 0.25, 1e-9);
  EXPECT_NEAR(b.slope_mid.first, c1 + 2 * c2 * 0.225, 1e-9);
  // A dog with two trials cannot be fitted.
  EXPECT_TRUE(std::isnan(fig4_bootstrap(s, {}, "nobody", "ER", 0.1, 0.3).coeffs[0].first));
}
