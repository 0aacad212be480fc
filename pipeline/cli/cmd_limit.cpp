// `quadwalk limit --hind-m L --fore-m L --back-m B --mass-kg M [--p 0.6] --theta-hind-deg TH
//  --phase-pct PHI [--steps 125] [--integrator increments|cvode] [--json]`:
// the Froude number at which the model's vertical acceleration between contacts first falls
// below -g (theta_hind and phase held, speed raised, T from Eq. 2).

#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/model_commands.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/limit.hpp"

namespace quadwalk::cli {

void add_limit_command(CLI::App& app, int& exit_code) {
  struct Options {
    LimitRequest r;  // pipeline/lib/model_commands.hpp: checked and run there
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "limit", "Froude number at which the stiff-limbed model can no longer keep contact");
  auto& mo = opt->r.morph;
  sub->add_option("--hind-m", mo.hindlimb_m, "hindlimb length L_hind (m)")->required();
  sub->add_option("--fore-m", mo.forelimb_m, "forelimb length L_fore (m)")->required();
  sub->add_option("--back-m", mo.back_m, "back length hip to shoulder B (m)")->required();
  sub->add_option("--mass-kg", mo.mass_kg, "body mass (kg)")->required();
  sub->add_option("--p", mo.p, "COM fraction from hip towards shoulder")->capture_default_str();
  sub->add_option("--theta-hind-deg", opt->r.theta_hind_deg, "hind-leg sweep theta_hind (deg)")
      ->required();
  sub->add_option("--phase-pct", opt->r.phase_pct, "limb phase (%)")->required();
  sub->add_option("--steps", opt->r.steps, "increments per theta_hind")->capture_default_str();
  sub->add_option("--integrator", opt->r.integrator, "increments | cvode")->capture_default_str();
  sub->add_flag("--json", opt->json, "print one JSON object");
  sub->callback([opt, &exit_code] {
    const model::WalkingLimit w = run_limit_request(opt->r, cli_flag);
    if (opt->json) {
      const nlohmann::json j = limit_json(w);
      std::cout << j.dump() << "\n";
    } else {
      std::cout << fmt::format("froude_limit {:.6g}\nV_mps {:.6g}\nT_s {:.6g}\n", w.froude_limit,
                               w.V_mps, w.T_s);
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
