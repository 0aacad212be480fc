// Golden outputs, as SUNDIALS keeps answer files: the bundled study's trials.csv and a few
// /energetics and /model scalars per trial, at fixed precision, in tests/golden/. Any change of
// a number shows here. golden/versions.txt records the stage versions the goldens were made
// with, so a test can tell "a number changed but its stage's version did not" (stored results
// of users would be silently stale: bump the version) from "the version was bumped" (review the
// change, then regenerate with scripts/update_golden.sh).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/config.hpp"
#include "pipeline/lib/registry.hpp"
#include "pipeline/lib/summary.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/h5store.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

const fs::path kGolden = fixture::source_dir() / "tests/golden";

// The scalars kept per trial: (stage, attribute).
const std::vector<std::pair<std::string, std::string>> kScalars = {
    {"energetics", "energy_recovery"},
    {"energetics", "Ep_amp_obs_J"},
    {"energetics", "sum_pos_Em_J"},
    {"model", "Ep_amp_mod_J"},
    {"model", "E_total_J"},
    {"model", "dE_hind_J"},
    {"model", "dE_fore_J"},
    {"model", "compression_ratio"},
    {"model", "compression_ratio_biped"}};

struct Actual {
  std::string trials_csv;
  std::string scalars;   // "dog/trial stage.attr value" lines, %.8g
  std::string versions;  // "stage version" lines
};

std::string g8(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.8g", v);
  return buf;
}

const Actual& actual() {
  static const Actual a = [] {
    static const TempDir tmp("golden");
    Actual out;
    const StudyConfig study = load_run_config(fixture::source_dir() / "config/study.yaml");
    out.trials_csv = summary_csv_header() + "\n";
    h5::configure_library();
    for (const BatchJob& job : study_jobs(study)) {
      const TrialRun run = process_trial(job.trial_dir, *job.dog, tmp / job.dog->id);
      out.trials_csv += summary_csv_row(run.summary) + "\n";
      if (!run.summary.ok()) continue;
      const h5::File f = h5::open_read(run.h5_file.string());
      for (const auto& [stage, attr] : kScalars) {
        out.scalars += run.summary.dog + "/" + run.summary.trial + " " + stage + "." + attr + " " +
                       g8(h5::read_scalar(f.open_group(stage), attr)) + "\n";
      }
    }
    for (const StageDecl* s : builtin_registry().stages()) {
      // The goldens are made at the defaults: a stage that is off there made none of them.
      if (!s->is_enabled(s->default_params())) continue;
      out.versions += s->name + " " + std::to_string(s->version) + "\n";
    }
    // scripts/update_golden.sh: write the answer files instead of comparing.
    if (const char* dir = std::getenv("QUADWALK_UPDATE_GOLDEN")) {
      fixture::write_text(fs::path(dir) / "trials.csv", out.trials_csv);
      fixture::write_text(fs::path(dir) / "scalars.txt", out.scalars);
      fixture::write_text(fs::path(dir) / "versions.txt", out.versions);
    }
    return out;
  }();
  return a;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split_csv(const std::string& row) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : row) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// The stage versions the goldens were made with.
std::map<std::string, long> golden_versions() {
  std::map<std::string, long> v;
  for (const auto& l : lines(fixture::read_text(kGolden / "versions.txt"))) {
    std::istringstream in(l);
    std::string name;
    long version = 0;
    if (in >> name >> version) v[name] = version;
  }
  return v;
}

// The stage that declares summary column `column` (dog, trial, status: the runner).
const StageDecl* owner_of_column(const std::string& column) {
  for (const StageDecl* s : builtin_registry().stages()) {
    for (const auto& c : s->columns) {
      if (c.name == column) return s;
    }
  }
  return column == "flags" ? builtin_registry().find("com") : nullptr;
}

// What a changed golden value means for its stage.
std::string diagnosis(const StageDecl* stage) {
  if (!stage) return "a runner column changed";
  const auto old = golden_versions();
  const auto it = old.find(stage->name);
  if (it != old.end() && it->second == stage->version) {
    return "stage '" + stage->name + "' changed a result but its version is still " +
           std::to_string(stage->version) +
           ": bump its version (stored trial files would be reused with the old numbers), "
           "then regenerate with scripts/update_golden.sh";
  }
  return "stage '" + stage->name + "' is now version " + std::to_string(stage->version) +
         ": review the change, then regenerate with scripts/update_golden.sh";
}

}  // namespace

TEST(Golden, TrialsCsvOfTheBundledStudy) {
  const auto want = lines(fixture::read_text(kGolden / "trials.csv"));
  const auto got = lines(actual().trials_csv);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got.front(), want.front()) << "the columns changed";
  const auto header = split_csv(want.front());
  for (std::size_t r = 1; r < want.size(); ++r) {
    const auto w = split_csv(want[r]);
    const auto g = split_csv(got[r]);
    ASSERT_EQ(g.size(), w.size()) << got[r];
    for (std::size_t c = 0; c < w.size(); ++c) {
      EXPECT_EQ(g[c], w[c]) << w[0] << "/" << w[1] << " " << header[c] << ": "
                            << diagnosis(owner_of_column(header[c]));
    }
  }
}

TEST(Golden, EnergeticsAndModelScalars) {
  const auto want = lines(fixture::read_text(kGolden / "scalars.txt"));
  const auto got = lines(actual().scalars);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    std::istringstream wi(want[i]), gi(got[i]);
    std::string wtrial, wkey, gtrial, gkey;
    double wv = 0, gv = 0;
    wi >> wtrial >> wkey >> wv;
    gi >> gtrial >> gkey >> gv;
    ASSERT_EQ(gtrial + " " + gkey, wtrial + " " + wkey);
    // 8 significant digits are stored; compilers and optimisation levels may differ in the
    // last ulps of the model's root finding, never in the 7th digit.
    EXPECT_NEAR(gv, wv, 5e-7 * std::fabs(wv) + 1e-12)
        << wtrial << " " << wkey << ": "
        << diagnosis(builtin_registry().find(wkey.substr(0, wkey.find('.'))));
  }
}

TEST(Golden, RecordsTheCurrentStageVersions) {
  const auto old = golden_versions();
  for (const StageDecl* s : builtin_registry().stages()) {
    if (!s->is_enabled(s->default_params())) continue;  // off at the defaults: made no golden
    ASSERT_TRUE(old.count(s->name)) << "no golden version for stage " << s->name;
    EXPECT_EQ(old.at(s->name), s->version)
        << "stage '" << s->name << "' changed version: review the golden outputs' changes "
        << "and regenerate them with scripts/update_golden.sh";
  }
}
