#include "pipeline/lib/model_commands.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

constexpr double kDeg = 180.0 / pi;

void require_positive(double v, const std::string& key, const OptionName& name) {
  if (!(v > 0.0 && std::isfinite(v))) {
    throw ConfigError("", name(key), fmt::format("must be a positive number (got {})", v));
  }
}

void require_morphology(const model::Morphology& m, const OptionName& name) {
  require_positive(m.hindlimb_m, "hind_m", name);
  require_positive(m.forelimb_m, "fore_m", name);
  require_positive(m.back_m, "back_m", name);
  require_positive(m.mass_kg, "mass_kg", name);
  if (!(m.p > 0.0 && m.p < 1.0)) throw ConfigError("", name("p"), "must be in (0, 1)");
}

void require_steps(int steps, const OptionName& name) {
  if (steps < 4) throw ConfigError("", name("steps"), "must be at least 4");
}

void require_theta_hind(double deg, const OptionName& name) {
  if (!(deg > 0.0 && deg < 90.0))
    throw ConfigError("", name("theta_hind_deg"), "must be in (0, 90)");
}

// A word option parsed by `parse`, its message kept.
template <class Parse>
auto parse_option(const std::string& value, const std::string& key, const OptionName& name,
                  Parse parse) {
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("", name(key), e.what());
  }
}

const char* foot_name(model::Foot f) {
  return f == model::Foot::hind ? "hind" : "fore";
}

}  // namespace

std::string cli_flag(const std::string& key) {
  std::string flag = "--" + key;
  for (char& c : flag) {
    if (c == '_') c = '-';
  }
  return flag;
}

model::ModelOutput run_model_request(const ModelRequest& r, const OptionName& name) {
  const auto& in = r.in;
  require_morphology(in.morph, name);
  require_positive(in.V_mps, "speed_mps", name);
  require_positive(in.T_s, "period_s", name);
  if (!std::isfinite(in.phase_pct)) throw ConfigError("", name("phase_pct"), "must be finite");
  if (!(in.V_mps * in.T_s < 4.0 * in.morph.hindlimb_m)) {
    throw ConfigError("", name("speed_mps"),
                      "V T must be below 4 L_hind for a hind-leg sweep to exist (Eq. 2)");
  }
  model::ModelParams p;
  p.strategy = parse_option(r.strategy, "strategy", name, model::parse_strategy);
  p.integrator = parse_option(r.integrator, "integrator", name, model::parse_integrator);
  p.phase_input = parse_option(r.phase_input, "phase_input", name, model::parse_phase_input);
  require_steps(r.steps, name);
  p.increments_per_theta = r.steps;
  return model::run_model(in, p);
}

nlohmann::json model_json(const model::ModelOutput& o) {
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

model::WalkingLimit run_limit_request(const LimitRequest& r, const OptionName& name) {
  require_morphology(r.morph, name);
  require_theta_hind(r.theta_hind_deg, name);
  if (!std::isfinite(r.phase_pct)) throw ConfigError("", name("phase_pct"), "must be finite");
  require_steps(r.steps, name);
  model::ModelParams p;
  p.increments_per_theta = r.steps;
  p.integrator = parse_option(r.integrator, "integrator", name, model::parse_integrator);
  return model::walking_limit(r.morph, r.theta_hind_deg * pi / 180.0, r.phase_pct, p);
}

nlohmann::json limit_json(const model::WalkingLimit& w) {
  nlohmann::json j;
  j["froude_limit"] = w.froude_limit;
  j["V_mps"] = w.V_mps;
  j["T_s"] = w.T_s;
  j["E_total_J"] = w.E_total_J;
  j["theta_hind_at_deg"] = w.theta_hind_at_rad * kDeg;
  j["at_contact"] = w.at_contact;
  return j;
}

SweepResult run_sweep_request(const SweepRequest& r, const OptionName& name) {
  std::vector<char> panels;
  if (r.panel == "all") {
    panels = {'A', 'B', 'C', 'D'};
  } else if (r.panel.size() == 1 && r.panel[0] >= 'A' && r.panel[0] <= 'D') {
    panels = {r.panel[0]};
  } else {
    throw ConfigError("", name("panel"), "must be A, B, C, D or all (got '" + r.panel + "')");
  }
  require_theta_hind(r.theta_hind_deg, name);
  if (!(r.froude > 0.0 && std::isfinite(r.froude))) {
    throw ConfigError("", name("froude"), "must be a positive number");
  }
  if (!(r.step_pct > 0.0 && r.step_pct <= 50.0)) {
    throw ConfigError("", name("step_pct"), "must be in (0, 50]");
  }
  require_steps(r.steps, name);
  model::ModelParams p;
  p.increments_per_theta = r.steps;
  const double th = r.theta_hind_deg * pi / 180.0;
  const auto phases = model::sweep_phases(r.step_pct);

  SweepResult out;
  out.csv = "panel,phase_pct,strategy,dE_hind_J,dE_fore_J,dE_step_J\n";
  out.settings["theta_hind_deg"] = r.theta_hind_deg;
  out.settings["froude"] = r.froude;
  out.settings["step_pct"] = r.step_pct;
  out.settings["increments_per_theta"] = r.steps;
  for (char panel : panels) {
    const model::Morphology m = model::fig5_panel(panel);
    const auto pts = model::collision_sweep(m, th, r.froude, phases, p);
    out.panels.push_back({panel, pts});
    for (const auto& pt : pts) {
      out.csv +=
          fmt::format("{},{:.6g},{},{:.10g},{:.10g},{:.10g}\n", panel, pt.phase_pct,
                      model::to_string(pt.strategy), pt.dE_hind_J, pt.dE_fore_J, pt.dE_step_J);
      ++out.rows;
    }
    const double V = std::sqrt(r.froude * g_mps2 * m.hindlimb_m);
    out.settings["panels"][std::string(1, panel)] = {
        {"hindlimb_m", m.hindlimb_m},
        {"forelimb_m", m.forelimb_m},
        {"back_m", m.back_m},
        {"mass_kg", m.mass_kg},
        {"p", m.p},
        {"V_mps", V},
        {"T_s", 4.0 * m.hindlimb_m * std::sin(th) / V}};
  }
  return out;
}

}  // namespace quadwalk
