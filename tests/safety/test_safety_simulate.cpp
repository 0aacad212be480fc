// Issue 14: `quadwalk simulate` never deletes or overwrites what it did not make
// (docs/robustness.md, "Safety: names, commands and set-up").

#include <gtest/gtest.h>

#include "tests/safety/safety_support.hpp"

using namespace quadwalk;
using namespace quadwalk::safety;

namespace {

// config/simulate.yaml cut to dog3 with two trials: the same generator, a fraction of the
// planning time (the committed bytes themselves are checked by simulate_regenerates_sample).
std::string small_generator(const quadwalk::testing::TempDir& tmp) {
  const std::string full = read_text(source_dir() / "config/simulate.yaml");
  const std::string head = full.substr(0, full.find("\ndogs:\n") + 7);
  const auto at = full.find("  - dog_file: dogs/dog3.yaml");
  const auto next = full.find("  - dog_file:", at + 1);
  std::string dog = full.substr(at, next == std::string::npos ? std::string::npos : next - at);
  dog.replace(dog.find("dogs/dog3.yaml"), 14, (source_dir() / "config/dogs/dog3.yaml").string());
  const auto n = dog.find("n_trials: ");
  dog.replace(n, dog.find('\n', n) - n, "n_trials: 2");
  write_text(tmp / "generator.yaml", head + dog);
  return (tmp / "generator.yaml").string();
}

// A plain-text trial folder to stand for a lab's recording.
const fs::path kSample = source_dir() / "sample_trials/dog3/trial_01";

const std::vector<std::string> kOwnFiles = {"grf.csv", "markers.csv", "trial.yaml",
                                            ".quadwalk-simulated"};

Result simulate(const quadwalk::testing::TempDir& tmp, const fs::path& out,
                std::vector<std::string> more) {
  std::vector<std::string> args = {"simulate", small_generator(tmp), "-o", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return run_quadwalk_split(args, tmp / "logs");
}

}  // namespace

TEST(SafetySimulate, NoDefaultOutputFolder) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const Result r = run_quadwalk_split({"simulate", small_generator(tmp)}, tmp / "logs", tmp.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out is required"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(tmp.path(), {"logs", "generator.yaml"}).size(), 0u);
}

TEST(SafetySimulate, NewFolderGetsEveryTrialEachWithItsMarker) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const Result r = simulate(tmp, tmp / "new", {});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* trial : {"trial_01", "trial_02"}) {
    for (const auto& f : kOwnFiles) {
      EXPECT_FALSE(read_text(tmp / "new/dog3" / trial / f).empty()) << trial << "/" << f;
    }
    EXPECT_EQ(read_text(tmp / "new/dog3" / trial / ".quadwalk-simulated")
                  .rfind("# made by quadwalk simulate from generator.yaml, seed 20070101\n", 0),
              0u);
  }
  EXPECT_EQ(snapshot(tmp / "new").size(), 1u + 2u * (1u + kOwnFiles.size()));  // nothing else
}

TEST(SafetySimulate, NonEmptyFolderIsRefusedAndLeftAsItWas) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path out = tmp / "data";
  write_text(out / "README.txt", "my lab's notes\n");
  fs::create_directories(out / "dog3");
  fs::copy(kSample, out / "dog3/trial_01", fs::copy_options::recursive);
  write_text(out / "dog3/trial_01/grf.csv", "a recording, not the generator's\n");
  const auto before = snapshot(tmp.path(), {"logs", "generator.yaml"});
  const Result r = simulate(tmp, out, {});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'" + out.string() + "' is not empty"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(tmp.path(), {"logs", "generator.yaml"}), before);
}

