// `quadwalk trial DIR --dog DOG.yaml [-o OUT] [--json] [--no-header]`:
// one trial folder through every stage; prints its summary row.

#include <iostream>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/config.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::cli {

void add_trial_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string trial_dir;
    std::string dog_file;
    std::string out_dir = "out";
    bool json = false;
    bool no_header = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "trial", "Run one trial folder (grf.csv, markers.csv, trial.yaml) through every stage");
  sub->add_option("DIR", opt->trial_dir, "trial folder")->required();
  sub->add_option("--dog", opt->dog_file, "the dog's YAML file (morphology, marker roles)")
      ->required();
  sub->add_option("-o,--out", opt->out_dir, "output folder for <trial>.h5")->capture_default_str();
  sub->add_flag("--json", opt->json, "print the summary row as one JSON object");
  sub->add_flag("--no-header", opt->no_header, "print the CSV row without the header line");
  sub->callback([opt, &exit_code] {
    const DogConfig dog = load_dog_file(opt->dog_file);
    std::filesystem::path dir = opt->trial_dir;
    // `quadwalk trial .` names the trial by the folder it is, not by ".".
    const std::string given = trial_name(dir);
    if (given.empty() || given == "." || given == "..") {
      dir = std::filesystem::absolute(dir).lexically_normal();
    }
    const std::string why = unsafe_name_reason(trial_name(dir));
    if (!why.empty()) {
      throw ConfigError("", "DIR",
                        "'" + printable_name(trial_name(dir)) +
                            "' cannot be a trial name (it names the file OUT/<trial>.h5): " + why);
    }
    const TrialRun run = process_trial(dir, dog, opt->out_dir);
    for (const auto& line : run.log) std::cerr << "quadwalk: " << line << "\n";
    if (opt->json) {
      std::cout << summary_json(run.summary).dump() << "\n";
    } else {
      if (!opt->no_header) std::cout << summary_csv_header() << "\n";
      std::cout << summary_csv_row(run.summary) << "\n";
    }
    if (!run.summary.ok()) {
      std::cerr << "quadwalk: trial " << opt->trial_dir << " " << run.summary.status << "\n";
    }
    exit_code = run.summary.ok() ? 0 : 1;
  });
}

}  // namespace quadwalk::cli
