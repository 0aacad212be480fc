// `quadwalk model --hind-m L --fore-m L --back-m B --mass-kg M [--p 0.6] --speed-mps V
//  --period-s T --phase-pct PHI [--strategy immediate|after_fore|after_hind] [--steps 125]
//  [--integrator increments|cvode] [--phase-input geometric|timing] [--json] [-o FILE.h5]`:
// one run of the stiff-limbed 4-bar model (docs/stages/model.md).

#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/output_file.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/model/model.hpp"
#include "stages/model/model_stage.hpp"

namespace quadwalk::cli {

namespace {

constexpr double kDeg = 180.0 / pi;

void require_positive(double v, const char* flag) {
  if (!(v > 0.0 && std::isfinite(v))) {
    throw ConfigError("", flag, fmt::format("must be a positive number (got {})", v));
  }
}

const char* foot_name(model::Foot f) {
  return f == model::Foot::hind ? "hind" : "fore";
}

nlohmann::json to_json(const model::ModelOutput& o) {
  nlohmann::json j;
  j["Ep_amp_mod_J"] = o.Ep_amp_mod_J;
  j["Ek_amp_J"] = o.Ek_amp_J;
  j["Erot_amp_J"] = o.Erot_amp_J;
  j["E_total_J"] = o.E_total_J;
  j["theta_hind_deg"] = o.theta_hind_rad * kDeg;
  j["theta_fore_deg"] = o.theta_fore_rad * kDeg;
  j["theta_fore_star_deg"] = o.theta_fore_star_rad * kDeg;
  j["phase_geom_pct"] = o.phase_geom_pct;
  j["phase_time_pct"] = o.phase_time_pct;
  j["gamma_hind_deg"] = o.gamma_hind_rad * kDeg;
  j["gamma_fore_deg"] = o.gamma_fore_rad * kDeg;
  j["strategy"] = model::to_string(o.strategy);
  j["integrator"] = model::to_string(o.integrator);
  j["dE_hind_J"] = o.dE_hind_J;
  j["dE_fore_J"] = o.dE_fore_J;
  j["dE_step_J"] = o.dE_step_J;
  j["v_hind_mps"] = o.v_hind_mps;
  j["v_fore_mps"] = o.v_fore_mps;
  j["V_mps"] = o.V_mps;
  j["V_model_mps"] = o.V_model_mps;
  j["T_s"] = o.T_s;
  j["froude"] = o.V_mps * o.V_mps / (g_mps2 * o.morph.hindlimb_m);
  j["I_kgm2"] = o.I_kgm2;
  j["step_m"] = o.geometry.step_m;
  j["foot_gap_m"] = o.geometry.foot_gap_m;
  j["az_min_mps2"] = o.az_min_mps2;
  j["energy_solver"] = o.energy_kinsol ? "kinsol" : "brent";
  nlohmann::json cs = nlohmann::json::array();
  for (const auto& c : o.contacts) {
    cs.push_back({{"t_s", c.t_s},
                  {"foot", foot_name(c.foot)},
                  {"gamma_deg", c.gamma_rad * kDeg},
                  {"v_before_mps", c.v_before_mps},
                  {"v_after_mps", c.v_after_mps},
                  {"dE_coll_J", c.dE_coll_J},
                  {"E_before_J", c.E_before_J},
                  {"E_after_J", c.E_after_J}});
  }
  j["contacts"] = cs;
  return j;
}

// The series and scalars under /model (units on every dataset).
void write_h5(const std::string& path, const model::ModelOutput& o) {
  h5::configure_library();
  try {
    H5::H5File file = h5::create_in_memory(path);
    std::string image;
    {
      H5::Group root = file.openGroup("/");
      H5::Group g = h5::create_group(root, "model");
      // The same layout as a trial file's /model (the compression ratios stay NaN).
      model_stage().write(g, std::any(matched_model(o, o.series)));
    }
    image = h5::file_image(file);
    file.close();
    write_file_atomically(path, image);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.getDetailMsg());
  }
}

}  // namespace

