// The study-level stages (pipeline/lib/study_stages.hpp): a second run rebuilds nothing, a
// changed input rebuilds exactly the stages that read it, a deleted file its stage only, a
// version bump its stage (and the stages after it), a failed stage is retried; the recorded
// hash is the SHA-256 of the documented text. Tables-only tests need no gnuplot; the ones
// drawing figures are skipped without it. Every output folder is a TempDir.
#include "pipeline/lib/study_stages.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/plots.hpp"
#include "pipeline/lib/subprocess.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/sha256.hpp"
#include "stages/common/version.hpp"
#include "stages/uncertainty/params.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;
using Names = std::vector<std::string>;

namespace {

// Two dogs, four made-up trials each (no trial files: Fig. 3 names none).
StudySummary synthetic_study(const fs::path& out) {
  StudySummary s;
  s.study = "synthetic";
  s.dogs.push_back({"dogA", "Collie", "male", 21.7, 0.46, 0.52, 0.47, false});
  s.dogs.push_back({"dogB", "Whippet", "female", 13.0, 0.36, 0.37, 0.33, false});
  for (const auto& d : s.dogs) {
    for (int k = 0; k < 4; ++k) {
      TrialSummary t;
      t.dog = d.id;
      t.trial = "trial_0" + std::to_string(k + 1);
      t.texts["direction"] = "+x";
      t.set_number("V_mps", 1.0 + 0.1 * k);
      t.set_number("T_s", 0.6);
      t.set_number("phase_pct", 10.0 + k);
      t.set_number("theta_hind_deg", 24.0 + k);
      t.set_number("froude", 0.2 + 0.05 * k);
      t.set_number("ER", 0.6 + 0.02 * k);
      t.set_number("CR", 0.3 + 0.01 * k);
      s.trials.push_back(t);
      s.trial_files.push_back(out / d.id / (t.trial + ".h5"));
    }
  }
  return s;
}

StudyStageOptions tables_only() {
  StudyStageOptions o;
  o.figures = false;
  return o;
}

std::map<std::string, fs::file_time_type> mtimes(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> m;
  for (const auto& e : fs::directory_iterator(dir)) {
    m[e.path().filename().string()] = fs::last_write_time(e.path());
  }
  return m;
}

nlohmann::json records(const fs::path& out) {
  return nlohmann::json::parse(fixture::read_text(out / "summary" / kStudyProvenanceFile));
}

const StudyStage& stage_named(const std::vector<StudyStage>& stages, const std::string& name) {
  for (const auto& s : stages) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no study stage " + name);
}

// A test-only stage writing `file`; it throws while *fail is true.
StudyStage flaky_stage(const std::string& name, const std::string& file, const bool* fail) {
  return {.name = name,
          .reads = {StudyInput::trial_rows},
          .outputs = [file](const StudyRun&) { return Names{file}; },
          .build =
              [file, fail](StudyBuild& b) {
                if (*fail) throw std::runtime_error("made to fail");
                b.put(file, "rows: " + std::to_string(b.study.trials.size()) + "\n");
              }};
}

}  // namespace

TEST(StudyStages, RegistryDeclaresEveryStudyOutput) {
  Names names;
  for (const auto& s : study_stages()) names.push_back(s.name);
  EXPECT_EQ(names, (Names{"trials", "table1", "fig4_fits", "fig4", "fig3", "uncertainty", "tornado",
                          "report"}));
  const StudySummary s = synthetic_study("unused");
  const StudyRun run = StudyRun::read(s);
  EXPECT_EQ(stage_named(study_stages(), "fig4_fits").outputs(run),
            (Names{"fig4_fits.csv", "fig4_data.csv", "fig4_caption.txt"}));
  EXPECT_EQ(stage_named(study_stages(), "fig4").outputs(run),
            (Names{"fig4.gp", "fig4.png", "fig4.svg"}));
  EXPECT_TRUE(stage_named(study_stages(), "fig3").outputs(run).empty());     // fig3_trials is empty
  EXPECT_TRUE(stage_named(study_stages(), "tornado").outputs(run).empty());  // no trial files
}

