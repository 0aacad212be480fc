#pragma once
// The model commands' cores, `quadwalk model`, `limit` and `sweep` without their printing and
// files: the checks of the options, the run and the JSON keys, shared by the CLI
// (pipeline/cli/cmd_model.cpp, cmd_limit.cpp, cmd_sweep.cpp) and the Python module, so both
// refuse the same values with the same messages and report the same keys.
//
// Options are named by their keys (hind_m, speed_mps, theta_hind_deg); a ConfigError names the
// option as the caller shows it: `--hind-m` on the command line (cli_flag), `hind_m` in Python.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/lib/fig5.hpp"
#include "stages/model/limit.hpp"
#include "stages/model/model.hpp"
#include "stages/model/sweep.hpp"

namespace quadwalk {

using OptionName = std::function<std::string(const std::string& key)>;
// "--" and the key with '-' for '_': the CLI's flag for an option key.
std::string cli_flag(const std::string& key);

struct ModelRequest {
  model::ModelInput in;  // morph.p defaults to 0.6 here, as on the command line
  std::string strategy = "immediate";
  std::string integrator = "increments";
  std::string phase_input = "geometric";
  int steps = 125;
  ModelRequest() { in.morph.p = 0.6; }
};
// Checks the options (ConfigError naming the option) and runs the model.
model::ModelOutput run_model_request(const ModelRequest& r, const OptionName& name);
// The keys of `quadwalk model --json`.
nlohmann::json model_json(const model::ModelOutput& o);

struct LimitRequest {
  model::Morphology morph;
  double theta_hind_deg = 0;
  double phase_pct = 0;
  int steps = 125;
  std::string integrator = "increments";
  LimitRequest() { morph.p = 0.6; }
};
model::WalkingLimit run_limit_request(const LimitRequest& r, const OptionName& name);
// The keys of `quadwalk limit --json`.
nlohmann::json limit_json(const model::WalkingLimit& w);

struct SweepRequest {
  std::string panel = "all";  // A, B, C, D or all
  double theta_hind_deg = model::kSweepDefaultThetaHindDeg;
  double froude = model::kSweepDefaultFroude;
  double step_pct = 1.0;
  int steps = 125;
};
struct SweepResult {
  std::vector<Fig5Panel> panels;
  std::string csv;  // sweep.csv: panel,phase_pct,strategy,dE_hind_J,dE_fore_J,dE_step_J
  std::size_t rows = 0;
  nlohmann::json settings;  // sweep_settings.json
};
SweepResult run_sweep_request(const SweepRequest& r, const OptionName& name);

}  // namespace quadwalk