void add_model_command(CLI::App& app, int& exit_code) {
  struct Options {
    model::ModelInput in;
    std::string strategy = "immediate";
    std::string integrator = "increments";
    std::string phase_input = "geometric";
    int steps = 125;
    bool json = false;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  opt->in.morph.p = 0.6;
  CLI::App* sub = app.add_subcommand("model", "One run of the stiff-limbed 4-bar linkage model");
  auto& mo = opt->in.morph;
  sub->add_option("--hind-m", mo.hindlimb_m, "hindlimb length L_hind (m)")->required();
  sub->add_option("--fore-m", mo.forelimb_m, "forelimb length L_fore (m)")->required();
  sub->add_option("--back-m", mo.back_m, "back length hip to shoulder B (m)")->required();
  sub->add_option("--mass-kg", mo.mass_kg, "body mass (kg)")->required();
  sub->add_option("--p", mo.p, "COM fraction from hip towards shoulder")->capture_default_str();
  sub->add_option("--speed-mps", opt->in.V_mps, "mean horizontal speed V (m/s)")->required();
  sub->add_option("--period-s", opt->in.T_s, "stride period T (s)")->required();
  sub->add_option("--phase-pct", opt->in.phase_pct, "limb phase (%)")->required();
  sub->add_option("--strategy", opt->strategy, "immediate | after_fore | after_hind")
      ->capture_default_str();
  sub->add_option("--steps", opt->steps, "increments per theta_hind")->capture_default_str();
  sub->add_option("--integrator", opt->integrator, "increments | cvode")->capture_default_str();
  sub->add_option("--phase-input", opt->phase_input,
                  "geometric (Eq. 3, the paper) | timing (Eq. 1, solved)")
      ->capture_default_str();
  sub->add_flag("--json", opt->json, "print one JSON object");
  sub->add_option("-o,--out", opt->out, "write the series to this HDF5 file (/model)");
  sub->callback([opt, &exit_code] {
    const auto& in = opt->in;
    require_positive(in.morph.hindlimb_m, "--hind-m");
    require_positive(in.morph.forelimb_m, "--fore-m");
    require_positive(in.morph.back_m, "--back-m");
    require_positive(in.morph.mass_kg, "--mass-kg");
    if (!(in.morph.p > 0.0 && in.morph.p < 1.0)) {
      throw ConfigError("", "--p", "must be in (0, 1)");
    }
    require_positive(in.V_mps, "--speed-mps");
    require_positive(in.T_s, "--period-s");
    if (!std::isfinite(in.phase_pct)) throw ConfigError("", "--phase-pct", "must be finite");
    if (!(in.V_mps * in.T_s < 4.0 * in.morph.hindlimb_m)) {
      throw ConfigError("", "--speed-mps",
                        "V T must be below 4 L_hind for a hind-leg sweep to exist (Eq. 2)");
    }
    model::ModelParams p;
    try {
      p.strategy = model::parse_strategy(opt->strategy);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("", "--strategy", e.what());
    }
    try {
      p.integrator = model::parse_integrator(opt->integrator);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("", "--integrator", e.what());
    }
    try {
      p.phase_input = model::parse_phase_input(opt->phase_input);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("", "--phase-input", e.what());
    }
    p.increments_per_theta = opt->steps;
    if (opt->steps < 4) throw ConfigError("", "--steps", "must be at least 4");

    const model::ModelOutput o = model::run_model(in, p);
    if (!opt->out.empty()) write_h5(opt->out, o);
    const nlohmann::json j = to_json(o);
    if (opt->json) {
      std::cout << j.dump() << "\n";
    } else {
      for (const auto& [k, v] : j.items()) {
        if (k != "contacts") std::cout << k << " " << v.dump() << "\n";
      }
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