TEST(StudyStages, SecondRunRebuildsNothingAndLeavesEveryFileAlone) {
  const TempDir out = TempDir::for_current_test();
  const StudySummary s = synthetic_study(out.path());
  const StudyStagesResult first = run_study_stages(s, out.path(), tables_only());
  EXPECT_EQ(first.rebuilt, (Names{"trials", "table1", "fig4_fits", "uncertainty", "report"}));
  EXPECT_EQ(first.skipped, (Names{"fig4", "fig3", "tornado"}));
  EXPECT_TRUE(first.failed.empty());

  // trials.csv: the header, then each row as summary_csv_row gives it.
  std::string expected = summary_csv_header() + "\n";
  for (const auto& t : s.trials) expected += summary_csv_row(t) + "\n";
  EXPECT_EQ(fixture::read_text(out / "summary/trials.csv"), expected);
  // Table 1 of dogA: theta_hind 24..27 deg: mean 25.5, s.d. sqrt(5/3).
  EXPECT_NE(fixture::read_text(out / "summary/table1.csv")
                .find("dogA,Collie,male,21.7,0.46,0.52,0.47,4,25.5,1.29099,11.5,1.29099,"),
            std::string::npos);

  // The recorded hash is the SHA-256 of the documented text (name, version, quadwalk version,
  // build commit, then each input; every part as "<key> <length>\n<text>\n").
  auto part = [](const std::string& k, const std::string& v) {
    return k + " " + std::to_string(v.size()) + "\n" + v + "\n";
  };
  const std::string text = part("stage", "trials") + part("version", "1") +
                           part("quadwalk_version", kQuadwalkVersion) +
                           part("build_commit", kBuildCommit) + part("trial_rows", expected);
  const auto rec = records(out.path());
  EXPECT_EQ(rec["stages"]["trials"]["input_hash"], sha256_hex(text));
  EXPECT_EQ(rec["stages"]["trials"]["version"], 1);
  EXPECT_EQ(rec["stages"]["trials"]["outputs"], nlohmann::json::array({"trials.csv"}));
  EXPECT_EQ(rec["stages"]["report"]["outputs"], nlohmann::json::array({"report.html"}));
  EXPECT_FALSE(rec["stages"].contains("fig4"));  // skipped, never built
  EXPECT_EQ(rec["quadwalk_version"], kQuadwalkVersion);

  const auto before = mtimes(out / "summary");
  const StudyStagesResult second = run_study_stages(s, out.path(), tables_only());
  EXPECT_TRUE(second.rebuilt.empty());
  EXPECT_EQ(second.up_to_date, (Names{"trials", "table1", "fig4_fits", "uncertainty", "report"}));
  EXPECT_TRUE(second.written.empty());
  EXPECT_EQ(mtimes(out / "summary"), before);  // provenance.json included
}

TEST(StudyStages, ChangedInputsRebuildExactlyTheStagesReadingThem) {
  const TempDir out = TempDir::for_current_test();
  StudySummary s = synthetic_study(out.path());
  run_study_stages(s, out.path(), tables_only());

  s.trials[5].set_number("ER", 0.9);  // one trial's row
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt,
            (Names{"trials", "table1", "fig4_fits", "report"}));
  EXPECT_NE(fixture::read_text(out / "summary/fig4_data.csv").find("dogB,0.25,0.9,0.31\n"),
            std::string::npos);

  s.dogs[1].breed = "Greyhound";  // a dog file: not in trials.csv
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt,
            (Names{"table1", "fig4_fits", "report"}));

  s.study = "renamed";  // only the report shows the study's name
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt, (Names{"report"}));
  EXPECT_NE(fixture::read_text(out / "summary/report.html").find("quadwalk study: renamed"),
            std::string::npos);

  EXPECT_TRUE(run_study_stages(s, out.path(), tables_only()).rebuilt.empty());
}

