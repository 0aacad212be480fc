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
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/limit.hpp"

namespace quadwalk::cli {

namespace {

void require_positive_flag(double v, const char* flag) {
  if (!(v > 0.0 && std::isfinite(v))) {
    throw ConfigError("", flag, fmt::format("must be a positive number (got {})", v));
  }
}

}  // namespace

void add_limit_command(CLI::App& app, int& exit_code) {
  struct Options {
    model::Morphology morph;
    double theta_hind_deg = 0;
    double phase_pct = 0;
    int steps = 125;
    std::string integrator = "increments";
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  opt->morph.p = 0.6;
  CLI::App* sub = app.add_subcommand(
      "limit", "Froude number at which the stiff-limbed model can no longer keep contact");
  auto& mo = opt->morph;
  sub->add_option("--hind-m", mo.hindlimb_m, "hindlimb length L_hind (m)")->required();
  sub->add_option("--fore-m", mo.forelimb_m, "forelimb length L_fore (m)")->required();
  sub->add_option("--back-m", mo.back_m, "back length hip to shoulder B (m)")->required();
  sub->add_option("--mass-kg", mo.mass_kg, "body mass (kg)")->required();
  sub->add_option("--p", mo.p, "COM fraction from hip towards shoulder")->capture_default_str();
  sub->add_option("--theta-hind-deg", opt->theta_hind_deg, "hind-leg sweep theta_hind (deg)")
      ->required();
  sub->add_option("--phase-pct", opt->phase_pct, "limb phase (%)")->required();
  sub->add_option("--steps", opt->steps, "increments per theta_hind")->capture_default_str();
  sub->add_option("--integrator", opt->integrator, "increments | cvode")->capture_default_str();
  sub->add_flag("--json", opt->json, "print one JSON object");
  sub->callback([opt, &exit_code] {
    const auto& m = opt->morph;
    require_positive_flag(m.hindlimb_m, "--hind-m");
    require_positive_flag(m.forelimb_m, "--fore-m");
    require_positive_flag(m.back_m, "--back-m");
    require_positive_flag(m.mass_kg, "--mass-kg");
    if (!(m.p > 0.0 && m.p < 1.0)) throw ConfigError("", "--p", "must be in (0, 1)");
    if (!(opt->theta_hind_deg > 0.0 && opt->theta_hind_deg < 90.0)) {
      throw ConfigError("", "--theta-hind-deg", "must be in (0, 90)");
    }
    if (!std::isfinite(opt->phase_pct)) throw ConfigError("", "--phase-pct", "must be finite");
    if (opt->steps < 4) throw ConfigError("", "--steps", "must be at least 4");
    model::ModelParams p;
    p.increments_per_theta = opt->steps;
    try {
      p.integrator = model::parse_integrator(opt->integrator);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("", "--integrator", e.what());
    }
    const model::WalkingLimit w =
        model::walking_limit(m, opt->theta_hind_deg * pi / 180.0, opt->phase_pct, p);
    if (opt->json) {
      nlohmann::json j;
      j["froude_limit"] = w.froude_limit;
      j["V_mps"] = w.V_mps;
      j["T_s"] = w.T_s;
      j["E_total_J"] = w.E_total_J;
      j["theta_hind_at_deg"] = w.theta_hind_at_rad * 180.0 / pi;
      j["at_contact"] = w.at_contact;
      std::cout << j.dump() << "\n";
    } else {
      std::cout << fmt::format("froude_limit {:.6g}\nV_mps {:.6g}\nT_s {:.6g}\n", w.froude_limit,
                               w.V_mps, w.T_s);
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
