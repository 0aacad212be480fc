// `quadwalk sweep [--panel A|B|C|D|all] [--theta-hind-deg 24.8] [--froude F] [--step-pct 1]
//  [--steps 125] -o DIR`: collision losses per step against limb phase (-50% .. +50%) for the
// three powering strategies and the paper's Fig. 5 panels; writes DIR/sweep.csv
// (panel,phase_pct,strategy,dE_hind_J,dE_fore_J,dE_step_J) and DIR/sweep_settings.json.

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/fig5.hpp"
#include "pipeline/lib/model_commands.hpp"
#include "pipeline/lib/output_file.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/sweep.hpp"

namespace quadwalk::cli {

void add_sweep_command(CLI::App& app, int& exit_code) {
  struct Options {
    SweepRequest r;  // pipeline/lib/model_commands.hpp: checked and run there
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Collision losses against limb phase for the three powering strategies (Fig. 5)");
  sub->add_option("--panel", opt->r.panel, "A | B | C | D | all")->capture_default_str();
  sub->add_option("--theta-hind-deg", opt->r.theta_hind_deg, "hind-leg sweep theta_hind (deg)")
      ->capture_default_str();
  sub->add_option("--froude", opt->r.froude, "Froude number V^2 / (g L_hind) of the sweep")
      ->capture_default_str();
  sub->add_option("--step-pct", opt->r.step_pct, "phase step (%)")->capture_default_str();
  sub->add_option("--steps", opt->r.steps, "increments per theta_hind")->capture_default_str();
  sub->add_option("-o,--out", opt->out, "output folder")->required();
  sub->callback([opt, &exit_code] {
    const SweepResult sweep = run_sweep_request(opt->r, cli_flag);
    std::filesystem::create_directories(opt->out);
    const std::filesystem::path csv = std::filesystem::path(opt->out) / "sweep.csv";
    write_file_atomically(csv, sweep.csv);
    write_file_atomically(std::filesystem::path(opt->out) / "sweep_settings.json",
                          sweep.settings.dump(2) + "\n");
    std::cout << "wrote " << csv.string() << " (" << sweep.rows << " rows)\n";
    std::string note;
    for (const auto& made :
         plot_fig5(sweep.panels, std::filesystem::path(opt->out) / "fig5", note)) {
      std::cout << "wrote " << made.string() << "\n";
    }
    if (!note.empty()) std::cerr << "quadwalk: " << note << "\n";
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