TEST(StudyStages, DeletedOutputRebuildsItsStageOnlyWithTheSameBytes) {
  const TempDir out = TempDir::for_current_test();
  const StudySummary s = synthetic_study(out.path());
  run_study_stages(s, out.path(), tables_only());
  const std::string table1 = fixture::read_text(out / "summary/table1.csv");
  const std::string caption = fixture::read_text(out / "summary/fig4_caption.txt");

  fs::remove(out / "summary/table1.csv");
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt, (Names{"table1"}));
  EXPECT_EQ(fixture::read_text(out / "summary/table1.csv"), table1);

  fs::remove(out / "summary/fig4_caption.txt");
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt, (Names{"fig4_fits"}));
  EXPECT_EQ(fixture::read_text(out / "summary/fig4_caption.txt"), caption);

  // Without its record file, or with a broken one, every stage is built again; --force too.
  fs::remove(out / "summary" / kStudyProvenanceFile);
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt.size(), 5u);
  fixture::write_text(out / "summary" / kStudyProvenanceFile, "{\"stages\": {\"trials\": 3,");
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt.size(), 5u);
  fixture::write_text(out / "summary" / kStudyProvenanceFile,
                      "{\"stages\": {\"trials\": {\"version\": \"1\", \"input_hash\": 5}}}");
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only()).rebuilt.size(), 5u);
  EXPECT_TRUE(run_study_stages(s, out.path(), tables_only()).rebuilt.empty());
  StudyStageOptions force = tables_only();
  force.force = true;
  EXPECT_EQ(run_study_stages(s, out.path(), force).rebuilt.size(), 5u);
}

TEST(StudyStages, VersionChangeRebuildsTheStageAndTheStagesAfterIt) {
  const TempDir out = TempDir::for_current_test();
  const StudySummary s = synthetic_study(out.path());
  run_study_stages(s, out.path(), tables_only());
  std::vector<StudyStage> bumped = study_stages();
  int table1_version = 0;
  for (auto& st : bumped) {
    if (st.name == "table1") table1_version = ++st.version;
  }
  ASSERT_GT(table1_version, 1);
  // The report comes after table1 (it embeds Table 1).
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only(), bumped).rebuilt,
            (Names{"table1", "report"}));
  EXPECT_EQ(records(out.path())["stages"]["table1"]["version"], table1_version);
  EXPECT_TRUE(run_study_stages(s, out.path(), tables_only(), bumped).rebuilt.empty());

  std::vector<StudyStage> fits_bumped = study_stages();
  for (auto& st : fits_bumped) {
    if (st.name == "fig4_fits") st.version = 7;
  }
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only(), fits_bumped).rebuilt,
            (Names{"table1", "fig4_fits", "report"}));  // table1 back at its own version
}

TEST(StudyStages, FailedStageRecordsNoHashAndIsRetried) {
  const TempDir out = TempDir::for_current_test();
  const StudySummary s = synthetic_study(out.path());
  bool fail = true;
  std::vector<StudyStage> stages = study_stages();
  stages.push_back(flaky_stage("flaky", "flaky.txt", &fail));
  // A stage that does not write a file it declares (as a figure without gnuplot) failed too.
  stages.push_back({.name = "lazy",
                    .outputs = [](const StudyRun&) { return Names{"lazy.txt"}; },
                    .build = [](StudyBuild&) {}});

  const StudyStagesResult first = run_study_stages(s, out.path(), tables_only(), stages);
  EXPECT_EQ(first.failed, (Names{"flaky", "lazy"}));
  EXPECT_EQ(first.rebuilt,
            (Names{"trials", "table1", "fig4_fits", "uncertainty", "report", "flaky", "lazy"}));
  // Errors, each naming its stage: the command exits 1 (docs/spec/interface.md).
  EXPECT_EQ(first.errors, (Names{"flaky: made to fail", "lazy: did not write lazy.txt"}));
  EXPECT_TRUE(first.notes.empty());
  EXPECT_FALSE(records(out.path())["stages"].contains("flaky"));
  EXPECT_FALSE(records(out.path())["stages"].contains("lazy"));

  // Still failing: tried again, the others left alone.
  EXPECT_EQ(run_study_stages(s, out.path(), tables_only(), stages).rebuilt,
            (Names{"flaky", "lazy"}));
  stages.pop_back();
  fail = false;
  const StudyStagesResult fixed = run_study_stages(s, out.path(), tables_only(), stages);
  EXPECT_EQ(fixed.rebuilt, (Names{"flaky"}));
  EXPECT_TRUE(fixed.failed.empty());
  EXPECT_EQ(fixture::read_text(out / "summary/flaky.txt"), "rows: 8\n");
  EXPECT_TRUE(records(out.path())["stages"].contains("flaky"));
  EXPECT_TRUE(run_study_stages(s, out.path(), tables_only(), stages).rebuilt.empty());
}

