#pragma once
// One row of trials.csv (docs/spec/interface.md): the columns every
// script relies on, then quadwalk's extra columns.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace quadwalk {

struct TrialSummary {
  std::string dog;
  std::string trial;
  std::string status = "ok";  // "ok" or "failed: <reason>"
  std::string direction;      // "+x" or "-x"
  std::optional<double> V_mps, T_s, phase_pct, theta_hind_deg, froude;
  std::optional<double> ER, CR, Ep_amp_obs_J, Ep_amp_mod_J;
  std::optional<double> dvx_resid_mps, dvz_resid_mps;
  // Extra columns (after the interface's).
  std::string flags;  // ';'-separated warnings that did not fail the trial, e.g. "drift"
  std::optional<double> plate_mass_kg, Ek_amp_J, duty_factor_hind, duty_factor_fore;
  std::optional<double> CR_biped;                      // Eq. 10 with L_hind, theta_hind
  std::optional<double> dE_hind_mod_J, dE_fore_mod_J;  // model collision losses (Eq. 6)

  bool ok() const { return status == "ok"; }
};

const std::vector<std::string>& summary_columns();
// The row's fields as CSV text (quoted where needed), in summary_columns() order.
std::string summary_csv_row(const TrialSummary& s);
std::string summary_csv_header();
// Keys = summary_columns(); empty numeric fields are null.
nlohmann::ordered_json summary_json(const TrialSummary& s);
// Inverse of summary_json (unknown keys ignored, missing ones left empty).
TrialSummary summary_from_json(const nlohmann::json& j);

}  // namespace quadwalk
