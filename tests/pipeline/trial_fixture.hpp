#pragma once
// Copies of the bundled sample trial for tests that break one thing in it.

#include <filesystem>
#include <string>

#include "tests/support/temp_dir.hpp"

namespace quadwalk::fixture {

// sample_trials/dog3/trial_01 copied to the folder `name` inside `tmp` (the test's own
// temporary folder, removed with it).
std::filesystem::path copy_sample_trial(const testing::TempDir& tmp, const std::string& name);
std::filesystem::path source_dir();
std::string read_text(const std::filesystem::path& p);
void write_text(const std::filesystem::path& p, const std::string& text);
// The value of `key:` under truth: in a trial.yaml, as a number.
double truth_value(const std::filesystem::path& trial_dir, const std::string& key);

}  // namespace quadwalk::fixture
