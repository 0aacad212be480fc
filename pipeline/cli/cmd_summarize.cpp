// `quadwalk summarize OUT [--fig3 dog/trial ...] [--study NAME] [--force] [-v]`: the summaries
// from whatever trial files exist in OUT (after sharded runs, for example), through the same
// study stages as `quadwalk run` (only the stale ones are rebuilt).

#include <iostream>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/study_stages.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::cli {

void add_summarize_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string out_dir;
    std::vector<std::string> fig3;
    std::string study = "study";
    bool force = false;
    bool verbose = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "summarize", "Build OUT/summary/ (tables, figures, report) from the trial files in OUT");
  sub->add_option("OUT", opt->out_dir, "output folder of one or more runs")->required();
  sub->add_option("--fig3", opt->fig3, "dog/trial names to draw as Fig. 3");
  sub->add_option("--study", opt->study, "study name for the report")->capture_default_str();
  sub->add_flag("--force", opt->force, "rebuild every summary, even up-to-date ones");
  sub->add_flag("-v,--verbose", opt->verbose, "print the summaries rebuilt and up to date");
  sub->callback([opt, &exit_code] {
    if (!std::filesystem::is_directory(opt->out_dir)) {
      throw ConfigError("", "OUT", "'" + opt->out_dir + "' is not a folder");
    }
    StudySummary s = collect_trial_files(opt->out_dir);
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
    exit_code = built.errors.empty() ? 0 : 1;
  });
}

}  // namespace quadwalk::cli