TEST(StudyStages, FigureStagesSkippedWithFiguresOffKeepTheirRecords) {
  const TempDir out = TempDir::for_current_test();
  const StudySummary s = synthetic_study(out.path());
  bool fail = false;
  std::vector<StudyStage> stages = {flaky_stage("drawing", "drawing.txt", &fail)};
  stages[0].figure = true;
  EXPECT_EQ(run_study_stages(s, out.path(), {}, stages).rebuilt, (Names{"drawing"}));
  const auto hash = records(out.path())["stages"]["drawing"]["input_hash"];
  const StudyStagesResult off = run_study_stages(s, out.path(), tables_only(), stages);
  EXPECT_EQ(off.skipped, (Names{"drawing"}));
  EXPECT_EQ(records(out.path())["stages"]["drawing"]["input_hash"], hash);
  EXPECT_EQ(run_study_stages(s, out.path(), {}, stages).up_to_date, (Names{"drawing"}));
}

TEST(StudyStages, MalformedRegistryIsRefused) {
  const TempDir out = TempDir::for_current_test();
  const StudySummary s = synthetic_study(out.path());
  bool fail = false;
  std::vector<StudyStage> stages = {flaky_stage("a", "a.txt", &fail)};
  stages[0].after = {"b"};
  EXPECT_THROW(run_study_stages(s, out.path(), {}, stages), std::logic_error);
  stages = {flaky_stage("a", "a.txt", &fail), flaky_stage("a", "b.txt", &fail)};
  EXPECT_THROW(run_study_stages(s, out.path(), {}, stages), std::logic_error);
}

// The real figures from real trial files (two trials of the bundled dog3): needs gnuplot.
TEST(StudyStages, FiguresRebuildOnlyWhenTheirTrialsChange) {
  // gnuplot is part of the install (scripts/setup.sh installs gnuplot-nox): never skipped.
  ASSERT_TRUE(gnuplot_available()) << "gnuplot not found: scripts/setup.sh --deps-only installs it";
  const TempDir out = TempDir::for_current_test();
  const DogConfig dog = load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
  StudySummary s;
  s.study = "figures";
  s.dogs.push_back(dog_info(dog));
  for (const char* t : {"trial_01", "trial_02"}) {
    const TrialRun r =
        process_trial(fixture::source_dir() / "sample_trials/dog3" / t, dog, out / "dog3");
    ASSERT_TRUE(r.summary.ok()) << r.summary.status;
    s.trials.push_back(r.summary);
    s.trial_files.push_back(r.h5_file);
  }
  s.fig3_trials = {"dog3/trial_01"};

  const StudyStagesResult first = run_study_stages(s, out.path());
  EXPECT_EQ(first.rebuilt, (Names{"trials", "table1", "fig4_fits", "fig4", "fig3", "uncertainty",
                                  "tornado", "report"}));
  EXPECT_TRUE(first.failed.empty());
  for (const char* f : {"fig4.gp", "fig4.png", "fig4.svg", "fig3_dog3_trial_01.gp",
                        "fig3_dog3_trial_01.png", "fig3_dog3_trial_01.svg"}) {
    EXPECT_TRUE(fs::exists(out / "summary" / f)) << f;
  }
  EXPECT_EQ(records(out.path())["stages"]["fig3"]["outputs"],
            nlohmann::json::array(
                {"fig3_dog3_trial_01.gp", "fig3_dog3_trial_01.png", "fig3_dog3_trial_01.svg"}));
  const auto before = mtimes(out / "summary");
  EXPECT_TRUE(run_study_stages(s, out.path()).rebuilt.empty());
  EXPECT_EQ(mtimes(out / "summary"), before);

  // trial_02 is not an example trial: Fig. 3 stays.
  s.trials[1].set_number("ER", *s.trials[1].number("ER") + 0.01);
  EXPECT_EQ(run_study_stages(s, out.path()).rebuilt,
            (Names{"trials", "table1", "fig4_fits", "fig4", "report"}));
  EXPECT_EQ(fs::last_write_time(out / "summary/fig3_dog3_trial_01.png"),
            before.at("fig3_dog3_trial_01.png"));
  s.trials[0].set_number("ER", *s.trials[0].number("ER") + 0.01);
  EXPECT_EQ(run_study_stages(s, out.path()).rebuilt,
            (Names{"trials", "table1", "fig4_fits", "fig4", "fig3", "report"}));

  fs::remove(out / "summary/fig3_dog3_trial_01.svg");
  EXPECT_EQ(run_study_stages(s, out.path()).rebuilt, (Names{"fig3"}));
  fs::remove(out / "summary/fig4.png");
  EXPECT_EQ(run_study_stages(s, out.path()).rebuilt, (Names{"fig4"}));
}

