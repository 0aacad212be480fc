#include "stages/model/params.hpp"

#include <cmath>
#include <stdexcept>

namespace quadwalk::model {

std::vector<std::string> ModelParams::validate() const {
  std::vector<std::string> out;
  if (increments_per_theta < 4) {
    out.push_back("increments_per_theta must be at least 4 (got " +
                  std::to_string(increments_per_theta) + ").");
  }
  if (!(speed_rel_tol > 0.0 && speed_rel_tol < 1e-2)) {
    out.push_back("speed_rel_tol must be in (0, 0.01).");
  }
  if (!(cvode_rtol > 0.0 && cvode_rtol < 1e-3)) out.push_back("cvode_rtol must be in (0, 1e-3).");
  if (!(cvode_atol_rad > 0.0)) out.push_back("cvode_atol_rad must be positive.");
  if (!std::isfinite(inertia_kgm2)) out.push_back("inertia_kgm2 must be finite.");
  if (!(sample_rate_hz > 0.0 && std::isfinite(sample_rate_hz))) {
    out.push_back("sample_rate_hz must be positive.");
  }
  if (scan_points < 16) out.push_back("scan_points must be at least 16.");
  return out;
}

std::string to_string(Integrator v) {
  return v == Integrator::increments ? "increments" : "cvode";
}

std::string to_string(Strategy v) {
  switch (v) {
    case Strategy::immediate:
      return "immediate";
    case Strategy::after_fore:
      return "after_fore";
    case Strategy::after_hind:
      return "after_hind";
  }
  return "?";
}

std::string to_string(PhaseInput v) {
  return v == PhaseInput::geometric ? "geometric" : "timing";
}

Integrator parse_integrator(const std::string& s) {
  if (s == "increments") return Integrator::increments;
  if (s == "cvode") return Integrator::cvode;
  throw std::invalid_argument("integrator must be increments or cvode (got '" + s + "')");
}

Strategy parse_strategy(const std::string& s) {
  if (s == "immediate") return Strategy::immediate;
  if (s == "after_fore") return Strategy::after_fore;
  if (s == "after_hind") return Strategy::after_hind;
  throw std::invalid_argument("strategy must be immediate, after_fore or after_hind (got '" + s +
                              "')");
}

PhaseInput parse_phase_input(const std::string& s) {
  if (s == "geometric") return PhaseInput::geometric;
  if (s == "timing") return PhaseInput::timing;
  throw std::invalid_argument("phase input must be geometric or timing (got '" + s + "')");
}

}  // namespace quadwalk::model
