// Re-runs: nothing changed recomputes nothing; a changed setting recomputes
// its stage and everything after it, not what comes before.
#include <gtest/gtest.h>

#include "pipeline/lib/trial_runner.hpp"
#include "stages/filter/params.hpp"
#include "stages/model/model_stage.hpp"
#include "tests/pipeline/trial_fixture.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

using Names = std::vector<std::string>;

DogConfig dog3() {
  return load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
}

}  // namespace

TEST(TrialIncremental, UnchangedRerunTouchesNothing) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path out = tmp / "out";
  const TrialRun first = process_trial(dir, dog3(), out);
  ASSERT_EQ(first.summary.status, "ok");
  EXPECT_EQ(first.recomputed, (Names{"raw", "filter", "events", "com", "energetics", "model"}));
  const auto mtime = fs::last_write_time(first.h5_file);
  const TrialRun second = process_trial(dir, dog3(), out);
  EXPECT_TRUE(second.up_to_date);
  EXPECT_TRUE(second.recomputed.empty());
  EXPECT_EQ(fs::last_write_time(second.h5_file), mtime);
  EXPECT_EQ(summary_csv_row(second.summary), summary_csv_row(first.summary));
}

TEST(TrialIncremental, FilterChangeRecomputesFromFilterOn) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path out = tmp / "out";
  const TrialRun first = process_trial(dir, dog3(), out);
  DogConfig changed = dog3();
  changed.params.get<FilterParams>("filter").force_cutoff_hz = 15.0;
  const TrialRun second = process_trial(dir, changed, out);
  ASSERT_EQ(second.summary.status, "ok");
  EXPECT_EQ(second.reused, (Names{"raw"}));
  EXPECT_EQ(second.recomputed, (Names{"filter", "events", "com", "energetics", "model"}));
  EXPECT_NE(*second.summary.number("ER"),
            *first.summary.number("ER"));  // a 15 Hz cutoff changes the energetics
  // The same result as computing from scratch with the new setting.
  const TrialRun scratch = process_trial(dir, changed, tmp / "scratch");
  EXPECT_EQ(summary_csv_row(second.summary), summary_csv_row(scratch.summary));
}

TEST(TrialIncremental, MassChangeKeepsFilterAndEvents) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path out = tmp / "out";
  process_trial(dir, dog3(), out);
  DogConfig changed = dog3();
  changed.mass_kg = 22.0;
  const TrialRun second = process_trial(dir, changed, out);
  EXPECT_EQ(second.reused, (Names{"raw", "filter", "events"}));
  EXPECT_EQ(second.recomputed, (Names{"com", "energetics", "model"}));
}

TEST(TrialIncremental, EditedInputFileRecomputesEverything) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path dir = fixture::copy_sample_trial(tmp, "incr_edit");
  const fs::path out = dir / "out";
  process_trial(dir, dog3(), out);
  fixture::write_text(dir / "trial.yaml", fixture::read_text(dir / "trial.yaml") + "notes2: x\n");
  const TrialRun second = process_trial(dir, dog3(), out);
  EXPECT_TRUE(second.reused.empty());
  EXPECT_EQ(second.recomputed.size(), 6u);
}

TEST(TrialIncremental, ModelSettingRecomputesOnlyTheModel) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path out = tmp / "out";
  const TrialRun first = process_trial(dir, dog3(), out);
  DogConfig changed = dog3();
  changed.params.get<ModelStageParams>("model").mass_bias_p = 0.5;
  const TrialRun second = process_trial(dir, changed, out);
  EXPECT_EQ(second.reused, (Names{"raw", "filter", "events", "com", "energetics"}));
  EXPECT_EQ(second.recomputed, (Names{"model"}));
  EXPECT_EQ(*second.summary.number("ER"), *first.summary.number("ER"));
  EXPECT_NE(*second.summary.number("Ep_amp_mod_J"), *first.summary.number("Ep_amp_mod_J"));
}

TEST(TrialIncremental, ForceRecomputesAll) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path out = tmp / "out";
  process_trial(dir, dog3(), out);
  const TrialRun second = process_trial(dir, dog3(), out, TrialOptions{.force = true});
  EXPECT_FALSE(second.up_to_date);
  EXPECT_EQ(second.recomputed.size(), 6u);
}

TEST(TrialIncremental, StoredSummaryReadsBack) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_03";
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun run = process_trial(dir, dog3(), tmp / "out");
  const TrialSummary back = read_trial_summary(run.h5_file);
  EXPECT_EQ(summary_csv_row(back), summary_csv_row(run.summary));
  EXPECT_DOUBLE_EQ(*back.number("ER"), *run.summary.number("ER"));
}