// The command line: `run` twice, then `summarize`, share the records; without gnuplot the
// figure stages fail and are drawn by the next run that has it.
TEST(StudyStages, RunAndSummarizeShareTheRecords) {
  const TempDir root = TempDir::for_current_test();
  const fs::path src = fixture::source_dir() / "sample_trials/dog3";
  for (const char* t : {"trial_01", "trial_02", "trial_03"}) {
    fs::create_directories(root / "trials");
    fs::copy(src / t, root / "trials" / t, fs::copy_options::recursive);
  }
  fixture::write_text(root / "dogA.yaml",
                      "id: dogA\nbreed: Collie\nsex: male\nmass_kg: 21.7\nhindlimb_m: 0.46\n"
                      "back_m: 0.52\nforelimb_m: 0.47\ntrials: trials/*\n");
  fixture::write_text(root / "study.yaml",
                      "study: tiny\ndogs: [dogA.yaml]\nfig3_trials: [dogA/trial_02]\n");
  const fs::path out = root / "out";
  // quadwalk started without a shell; `args` split at spaces (the paths here have none).
  auto run = [&](const std::string& args, std::vector<std::string> argv = {}) {
    argv.push_back(QUADWALK_BINARY);
    std::istringstream in(args);
    for (std::string a; in >> a;) argv.push_back(a);
    const ProcessResult r = run_process(argv);
    EXPECT_EQ(r.exit_status, 0) << r.out << r.err;
    return r.out + r.err;
  };
  const std::string study_run =
      "run " + (root / "study.yaml").string() + " -o " + out.string() + " -j 1 -v";

  std::string log = run(study_run, {"env", "PATH=/nonexistent"});
  EXPECT_NE(
      log.find("quadwalk: summaries: rebuilt trials,table1,fig4_fits,fig4,fig3,uncertainty,"
               "tornado,report; up to date -; failed fig4,fig3 (built again by the next run)"),
      std::string::npos)
      << log;
  // gnuplot is part of the install (scripts/setup.sh installs gnuplot-nox): never skipped.
  ASSERT_TRUE(gnuplot_available()) << "gnuplot not found: scripts/setup.sh --deps-only installs it";
  log = run(study_run);
  // The report too: it now shows the figures where it had placeholders.
  EXPECT_NE(log.find("quadwalk: summaries: rebuilt fig4,fig3,report; up to date trials,table1,"
                     "fig4_fits,uncertainty,tornado\n"),
            std::string::npos)
      << log;
  const auto before = mtimes(out / "summary");
  log = run(study_run);
  EXPECT_NE(log.find("quadwalk: summaries: rebuilt -; up to date trials,table1,fig4_fits,fig4,"
                     "fig3,uncertainty,tornado,report\n"),
            std::string::npos)
      << log;
  // The same study from the trial files: nothing to rebuild.
  run("summarize " + out.string() + " --study tiny --fig3 dogA/trial_02");
  EXPECT_EQ(mtimes(out / "summary"), before);
  // --force rebuilds the summaries too.
  log = run(study_run + " --force");
  EXPECT_NE(log.find("quadwalk: summaries: rebuilt trials,table1,fig4_fits,fig4,fig3,uncertainty,"
                     "tornado,report; up to date -\n"),
            std::string::npos)
      << log;
}

