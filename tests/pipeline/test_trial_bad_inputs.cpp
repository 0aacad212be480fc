// Broken trial folders: each fails with a status that names what is wrong
// and where, and no numbers.
#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/lib/trial_runner.hpp"
#include "tests/pipeline/trial_fixture.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

std::string status_of(const fs::path& dir) {
  const DogConfig dog = load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
  const TrialRun run = process_trial(dir, dog, dir / "out");
  EXPECT_FALSE(run.summary.number("V_mps").has_value());
  EXPECT_FALSE(run.summary.number("ER").has_value());
  return run.summary.status;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// Replaces field `col` (0-based) of line `line` (0-based) in a CSV file.
void set_field(const fs::path& file, std::size_t line, std::size_t col, const std::string& v) {
  auto lines = lines_of(fixture::read_text(file));
  std::vector<std::string> f;
  std::stringstream ss(lines[line]);
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  f[col] = v;
  std::string row;
  for (std::size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + f[i];
  lines[line] = row;
  fixture::write_text(file, join(lines));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(BadTrial, MissingFile) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_missing");
  fs::remove(d / "markers.csv");
  EXPECT_EQ(status_of(d), "failed: " + (d / "markers.csv").string() + ": file not found");
}

TEST(BadTrial, MissingColumn) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_column");
  auto lines = lines_of(fixture::read_text(d / "grf.csv"));
  lines[0] = "time,Fx,Fy,Fzz";
  fixture::write_text(d / "grf.csv", join(lines));
  EXPECT_EQ(status_of(d), "failed: " + (d / "grf.csv").string() +
                              ":1: missing required column 'Fz' (header has: time,Fx,Fy,Fzz)");
}

TEST(BadTrial, NonNumericFieldNamesFileAndLine) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_number");
  set_field(d / "grf.csv", 41, 3, "12O.5");
  EXPECT_EQ(status_of(d),
            "failed: " + (d / "grf.csv").string() +
                ":42:4: field 'Fz': expected a number (or empty/NaN for missing), got '12O.5'");
}

TEST(BadTrial, NonMonotonicTime) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_time");
  set_field(d / "markers.csv", 11, 0, "0.03000");  // line 12, after t = 0.0375 on line 11
  const std::string s = status_of(d);
  EXPECT_TRUE(
      contains(s, (d / "markers.csv").string() +
                      ":12:1: field 'time': time is not increasing: 0.030000 s after 0.037500 s"))
      << s;
}

TEST(BadTrial, NonUniformRate) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_rate");
  auto lines = lines_of(fixture::read_text(d / "grf.csv"));
  lines.erase(lines.begin() + 100);  // a dropped sample: line 101 now jumps 2 ms
  fixture::write_text(d / "grf.csv", join(lines));
  const std::string s = status_of(d);
  EXPECT_TRUE(contains(
      s, (d / "grf.csv").string() +
             ":101:1: field 'time': non-uniform sampling: interval 0.002000 s differs from the "
             "file's interval 0.001000 s"))
      << s;
}

TEST(BadTrial, EmptyFile) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_empty");
  fixture::write_text(d / "grf.csv", "");
  EXPECT_EQ(status_of(d), "failed: " + (d / "grf.csv").string() +
                              ": file is empty: expected a header line and data rows");
}

TEST(BadTrial, AllNaNFootMarker) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_foot");
  auto lines = lines_of(fixture::read_text(d / "markers.csv"));
  // LF is marker 4 (trunk, LH, RH, LF, RF): columns 10..12.
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> f;
    std::stringstream ss(lines[i]);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    f.resize(16);
    f[10] = f[11] = f[12] = "NaN";
    std::string row;
    for (std::size_t c = 0; c < f.size(); ++c) row += (c ? "," : "") + f[c];
    lines[i] = row;
  }
  fixture::write_text(d / "markers.csv", join(lines));
  const std::string s = status_of(d);
  EXPECT_TRUE(contains(s, "failed: events:")) << s;
  EXPECT_TRUE(contains(s, "LF")) << s;
}

TEST(BadTrial, ForceRecordShorterThanTheStep) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_short");
  auto lines = lines_of(fixture::read_text(d / "grf.csv"));
  lines.resize(601);  // 0 to 0.599 s: no whole step with 0.1 s margin
  fixture::write_text(d / "grf.csv", join(lines));
  const std::string s = status_of(d);
  EXPECT_TRUE(contains(s, "failed: events:")) << s;
  EXPECT_TRUE(contains(s, "force record")) << s;
}

TEST(BadTrial, MarkerRoleNotInFile) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = fixture::copy_sample_trial(tmp, "bad_role");
  auto lines = lines_of(fixture::read_text(d / "markers.csv"));
  lines[0].replace(lines[0].find("trunk_x"), 7, "T10_x");
  lines[0].replace(lines[0].find("trunk_y"), 7, "T10_y");
  lines[0].replace(lines[0].find("trunk_z"), 7, "T10_z");
  fixture::write_text(d / "markers.csv", join(lines));
  const std::string s = status_of(d);
  EXPECT_TRUE(contains(s, "no marker 'trunk' for role trunk")) << s;
  EXPECT_TRUE(contains(s, "markers in the file: T10, LH, RH, LF, RF")) << s;
  // The error names the file the markers came from.
  EXPECT_TRUE(contains(s, "failed: " + (d / "markers.csv").string() + ":")) << s;
}

// A C3D trial's markers come from its .c3d: a marker the dog file names but the file lacks is
// reported against the .c3d (not trial.yaml or a made-up markers.csv).
TEST(BadTrial, MarkerRoleNotInC3dNamesTheC3d) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = tmp / "c3d_trial";
  fs::create_directories(d);
  fs::copy_file(fixture::source_dir() / "tests/data/c3d-org/Eb015pi.c3d", d / "Eb015pi.c3d");
  const std::string s = status_of(d);
  EXPECT_TRUE(contains(s, "failed: " + (d / "Eb015pi.c3d").string() + ":")) << s;
  EXPECT_TRUE(contains(s, "no marker 'trunk' for role trunk")) << s;
}
