// Issue 14: dog ids and trial names are single safe folder names; two trial folders that would
// write the same file are an error naming both (docs/robustness.md, "Safety: names, commands
// and set-up").

#include <gtest/gtest.h>

#include "pipeline/lib/config.hpp"
#include "stages/common/errors.hpp"
#include "tests/safety/safety_support.hpp"

using namespace quadwalk;
using namespace quadwalk::safety;

namespace {

std::string config_error(const fs::path& file) {
  try {
    load_dog_file(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string trial_folders_error(const DogConfig& dog) {
  try {
    trial_folders(dog);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

// dog3's first sample trial copied to `dir`.
void copy_trial(const fs::path& dir) {
  fs::create_directories(dir.parent_path());
  fs::copy(source_dir() / "sample_trials/dog3/trial_01", dir, fs::copy_options::recursive);
}

}  // namespace

TEST(SafetyNames, HostileDogIdsAreConfigurationErrorsNamingFileLineAndKey) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  // In YAML double quotes: \x01 and \t are control characters, \\ a backslash.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"../../x", "starts with '.'"},      {(tmp / "abs").string(), "path separator"},
      {"a/b", "path separator"},           {"a\\\\b", "path separator"},
      {"-x", "starts with '-'"},           {".hidden", "starts with '.'"},
      {"..", "starts with '.'"},           {"a\\x01b", "control character"},
      {"tab\\there", "control character"}, {"", "empty"},
      {"summary", "OUT/summary/"},         {std::string(129, 'a'), "longer than 128 bytes"}};
  for (const auto& [id, why] : cases) {
    const fs::path file = tmp / "dog.yaml";
    write_text(file, dog3_yaml(id, "trials/*"));
    const std::string e = config_error(file);
    // The id stands on line 1, its value at column 5.
    EXPECT_EQ(e.rfind(file.string() + ":1:5: key 'id': ", 0), 0u) << id << ": " << e;
    EXPECT_NE(e.find("cannot be a dog id: "), std::string::npos) << id << ": " << e;
    EXPECT_NE(e.find(why), std::string::npos) << id << ": " << e;
  }
}

TEST(SafetyNames, NamesThatRealLabsUseAreAccepted) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  for (const std::string id : {"dog 3's", "Rex-2", "a..b", "d\xc3\xa9j\xc3\xa0", "x;y"}) {
    const fs::path file = tmp / "dog.yaml";
    write_text(file, dog3_yaml(id, "trials/*"));
    EXPECT_EQ(config_error(file), "<no error>") << id;
  }
}

TEST(SafetyNames, UnsafeTrialFolderNameIsAnErrorNamingTheFolderAndTheGlobsLine) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  copy_trial(tmp / "trials/trial_01");
  copy_trial(tmp / "trials/-rf");
  const fs::path file = tmp / "dog.yaml";
  write_text(file, dog3_yaml("dog3", "trials/*"));
  const std::string e = trial_folders_error(load_dog_file(file));
  EXPECT_EQ(e.rfind(file.string() + ":8: key 'trials': ", 0), 0u) << e;
  EXPECT_NE(e.find("'-rf' cannot be a trial name: it starts with '-'"), std::string::npos) << e;

  // A glob that reaches hidden folders, and a name with a control character.
  fs::remove_all(tmp / "trials/-rf");
  copy_trial(tmp / "trials/.old");
  write_text(file, dog3_yaml("dog3", "trials/.o*"));
  EXPECT_NE(trial_folders_error(load_dog_file(file)).find("'.old' cannot be a trial name"),
            std::string::npos);
  fs::remove_all(tmp / "trials/.old");
  copy_trial(tmp / "trials/bad\x07name");
  write_text(file, dog3_yaml("dog3", "trials/*"));
  EXPECT_NE(trial_folders_error(load_dog_file(file)).find("'bad\\x07name'"), std::string::npos);
}

TEST(SafetyNames, TwoTrialFoldersOfOneNameAreAnErrorNamingBoth) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  copy_trial(tmp / "day1/trial_01");
  copy_trial(tmp / "day2/trial_01");
  const fs::path file = tmp / "dog.yaml";
  write_text(file, dog3_yaml("dog3", "day*/trial_*"));
  const std::string e = trial_folders_error(load_dog_file(file));
  EXPECT_EQ(e.rfind(file.string() + ":8: key 'trials': ", 0), 0u) << e;
  EXPECT_NE(e.find((tmp / "day1/trial_01").string()), std::string::npos) << e;
  EXPECT_NE(e.find((tmp / "day2/trial_01").string()), std::string::npos) << e;
  EXPECT_NE(e.find("dog3/trial_01.h5"), std::string::npos) << e;
}

// Through the binary: exit 2 before any work, nothing written anywhere, and once the names are
// fixed, results identical to a run that never met the bad names.
TEST(SafetyNames, RunRefusesBeforeWritingAndTheFixedRunMatchesAnUndisturbedOne) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  copy_trial(tmp / "day1/trial_01");
  copy_trial(tmp / "day2/trial_01");
  const fs::path file = tmp / "dog.yaml";
  // An absolute id inside this test's own folder: the run must not write there either.
  const fs::path absolute = tmp / "abs";
  for (const auto& [id, glob] : std::vector<std::pair<std::string, std::string>>{
           {"../../escaped", "day1/*"}, {absolute.string(), "day1/*"}, {"dog3", "day*/trial_*"}}) {
    write_text(file, dog3_yaml(id, glob));
    const auto before = snapshot(tmp.path(), {"logs"});
    const Result r = run_quadwalk_split(
        {"run", file.string(), "-o", (tmp / "out").string(), "-j", "1", "--no-figures"},
        tmp / "logs", tmp.path());
    EXPECT_EQ(r.status, 2) << id << "\n" << r.err;
    EXPECT_NE(r.err.find("configuration error: " + file.string() + ":"), std::string::npos)
        << r.err;
    EXPECT_EQ(snapshot(tmp.path(), {"logs"}), before) << id << ": something was written";
    EXPECT_FALSE(fs::exists(tmp / "escaped"));
    EXPECT_FALSE(fs::exists(absolute));
  }
  // Fixed: the second folder renamed. The same trial under its new name gives the same row.
  fs::rename(tmp / "day2/trial_01", tmp / "day2/trial_01b");
  write_text(file, dog3_yaml("dog3", "day*/trial_*"));
  const Result fixed = run_quadwalk_split(
      {"run", file.string(), "-o", (tmp / "out").string(), "-j", "1", "--no-figures", "-q"},
      tmp / "logs", tmp.path());
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  write_text(tmp / "alone.yaml", dog3_yaml("dog3", "day1/trial_*"));
  ASSERT_EQ(run_quadwalk_split({"run", (tmp / "alone.yaml").string(), "-o",
                                (tmp / "alone").string(), "-j", "1", "--no-figures", "-q"},
                               tmp / "logs", tmp.path())
                .status,
            0);
  const std::string rows = read_text(tmp / "out/summary/trials.csv");
  const std::string alone = read_text(tmp / "alone/summary/trials.csv");
  const std::string row01 = alone.substr(alone.find("\ndog3,trial_01,") + 1);
  EXPECT_NE(rows.find(row01), std::string::npos) << rows;
  const std::string row01b = "dog3,trial_01b," + row01.substr(std::string("dog3,trial_01,").size());
  EXPECT_NE(rows.find(row01b), std::string::npos) << rows;
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 3);  // header and two rows
}
