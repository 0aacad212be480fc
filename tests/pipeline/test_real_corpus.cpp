// The real-data corpus through the commands a lab uses: every C3D, TRC, MOT and TSV under the
// real-data folder inspected (`quadwalk inspect --json`) and converted (`quadwalk convert`), with
// per file the plate count, rates, frame count and force values the folder's README states
// (tests/stages/load/real_files.hpp: not run when the folder is absent, as in a user's clone).

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/lib/subprocess.hpp"
#include "tests/stages/load/real_files.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using quadwalk::testing::shared_data;
using quadwalk::testing::TempDir;

namespace {

struct CommandRun {
  int status = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// The binary run from an argument vector (pipeline/lib/subprocess.hpp), never through a shell:
// the file names are the real folder's, whatever they hold.
CommandRun run(std::vector<std::string> args) {
  args.insert(args.begin(), QUADWALK_BINARY);
  const quadwalk::ProcessResult p = quadwalk::run_process(args);
  CommandRun r;
  r.status = p.started && p.signal == 0 ? p.exit_status : -1;
  r.out = p.out;
  r.err = p.err;
  return r;
}

json inspect(const std::string& rel) {
  const CommandRun r = run({"inspect", "--json", (shared_data() / rel).string()});
  EXPECT_EQ(r.status, 0) << rel << ": " << r.out << r.err;
  // The JSON is the last line (warnings never go to stdout, but be strict about the line).
  const auto nl = r.out.find_last_of('\n', r.out.size() - 2);
  return json::parse(nl == std::string::npos ? r.out : r.out.substr(nl + 1));
}

// grf.csv as columns by name; empty fields (missing samples) are NaN.
std::map<std::string, std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::size_t k = 0, b = 0;
    for (std::size_t e = 0; e <= line.size(); ++e) {
      if (e < line.size() && line[e] != ',') continue;
      const std::string f = line.substr(b, e - b);
      cols[names.at(k++)].push_back(f.empty() ? std::numeric_limits<double>::quiet_NaN()
                                              : std::stod(f));
      b = e + 1;
    }
  }
  return cols;
}

double max_of(const std::vector<double>& v) {
  double m = -std::numeric_limits<double>::infinity();
  for (double x : v) {
    if (std::isfinite(x)) m = std::max(m, x);
  }
  return m;
}

std::map<std::string, std::vector<double>> convert(const std::vector<std::string>& rels,
                                                   const TempDir& dir) {
  std::vector<std::string> args = {"convert"};
  for (const auto& r : rels) args.push_back((shared_data() / r).string());
  const fs::path o = dir.path() / fs::path(rels.front()).filename();
  args.insert(args.end(), {"-o", o.string()});
  const CommandRun r = run(args);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  return read_csv(o / "grf.csv");
}

