// `quadwalk summarize OUT [--study STUDY.yaml|NAME] [--fig3 DOG/TRIAL ...] [--force] [--wait]
// [-v]`: the summaries from the trial files in OUT (after sharded runs, for example), through the
// same study stages as `quadwalk run` (only the stale ones are rebuilt). The study comes from
// OUT/.quadwalk/study.json, which every `run` writes, or from --study STUDY.yaml; its name,
// dogs, trials and Fig. 3 list are then those of the run (pipeline/lib/study_record.hpp). The
// study's trials with no file in OUT (a shard that did not finish) are listed, exit status 1.

#include <algorithm>
#include <iostream>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/study_record.hpp"
#include "pipeline/lib/study_stages.hpp"
#include "stages/common/errors.hpp"

namespace fs = std::filesystem;

namespace quadwalk::cli {
namespace {

// The study's trials with no file in OUT, one line each (a log can be grepped and counted);
// the exit status: 1 when there is any.
int report_without_result(const std::vector<std::string>& missing, std::size_t n_study,
                          const std::string& study_file, const fs::path& out) {
  if (missing.empty()) return 0;
  std::cerr << "quadwalk: " << missing.size() << " of " << n_study << " trials of " << study_file
            << " have no result in " << out.string()
            << " (failed rows in the summaries; running the study or its shards again computes "
               "only these):\n";
  for (const std::string& m : missing) std::cerr << "quadwalk: no result: " << m << "\n";
  return 1;
}

}  // namespace

void add_summarize_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string out_dir;
    std::vector<std::string> fig3;
    std::string study;
    bool force = false;
    bool verbose = false;
    bool wait = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "summarize", "Build OUT/summary/ (tables, figures, report) from the trial files in OUT");
  sub->add_option("OUT", opt->out_dir, "output folder of one or more runs")->required();
  sub->add_option("--fig3", opt->fig3,
                  "dog/trial names to draw as Fig. 3 (default: the study's fig3_trials)");
  sub->add_option("--study", opt->study,
                  "the study file (STUDY.yaml; default: the one OUT's runs recorded), or only "
                  "the study's name for the report");
  sub->add_flag("--force", opt->force, "rebuild every summary, even up-to-date ones");
  sub->add_flag("-v,--verbose", opt->verbose, "print the summaries rebuilt and up to date");
  sub->add_flag("--wait", opt->wait,
                "when another run holds OUT's lock, wait for it (default: exit with status 3)");
  sub->callback([opt, &exit_code] {
    const fs::path out = opt->out_dir;
    if (!fs::is_directory(out)) {
      throw ConfigError("", "OUT", "'" + opt->out_dir + "' is not a folder");
    }
    // The study: a file given with --study, else the run's record in OUT, else none (every
    // trial file found, as before the record existed).
    std::optional<StudyRecord> record;
    std::string name_only;
    std::error_code ec;
    if (!opt->study.empty() && fs::is_regular_file(opt->study, ec)) {
      const StudyConfig study = load_run_config(opt->study);
      const std::vector<BatchJob> jobs = study_jobs(study);
      check_fig3_trials(study, jobs);
      record = make_study_record(study, jobs);
    } else {
      record = read_study_record(out);
      name_only = opt->study;
      const std::string ext = fs::path(name_only).extension().string();
      if (ext == ".yaml" || ext == ".yml") {
        throw ConfigError("", "--study", "study file '" + name_only + "' not found");
      }
    }
    const RunLock lock = lock_out_dir(out, "quadwalk summarize " + opt->out_dir, opt->wait, false);
    CollectedStudy collected = collect_study(out, record ? &*record : nullptr);
    for (const auto& w : collected.warnings) std::cerr << "quadwalk: warning: " << w << "\n";
    StudySummary& s = collected.summary;
    if (s.trials.empty()) {
      throw ConfigError("", "OUT",
                        "no trial files (OUT/<dog>/<trial>.h5) in '" + opt->out_dir + "'");
    }
    if (!name_only.empty()) s.study = name_only;
    if (s.study.empty()) s.study = "study";
    if (!opt->fig3.empty()) s.fig3_trials = opt->fig3;
    // Every Fig. 3 name must be a trial of the study, as fig3_trials in a study file.
    std::vector<std::string> names;
    for (const auto& t : s.trials) names.push_back(t.dog + "/" + t.trial);
    for (const auto& f : s.fig3_trials) {
      if (std::find(names.begin(), names.end(), f) != names.end()) continue;
      throw ConfigError(opt->fig3.empty() ? study_record_file(out).string() : "",
                        opt->fig3.empty() ? "fig3_trials" : "--fig3",
                        "'" + printable_name(f) + "' matches no trial in " + opt->out_dir +
                            "; did you mean '" + closest_key(f, names) + "'?");
    }
    StudyStageOptions so;
    so.force = opt->force;
    const StudyStagesResult built = run_study_stages(s, out, so);
    for (const auto& n : built.notes) std::cerr << "quadwalk: " << n << "\n";
    for (const auto& e : built.errors) std::cerr << "quadwalk: error: summary " << e << "\n";
    if (opt->verbose) std::cerr << "quadwalk: " << study_stages_line(built) << "\n";
    int failed = 0;
    for (const auto& t : s.trials) failed += t.ok() ? 0 : 1;
    std::cerr << "quadwalk: " << s.trials.size() << " trials (" << failed
              << " failed) summarised in " << (out / "summary").string() << "\n";
    const int missing_code = record
                                 ? report_without_result(collected.missing, record->trials.size(),
                                                         record->config_file, out)
                                 : 0;
    exit_code = built.errors.empty() ? missing_code : 1;
  });
}

}  // namespace quadwalk::cli
