// `quadwalk summarize OUT [--config STUDY.yaml] [--fig3 dog/trial ...] [--study NAME] [--force]
// [--wait] [-v]`: the summaries from whatever trial files exist in OUT (after sharded runs, for
// example), through the same study stages as `quadwalk run` (only the stale ones are rebuilt).
// With --config, also the study's trials that have no file in OUT (a shard that did not finish).

#include <iostream>
#include <optional>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/study_stages.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::cli {
namespace {

// The study's trials with no file in OUT, one line each (a log can be grepped and counted);
// the exit status: 1 when there is any.
int report_without_result(const std::vector<BatchJob>& missing, std::size_t n_study,
                          const std::string& config, const std::string& out_dir) {
  if (missing.empty()) return 0;
  std::cerr << "quadwalk: " << missing.size() << " of " << n_study << " trials of " << config
            << " have no result in " << out_dir
            << " (none in the summaries; running the study or its shards again computes only "
               "these):\n";
  for (const BatchJob& j : missing) {
    std::cerr << "quadwalk: no result: " << j.dog->id << "/" << trial_name(j.trial_dir) << "\n";
  }
  return 1;
}

}  // namespace

void add_summarize_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string out_dir;
    std::vector<std::string> fig3;
    std::string study = "study";
    bool force = false;
    bool verbose = false;
    std::string config;
    bool wait = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "summarize", "Build OUT/summary/ (tables, figures, report) from the trial files in OUT");
  sub->add_option("OUT", opt->out_dir, "output folder of one or more runs")->required();
  sub->add_option("--fig3", opt->fig3, "dog/trial names to draw as Fig. 3");
  sub->add_option("--study", opt->study, "study name for the report")->capture_default_str();
  sub->add_flag("--force", opt->force, "rebuild every summary, even up-to-date ones");
  sub->add_flag("-v,--verbose", opt->verbose, "print the summaries rebuilt and up to date");
  CLI::Option* config_opt = sub->add_option(
      "--config", opt->config,
      "the study file the trials came from: its name and fig3_trials (unless --study or --fig3 "
      "say otherwise), and its trials with no file in OUT are listed (exit status 1)");
  sub->add_flag("--wait", opt->wait,
                "when another run holds OUT's lock, wait for it (default: exit with status 3)");
  sub->callback([opt, &exit_code, sub, config_opt] {
    if (!std::filesystem::is_directory(opt->out_dir)) {
      throw ConfigError("", "OUT", "'" + opt->out_dir + "' is not a folder");
    }
    // The study first: a bad study file is reported before anything is written.
    std::optional<StudyConfig> study;
    std::vector<BatchJob> missing;
    std::size_t n_study = 0;
    if (!config_opt->empty()) {
      study = load_run_config(opt->config);
      const std::vector<BatchJob> jobs = study_jobs(*study);
      n_study = jobs.size();
      missing = jobs_without_result(jobs, opt->out_dir);
      if (sub->count("--study") == 0) opt->study = study->study;
      if (sub->count("--fig3") == 0) opt->fig3 = study->fig3_trials;
    }
    const RunLock lock =
        lock_out_dir(opt->out_dir, "quadwalk summarize " + opt->out_dir, opt->wait, false);
    StudySummary s = collect_trial_files(opt->out_dir);
    if (s.trials.empty() && !missing.empty()) {
      exit_code = report_without_result(missing, n_study, opt->config, opt->out_dir);
      return;  // nothing to summarise
    }
    if (s.trials.empty()) {
      throw ConfigError("", "OUT",
                        "no trial files (OUT/<dog>/<trial>.h5) in '" + opt->out_dir + "'");
    }
    s.study = opt->study;
    s.fig3_trials = opt->fig3;
    StudyStageOptions so;
    so.force = opt->force;
    const StudyStagesResult built = run_study_stages(s, opt->out_dir, so);
    for (const auto& n : built.notes) std::cerr << "quadwalk: " << n << "\n";
    for (const auto& e : built.errors) std::cerr << "quadwalk: error: summary " << e << "\n";
    if (opt->verbose) std::cerr << "quadwalk: " << study_stages_line(built) << "\n";
    int failed = 0;
    for (const auto& t : s.trials) failed += t.ok() ? 0 : 1;
    std::cerr << "quadwalk: " << s.trials.size() << " trials (" << failed
              << " failed) summarised in "
              << (std::filesystem::path(opt->out_dir) / "summary").string() << "\n";
    const int missing_code = report_without_result(missing, n_study, opt->config, opt->out_dir);
    exit_code = built.errors.empty() ? missing_code : 1;
  });
}

}  // namespace quadwalk::cli