bool mentions(const json& j, const std::string& part) {
  for (const auto& w : j.at("warnings")) {
    if (w.get<std::string>().find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

// The folder holds exactly the files this test knows: a new one must get its facts here.
TEST(RealCorpus, EveryFileIsCovered) {
  SKIP_WITHOUT_SHARED();
  const std::set<std::string> known = {"btkdata/FP1.C3D",
                                       "btkdata/FunctionalStatic.c3d",
                                       "btkdata/sample21.c3d",
                                       "c3d-org/Eb015pi.c3d",
                                       "c3d-org/Eb015sr.c3d",
                                       "c3d-org/Eb015vr.c3d",
                                       "c3d-org/TYPE-2.C3D",
                                       "c3d-org/TYPE-3.c3d",
                                       "c3d-org/TYPE-4.C3D",
                                       "ezc3d-testFiles/Optotrak.c3d",
                                       "ezc3d-testFiles/Qualisys.c3d",
                                       "opensim-core/markers_walk.trc",
                                       "opensim-core/std_walking5_markers.trc",
                                       "opensim-models/subject01_walk1.trc",
                                       "opensim-models/subject01_walk1_grf.mot",
                                       "qtm-tsv/trial_0013_G2.tsv",
                                       "qtm-tsv/trial_0013_G2_f_1.tsv"};
  std::set<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(shared_data())) {
    std::string ext = e.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".c3d" || ext == ".trc" || ext == ".mot" || ext == ".tsv") {
      found.insert(fs::relative(e.path(), shared_data()).generic_string());
    }
  }
  EXPECT_EQ(found, known);
}

// The c3d.org samples: the README's table (rates, frames, plates) and peaks without baseline;
// their ZERO frames are unloaded, so each baseline is subtracted and only raises the peaks.
TEST(RealCorpus, C3dOrgSamples) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  for (const char* name : {"Eb015pi.c3d", "Eb015vr.c3d", "Eb015sr.c3d"}) {
    const std::string rel = std::string("c3d-org/") + name;
    const json j = inspect(rel);
    EXPECT_EQ(j["point_rate_hz"], 50.0);
    EXPECT_EQ(j["analog_rate_hz"], 200.0);
    EXPECT_EQ(j["first_frame"], 1);
    EXPECT_EQ(j["last_frame"], 450);
    ASSERT_EQ(j["plates"].size(), 2u) << rel;
    for (const auto& p : j["plates"]) {
      EXPECT_EQ(p["baseline_subtracted"], true) << rel;
      EXPECT_EQ(p["negated"], false) << rel;
    }
    const auto g = convert({rel}, dir);
    EXPECT_EQ(g.at("time").size(), 1800u);
    // README: min FZ -838.5 / -836.2 N as stored, the unloaded plate at -18.6 / -25.9 N.
    EXPECT_GT(max_of(g.at("Fz_1")), 838.5 - 26.0 - 1.0) << rel;
    EXPECT_LT(max_of(g.at("Fz_1")), 838.5 - 18.6 + 1.0) << rel;
  }
  struct Case {
    const char* rel;
    std::size_t plates;
    double point_hz, analog_hz;
    long last;
    std::vector<double> peak_N;  // README peak FZ magnitude, no baseline
  };
  for (const Case& c : {Case{"c3d-org/TYPE-2.C3D", 1, 60, 1200, 199, {397.9}},
                        Case{"c3d-org/TYPE-4.C3D", 1, 60, 1200, 199, {390.5}},
                        Case{"c3d-org/TYPE-3.c3d", 4, 60, 60, 515, {726.6, 577.8, 515.3, 607.0}},
                        Case{"ezc3d-testFiles/Qualisys.c3d", 2, 200, 2000, 1044, {808.4, 839.7}}}) {
    const json j = inspect(c.rel);
    EXPECT_EQ(j["point_rate_hz"], c.point_hz) << c.rel;
    EXPECT_EQ(j["analog_rate_hz"], c.analog_hz) << c.rel;
    EXPECT_EQ(j["last_frame"], c.last) << c.rel;
    ASSERT_EQ(j["plates"].size(), c.plates) << c.rel;
    const auto g = convert({c.rel}, dir);
    for (std::size_t p = 0; p < c.plates; ++p) {
      const double peak = max_of(g.at("Fz_" + std::to_string(p + 1)));
      const bool baseline = j["plates"][p]["baseline_subtracted"].get<bool>();
      EXPECT_EQ(j["plates"][p]["negated"], false) << c.rel;
      if (baseline) {
        // The unloaded level removed: at least the stored peak less a few newtons of noise.
        EXPECT_GT(peak, c.peak_N[p] - 3.0) << c.rel << " plate " << p + 1;
        EXPECT_LT(peak, c.peak_N[p] + 250.0) << c.rel << " plate " << p + 1;
      } else {
        EXPECT_NEAR(peak, c.peak_N[p], 0.5) << c.rel << " plate " << p + 1;
      }
    }
  }
  // Qualisys: ZERO = [0, 0] (no baseline); frames 705..1044 start at 3.52 s.
  EXPECT_EQ(inspect("ezc3d-testFiles/Qualisys.c3d")["first_frame"], 705);
}

