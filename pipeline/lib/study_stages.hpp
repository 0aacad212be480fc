#pragma once
// Study-level stages: the files under OUT/summary/ (trials.csv, Table 1, Fig. 4, Fig. 3, the
// report), each declared once in study_stages() with its name, version, what it reads, the
// files it writes and its build function. run_study_stages() hashes each stage's inputs and
// rebuilds a stage only when that hash differs from the one recorded at its last build in
// OUT/summary/provenance.json, or one of its files is missing (docs/batch.md).
//
// A stage's input hash is the SHA-256 of (study_stage_input_text): its name and version, the
// quadwalk version and build commit (stages/common/version.hpp), the canonical text of each
// input it declares, and the input hashes of the study stages it declares in `after`.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/lib/summaries.hpp"
#include "pipeline/lib/uncertainty_summary.hpp"

namespace quadwalk {

// What a study stage may read; the runner hashes exactly what a stage declares.
enum class StudyInput {
  trial_rows,        // every trial's trials.csv row (summary_csv_header() and the rows, in order)
  dogs,              // the study's dogs (morphology, exclude_from_fig4), in the study's order
  study_name,        // the study file's `study`
  fig3_trials,       // the study file's `fig3_trials` (or summarize's --fig3)
  fig3_trial_files,  // for each trial fig3_trials names: its row and its file's run_hash
  figures,           // whether figures are drawn (run's --no-figures)
  figures_drawn,     // which figures' .svg files exist under OUT/summary/ (the report links them)
  uncertainty,       // per trial: dog/trial, whether it passed, its /uncertainty group's input_hash
};
const char* study_input_name(StudyInput in);

// One run of the study stages over a study: the summary, and what the stages use of the trial
// files, each read at most once per run. The /uncertainty groups' stamps (input_hash, whether
// they hold processing variations: two attributes per file) are read by read(), as every run's
// up-to-date check hashes them; the groups' draws only when a build first asks for them,
// so an up-to-date re-run never reads them. The Fig. 4 texts (bootstraps over those draws) are
// computed once, for the first build that needs them. run_study_stages owns one per run, so
// nothing computed for one run is seen by the next.
class StudyRun {
 public:
  // Reads each trial file's stamp.
  static StudyRun read(const StudySummary& study_summary);
  // stamps[i]: trial i's (no I/O).
  StudyRun(const StudySummary& study_summary, std::vector<UncertaintyStamp> stamps)
      : summary(study_summary), stamps_(std::move(stamps)) {}
  const StudySummary& summary;

  // Trial i's stamp (empty past the end of trial_files).
  const UncertaintyStamp& uncertainty_stamp(std::size_t i) const;
  // Whether a trial that passed has an /uncertainty group.
  bool any_uncertainty() const;
  // The dogs with processing variations in a passed trial's group (tornado_dogs).
  std::vector<std::string> tornado_dogs() const;
  // The passed trials' groups (nullptr: none), read from the files on the first call.
  const TrialUncertainties& uncertainties();
  const Fig4Texts& fig4_texts();
  // trials.csv's text, made once: the trials stage writes it and the stages that read the trial
  // rows hash it.
  const std::string& trials_csv() const;

 private:
  std::vector<UncertaintyStamp> stamps_;
  std::vector<std::optional<uncertainty::UncertaintyOutput>> groups_;
  std::optional<TrialUncertainties> uncertainties_;
  std::optional<Fig4Texts> fig4_texts_;
  mutable std::optional<std::string> trials_csv_;
};

// What a build function gets: the study, the summary folder, and where it records what it did.
class StudyBuild {
 public:
  StudyBuild(StudyRun& study_run, std::filesystem::path summary_dir, bool draw_figures)
      : run(study_run),
        study(study_run.summary),
        dir(std::move(summary_dir)),
        figures(draw_figures) {}
  StudyRun& run;  // the trials' uncertainty groups and the Fig. 4 texts, shared by the builds
  const StudySummary& study;
  const std::filesystem::path dir;  // OUT/summary
  const bool figures;               // figures drawn in this run (StudyInput::figures)

