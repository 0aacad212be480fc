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
#include "pipeline/lib/output_file.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/sweep.hpp"

namespace quadwalk::cli {

void add_sweep_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string panel = "all";
    double theta_hind_deg = model::kSweepDefaultThetaHindDeg;
    double froude = model::kSweepDefaultFroude;
    double step_pct = 1.0;
    int steps = 125;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Collision losses against limb phase for the three powering strategies (Fig. 5)");
  sub->add_option("--panel", opt->panel, "A | B | C | D | all")->capture_default_str();
  sub->add_option("--theta-hind-deg", opt->theta_hind_deg, "hind-leg sweep theta_hind (deg)")
      ->capture_default_str();
  sub->add_option("--froude", opt->froude, "Froude number V^2 / (g L_hind) of the sweep")
      ->capture_default_str();
  sub->add_option("--step-pct", opt->step_pct, "phase step (%)")->capture_default_str();
  sub->add_option("--steps", opt->steps, "increments per theta_hind")->capture_default_str();
  sub->add_option("-o,--out", opt->out, "output folder")->required();
  sub->callback([opt, &exit_code] {
    std::vector<char> panels;
    if (opt->panel == "all") {
      panels = {'A', 'B', 'C', 'D'};
    } else if (opt->panel.size() == 1 && opt->panel[0] >= 'A' && opt->panel[0] <= 'D') {
      panels = {opt->panel[0]};
    } else {
      throw ConfigError("", "--panel", "must be A, B, C, D or all (got '" + opt->panel + "')");
    }
    if (!(opt->theta_hind_deg > 0.0 && opt->theta_hind_deg < 90.0)) {
      throw ConfigError("", "--theta-hind-deg", "must be in (0, 90)");
    }
    if (!(opt->froude > 0.0 && std::isfinite(opt->froude))) {
      throw ConfigError("", "--froude", "must be a positive number");
    }
    if (!(opt->step_pct > 0.0 && opt->step_pct <= 50.0)) {
      throw ConfigError("", "--step-pct", "must be in (0, 50]");
    }
    if (opt->steps < 4) throw ConfigError("", "--steps", "must be at least 4");
    model::ModelParams p;
    p.increments_per_theta = opt->steps;
    const double th = opt->theta_hind_deg * pi / 180.0;
    const auto phases = model::sweep_phases(opt->step_pct);

    std::filesystem::create_directories(opt->out);
    const std::filesystem::path csv = std::filesystem::path(opt->out) / "sweep.csv";
    std::string f = "panel,phase_pct,strategy,dE_hind_J,dE_fore_J,dE_step_J\n";
    std::size_t rows = 0;
    std::vector<Fig5Panel> figure;
    nlohmann::json settings;
    settings["theta_hind_deg"] = opt->theta_hind_deg;
    settings["froude"] = opt->froude;
    settings["step_pct"] = opt->step_pct;
    settings["increments_per_theta"] = opt->steps;
    for (char panel : panels) {
      const model::Morphology m = model::fig5_panel(panel);
      const auto pts = model::collision_sweep(m, th, opt->froude, phases, p);
      figure.push_back({panel, pts});
      for (const auto& r : pts) {
        f += fmt::format("{},{:.6g},{},{:.10g},{:.10g},{:.10g}\n", panel, r.phase_pct,
                         model::to_string(r.strategy), r.dE_hind_J, r.dE_fore_J, r.dE_step_J);
        ++rows;
      }
      const double V = std::sqrt(opt->froude * g_mps2 * m.hindlimb_m);
      settings["panels"][std::string(1, panel)] = {{"hindlimb_m", m.hindlimb_m},
                                                   {"forelimb_m", m.forelimb_m},
                                                   {"back_m", m.back_m},
                                                   {"mass_kg", m.mass_kg},
                                                   {"p", m.p},
                                                   {"V_mps", V},
                                                   {"T_s", 4.0 * m.hindlimb_m * std::sin(th) / V}};
    }
    write_file_atomically(csv, f);
    write_file_atomically(std::filesystem::path(opt->out) / "sweep_settings.json",
                          settings.dump(2) + "\n");
    std::cout << "wrote " << csv.string() << " (" << rows << " rows)\n";
    std::string note;
    for (const auto& made : plot_fig5(figure, std::filesystem::path(opt->out) / "fig5", note)) {
      std::cout << "wrote " << made.string() << "\n";
    }
    if (!note.empty()) std::cerr << "quadwalk: " << note << "\n";
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