// FunctionalStatic.c3d: a subject standing on two plates through the loaded ZERO frames. The
// window is no baseline (said, per plate in the JSON); the total stays 579-591 N throughout.
TEST(RealCorpus, FunctionalStaticKeepsTheStandingSubject) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  const json j = inspect("btkdata/FunctionalStatic.c3d");
  EXPECT_EQ(j["point_rate_hz"], 120.0);
  EXPECT_EQ(j["analog_rate_hz"], 1080.0);
  EXPECT_EQ(j["first_frame"], 16);
  EXPECT_EQ(j["last_frame"], 670);
  ASSERT_EQ(j["plates"].size(), 3u);
  for (const auto& p : j["plates"]) EXPECT_EQ(p["baseline_subtracted"], false);
  EXPECT_TRUE(mentions(j, "ZERO frames are no baseline: the plate is loaded there"));
  const auto g = convert({"btkdata/FunctionalStatic.c3d"}, dir);
  double lo = 1e9, hi = -1e9, m1 = 0.0, m2 = 0.0;
  for (std::size_t i = 0; i < g.at("Fz").size(); ++i) {
    lo = std::min(lo, g.at("Fz")[i]);
    hi = std::max(hi, g.at("Fz")[i]);
    m1 += g.at("Fz_1")[i] / static_cast<double>(g.at("Fz").size());
    m2 += g.at("Fz_2")[i] / static_cast<double>(g.at("Fz").size());
  }
  EXPECT_GE(lo, 578.5);  // the README's 579-591 N, rounded
  EXPECT_LE(hi, 591.0);
  EXPECT_NEAR(m1, 287.0, 5.0);
  EXPECT_NEAR(m2, 309.0, 5.0);
}

// sample21.c3d: a zero-filled tail from frame 201 does not vote; plate 1 pushes up with about
// 1118 N at 1.841 s, and the filler is missing, not a force.
TEST(RealCorpus, Sample21SignFromTheStance) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  const json j = inspect("btkdata/sample21.c3d");
  EXPECT_EQ(j["point_rate_hz"], 60.0);
  EXPECT_EQ(j["analog_rate_hz"], 1020.0);
  EXPECT_EQ(j["last_frame"], 574);
  ASSERT_EQ(j["plates"].size(), 2u);
  for (const auto& p : j["plates"]) EXPECT_EQ(p["negated"], false);
  EXPECT_TRUE(mentions(j, "from frame 201 on hold every channel's raw 0"));
  const auto g = convert({"btkdata/sample21.c3d"}, dir);
  const auto& t = g.at("time");
  std::size_t k = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::fabs(t[i] - 1.841) < std::fabs(t[k] - 1.841)) k = i;
  }
  EXPECT_NEAR(g.at("Fz_1")[k], 1118.0, 10.0) << "t = " << t[k];
  EXPECT_TRUE(std::isnan(g.at("Fz_1").back()));
}

// FP1.C3D: POINT:UNITS 'mete' read as metres (largest coordinate about 2.14 m); converted.
TEST(RealCorpus, Fp1TruncatedUnit) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  const json j = inspect("btkdata/FP1.C3D");
  EXPECT_EQ(j["point_units"], "m");
  EXPECT_TRUE(mentions(j, "POINT:UNITS 'mete' is read as 'm'"));
  ASSERT_EQ(j["plates"].size(), 1u);
  EXPECT_EQ(j["plates"][0]["type"], 3);
  convert({"btkdata/FP1.C3D"}, dir);
  const auto m = read_csv(dir.path() / "FP1.C3D" / "markers.csv");
  double big = 0.0;
  for (const auto& [name, col] : m) {
    if (name == "time") continue;
    for (double x : col) {
      if (std::isfinite(x)) big = std::max(big, std::fabs(x));
    }
  }
  EXPECT_NEAR(big, 2.14, 0.01);
}