  // Writes dir/name whole, through a temporary file renamed into place.
  void put(const std::string& name, const std::string& text);
  // A file made some other way (gnuplot): recorded as written.
  void made(const std::filesystem::path& file);
  void note(const std::string& text);

  const std::vector<std::filesystem::path>& written() const { return written_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  std::vector<std::filesystem::path> written_;
  std::vector<std::string> notes_;
};

// Declared with designated initializers (study_stages.cpp); every field has a default.
struct StudyStage {
  std::string name = {};
  int version = 1;                      // bump when the stage's output changes for the same inputs
  std::vector<StudyInput> reads = {};   // hashed into its input hash
  std::vector<std::string> after = {};  // earlier study stages whose results it uses (their hashes)
  bool figure = false;                  // drawn through gnuplot: skipped when figures are off
  // The files it writes (names under OUT/summary/), which may depend on the study. Asked on
  // every run, up to date or not: it may use the run's stamps, never its groups' draws.
  std::function<std::vector<std::string>(const StudyRun&)> outputs = {};
  // Writes every file of outputs() through StudyBuild::put/made; a file not written (gnuplot
  // missing or failing) or an exception makes the build a failure: no hash is recorded, so the
  // stage is built again by the next run, and the files of an earlier build it did not replace
  // are removed (they no longer match the inputs).
  std::function<void(StudyBuild&)> build = {};
};

// The registry, in build order (a stage comes after every stage in its `after`).
const std::vector<StudyStage>& study_stages();

struct StudyStageOptions {
  bool figures = true;  // false: the figure stages are skipped (their records are kept)
  bool force = false;   // rebuild every stage whatever its record says
};

struct StudyStagesResult {
  std::vector<std::string> rebuilt;     // stages built in this run (registry order)
  std::vector<std::string> failed;      // built but failed (a subset of rebuilt): no hash
  std::vector<std::string> up_to_date;  // hash and files as recorded: not built
  std::vector<std::string> skipped;     // figure stages with figures off
  std::vector<std::filesystem::path> written;
  std::vector<std::string> notes;   // the builds' notes ("gnuplot not found: ...")
  std::vector<std::string> errors;  // "<stage>: <why>" for each failed stage but those a note
                                    // explains: the command's exit status is then 1
};

// Builds the stale stages of `stages` under out_dir/summary/ and records their hashes in
// out_dir/summary/provenance.json (written whole, then renamed; untouched when nothing changed).
// out_dir/summary is refused (OutputError) when it is a link leading outside out_dir; the
// temporaries dead runs left in it are removed first. Throws Interrupted between stages (and
// from a figure being drawn) after SIGINT or SIGTERM. Throws std::logic_error for a malformed
// registry (a duplicate name, `after` naming no earlier stage).
StudyStagesResult run_study_stages(const StudySummary& s, const std::filesystem::path& out_dir,
                                   const StudyStageOptions& options = {},
                                   const std::vector<StudyStage>& stages = study_stages());

// One line for -v: "summaries: rebuilt a,b; up to date c[; skipped d][; failed e (...)]".
std::string study_stages_line(const StudyStagesResult& r);

// The text a stage's input hash is taken over; `after_hashes` are the input hashes of the
// stages in stage.after, in that order; `summary_dir` is OUT/summary (for figures_drawn).
std::string study_stage_input_text(const StudyStage& stage, const StudyRun& run,
                                   const StudyStageOptions& options,
                                   const std::vector<std::string>& after_hashes,
                                   const std::filesystem::path& summary_dir);

// The provenance record's file name under OUT/summary/.
inline constexpr const char* kStudyProvenanceFile = "provenance.json";

}  // namespace quadwalk