// With the uncertainty stage on (three real trials of dog3, a few draws): fig4_bands.csv and
// the tornado chart of dog3 are declared, drawn and linked from the report; with draws but no
// processing variations, the bands stay and the tornado chart goes, with its files and link.
TEST(StudyStages, BandsAndTornadoFollowTheTrialsUncertaintyGroups) {
  ASSERT_TRUE(gnuplot_available()) << "gnuplot not found: scripts/setup.sh --deps-only installs it";
  const TempDir out = TempDir::for_current_test();
  DogConfig dog = load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
  auto& u = dog.params.get<UncertaintyParams>("uncertainty");
  u.requested = true;
  u.draws = 4;
  auto study = [&](bool processing) {
    u.processing = processing;
    StudySummary s;
    s.study = "bands";
    s.dogs.push_back(dog_info(dog));
    for (const char* t : {"trial_01", "trial_02", "trial_03"}) {
      const TrialRun r =
          process_trial(fixture::source_dir() / "sample_trials/dog3" / t, dog, out / "dog3");
      EXPECT_TRUE(r.summary.ok()) << r.summary.status;
      s.trials.push_back(r.summary);
      s.trial_files.push_back(r.h5_file);
    }
    return s;
  };
  const Names tornado_files = {"tornado.csv", "tornado_dog3.gp", "tornado_dog3.png",
                               "tornado_dog3.svg"};
  const StudySummary with = study(true);
  const StudyRun run = StudyRun::read(with);
  EXPECT_EQ(stage_named(study_stages(), "fig4_fits").outputs(run),
            (Names{"fig4_fits.csv", "fig4_data.csv", "fig4_caption.txt", "fig4_bands.csv"}));
  EXPECT_EQ(stage_named(study_stages(), "tornado").outputs(run), tornado_files);
  const StudyStagesResult first = run_study_stages(with, out.path());
  EXPECT_TRUE(first.errors.empty()) << first.errors.front();
  for (const auto& f : tornado_files) {
    EXPECT_GT(fs::file_size(out / "summary" / f), 0u) << f;
  }
  EXPECT_NE(fixture::read_text(out / "summary/fig4.gp").find("with filledcurves"),
            std::string::npos);
  EXPECT_EQ(fixture::read_text(out / "summary/fig4_bands.csv").rfind("dog,quantity,froude,", 0),
            0u);
  const std::string csv = fixture::read_text(out / "summary/tornado.csv");
  EXPECT_NE(csv.find("\ndog3,ER,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ndog3,CR,"), std::string::npos) << csv;
  EXPECT_NE(fixture::read_text(out / "summary/report.html").find("<img src=\"tornado_dog3.svg\""),
            std::string::npos);
  EXPECT_TRUE(run_study_stages(with, out.path()).rebuilt.empty());

  const StudySummary without = study(false);  // only /uncertainty recomputed, no variations
  EXPECT_TRUE(stage_named(study_stages(), "tornado").outputs(StudyRun::read(without)).empty());
  const StudyStagesResult second = run_study_stages(without, out.path());
  EXPECT_EQ(second.rebuilt,
            (Names{"table1", "fig4_fits", "fig4", "uncertainty", "tornado", "report"}));
  for (const auto& f : tornado_files) EXPECT_FALSE(fs::exists(out / "summary" / f)) << f;
  EXPECT_TRUE(fs::exists(out / "summary/fig4_bands.csv"));
  EXPECT_EQ(fixture::read_text(out / "summary/report.html").find("tornado"), std::string::npos);
}