TEST(SafetySimulate, OverwriteRefusesAFolderItDidNotMake) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path out = tmp / "data";
  fs::create_directories(out / "dog3");
  fs::copy(kSample, out / "dog3/trial_01", fs::copy_options::recursive);
  fs::remove(out / "dog3/trial_01/.quadwalk-simulated");  // a recording laid out like a trial
  write_text(out / "dog3/trial_01/grf.csv", "a recording\n");
  const auto before = snapshot(tmp.path(), {"logs", "generator.yaml"});
  const Result r = simulate(tmp, out, {"--overwrite"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("will not replace " + (out / "dog3/trial_01").string() + ": " +
                       (out / "dog3/trial_01").string() +
                       " was not made by quadwalk simulate (no .quadwalk-simulated in it)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(snapshot(tmp.path(), {"logs", "generator.yaml"}), before);
}

TEST(SafetySimulate, OverwriteRefusesALinkedDogFolder) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path out = tmp / "data", elsewhere = tmp / "elsewhere";
  fs::create_directories(elsewhere / "trial_01");
  fs::copy(kSample, elsewhere / "trial_01", fs::copy_options::recursive);  // marked, but
  fs::create_directories(out);
  fs::create_directory_symlink(elsewhere, out / "dog3");  // reached through a link
  const auto before = snapshot(tmp.path(), {"logs", "generator.yaml"});
  const Result r = simulate(tmp, out, {"--overwrite"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a symbolic link"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(tmp.path(), {"logs", "generator.yaml"}), before);
}

TEST(SafetySimulate, OverwriteReplacesOnlyItsOwnFilesAndTheResultIsAsFromScratch) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path out = tmp / "data";
  ASSERT_EQ(simulate(tmp, out, {}).status, 0);
  const fs::path trial = out / "dog3/trial_01";
  write_text(trial / "grf.csv", "edited by hand\n");
  write_text(trial / "notes.txt", "the dog limped\n");  // the user's file in the generator's folder
  write_text(out / "dog3/recorded/grf.csv", "a real recording\n");
  write_text(out / "README.txt", "my notes\n");
  const auto user = snapshot(out, {"dog3/trial_01"});
  const Result r = simulate(tmp, out, {"--overwrite"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(snapshot(out, {"dog3/trial_01"}), user) << "something not simulate's changed";
  EXPECT_EQ(read_text(trial / "notes.txt"), "the dog limped\n");
  ASSERT_EQ(simulate(tmp, tmp / "fresh", {}).status, 0);
  for (const auto& f : kOwnFiles) {
    EXPECT_EQ(read_text(trial / f), read_text(tmp / "fresh/dog3/trial_01" / f))
        << f;  // as from scratch
  }
}

// A full --overwrite run and the folders of an earlier, longer plan: its own files go (and the
// folder with them when that empties it), a user's file and an unmarked folder stay.
TEST(SafetySimulate, OverwriteRemovesOnlyItsOwnFilesOfTrialsNoLongerPlanned) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path out = tmp / "data";
  ASSERT_EQ(simulate(tmp, out, {}).status, 0);
  fs::copy(out / "dog3/trial_02", out / "dog3/trial_07", fs::copy_options::recursive);
  fs::copy(out / "dog3/trial_02", out / "dog3/trial_08", fs::copy_options::recursive);
  write_text(out / "dog3/trial_08/notes.txt", "keep me\n");
  fs::copy(kSample, out / "dog3/trial_09", fs::copy_options::recursive);
  fs::remove(out / "dog3/trial_09/.quadwalk-simulated");
  const auto unmarked = snapshot(out / "dog3/trial_09");
  const Result r = simulate(tmp, out, {"--overwrite"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "dog3/trial_07"));
  EXPECT_EQ(snapshot(out / "dog3/trial_08"),
            (std::map<std::string, std::string>{{"notes.txt", "keep me\n"}}));
  EXPECT_EQ(snapshot(out / "dog3/trial_09"), unmarked);
  EXPECT_NE(r.err.find("left " + (out / "dog3/trial_09").string() + " alone"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out / "dog3/trial_01/grf.csv"));
}