// Optotrak.c3d: header last frame 1149, 29 frames stored; read with a warning. It has no
// force plates, so `convert` refuses it as a trial, saying why.
TEST(RealCorpus, OptotrakFramesFromTheFileSize) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  const json j = inspect("ezc3d-testFiles/Optotrak.c3d");
  EXPECT_EQ(j["first_frame"], 1);
  EXPECT_EQ(j["last_frame"], 29);
  EXPECT_EQ(j["markers"].size(), 54u);
  EXPECT_EQ(j["point_rate_hz"], 30.0);
  EXPECT_TRUE(mentions(j, "29 frames are read"));
  const CommandRun r = run({"convert", (shared_data() / "ezc3d-testFiles/Optotrak.c3d").string(),
                            "-o", (dir.path() / "opto").string()});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("no force plates"), std::string::npos) << r.err;
}

// The TRC files: markers_walk.trc's double tabs, std_walking5's Time column against DataRate.
// A .trc alone is no trial (`convert` asks for its .mot).
TEST(RealCorpus, OpenSimMarkerFiles) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  json j = inspect("opensim-core/markers_walk.trc");
  EXPECT_EQ(j["markers"].size(), 41u);
  EXPECT_EQ(j["last_frame"].get<long>() - j["first_frame"].get<long>() + 1, 238);
  EXPECT_EQ(j["point_units"], "mm");
  EXPECT_EQ(j["point_rate_hz"], 100.0);
  j = inspect("opensim-core/std_walking5_markers.trc");
  EXPECT_NEAR(j["start_time_s"].get<double>(), 0.0, 1e-9);
  // Rows 0.04 s apart to 4.4 s, then a last row at 4.408 s, off that grid: dropped, said.
  EXPECT_NEAR(j["end_time_s"].get<double>(), 4.4, 1e-9);
  EXPECT_TRUE(
      mentions(j, "row 112 at t = 4.408 s is off the 0.04 s grid; that last row is dropped"));
  EXPECT_NEAR(j["point_rate_hz"].get<double>(), 25.0, 1e-9);
  EXPECT_EQ(j["data_rate_hz"], 250.0);
  EXPECT_TRUE(mentions(j, "the Time column is used"));
  const CommandRun r = run({"convert", (shared_data() / "opensim-core/markers_walk.trc").string(),
                            "-o", (dir.path() / "mw").string()});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("without a .mot"), std::string::npos) << r.err;

  j = inspect("opensim-models/subject01_walk1.trc");
  EXPECT_EQ(j["point_rate_hz"], 60.0);
  EXPECT_EQ(j["last_frame"], 151);
  EXPECT_EQ(j["markers"].size(), 41u);
  j = inspect("opensim-models/subject01_walk1_grf.mot");
  EXPECT_EQ(j["plates"].size(), 2u);
  EXPECT_EQ(j["last_frame"], 1501);
  const auto g = convert(
      {"opensim-models/subject01_walk1.trc", "opensim-models/subject01_walk1_grf.mot"}, dir);
  EXPECT_EQ(g.at("time").size(), 1501u);
  EXPECT_NEAR(max_of(g.at("Fz_1")), 805.0, 10.0);
  EXPECT_NEAR(max_of(g.at("Fz_2")), 811.0, 10.0);
}

// The QTM pair: 232 frames at 200 Hz from frame 3162, 19 markers; plate 1's Fz peaks at 713.4 N.
TEST(RealCorpus, QtmPair) {
  SKIP_WITHOUT_SHARED();
  TempDir dir = TempDir::for_current_test();
  json j = inspect("qtm-tsv/trial_0013_G2.tsv");
  EXPECT_EQ(j["point_rate_hz"], 200.0);
  EXPECT_EQ(j["first_frame"], 3162);
  EXPECT_EQ(j["last_frame"], 3393);
  EXPECT_EQ(j["markers"].size(), 19u);
  j = inspect("qtm-tsv/trial_0013_G2_f_1.tsv");
  EXPECT_EQ(j["analog_rate_hz"], 200.0);
  EXPECT_EQ(j["plates"].size(), 1u);
  const auto g = convert({"qtm-tsv/trial_0013_G2.tsv", "qtm-tsv/trial_0013_G2_f_1.tsv"}, dir);
  EXPECT_EQ(g.at("time").size(), 232u);
  EXPECT_NEAR(max_of(g.at("Fz_1")), 713.4, 0.1);
}
