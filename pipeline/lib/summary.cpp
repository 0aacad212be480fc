#include "pipeline/lib/summary.hpp"

#include <cstdio>
#include <type_traits>

namespace quadwalk {
namespace {

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::string num(const std::optional<double>& v) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", *v);
  return buf;
}

// The numeric columns in order, as (name, pointer to value) pairs; S is
// TrialSummary or const TrialSummary.
template <class S, class V = std::conditional_t<std::is_const_v<S>, const std::optional<double>,
                                                std::optional<double>>>
std::vector<std::pair<std::string, V*>> numeric(S& s) {
  return {{"V_mps", &s.V_mps},
          {"T_s", &s.T_s},
          {"phase_pct", &s.phase_pct},
          {"theta_hind_deg", &s.theta_hind_deg},
          {"froude", &s.froude},
          {"ER", &s.ER},
          {"CR", &s.CR},
          {"Ep_amp_obs_J", &s.Ep_amp_obs_J},
          {"Ep_amp_mod_J", &s.Ep_amp_mod_J},
          {"dvx_resid_mps", &s.dvx_resid_mps},
          {"dvz_resid_mps", &s.dvz_resid_mps}};
}

template <class S, class V = std::conditional_t<std::is_const_v<S>, const std::optional<double>,
                                                std::optional<double>>>
std::vector<std::pair<std::string, V*>> extra(S& s) {
  return {{"plate_mass_kg", &s.plate_mass_kg},
          {"Ek_amp_J", &s.Ek_amp_J},
          {"duty_factor_hind", &s.duty_factor_hind},
          {"duty_factor_fore", &s.duty_factor_fore},
          {"CR_biped", &s.CR_biped},
          {"dE_hind_mod_J", &s.dE_hind_mod_J},
          {"dE_fore_mod_J", &s.dE_fore_mod_J}};
}

}  // namespace

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> cols = {
      "dog",      "trial",         "status",         "direction",        "V_mps",
      "T_s",      "phase_pct",     "theta_hind_deg", "froude",           "ER",
      "CR",       "Ep_amp_obs_J",  "Ep_amp_mod_J",   "dvx_resid_mps",    "dvz_resid_mps",
      "flags",    "plate_mass_kg", "Ek_amp_J",       "duty_factor_hind", "duty_factor_fore",
      "CR_biped", "dE_hind_mod_J", "dE_fore_mod_J"};
  return cols;
}

std::string summary_csv_header() {
  std::string out;
  for (const auto& c : summary_columns()) out += (out.empty() ? "" : ",") + c;
  return out;
}

std::string summary_csv_row(const TrialSummary& s) {
  std::string out =
      csv_quote(s.dog) + "," + csv_quote(s.trial) + "," + csv_quote(s.status) + "," + s.direction;
  for (const auto& [name, v] : numeric(s)) out += "," + num(*v);
  out += "," + csv_quote(s.flags);
  for (const auto& [name, v] : extra(s)) out += "," + num(*v);
  return out;
}

nlohmann::ordered_json summary_json(const TrialSummary& s) {
  nlohmann::ordered_json j;
  j["dog"] = s.dog;
  j["trial"] = s.trial;
  j["status"] = s.status;
  j["direction"] =
      s.direction.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s.direction);
  auto put = [&](const std::string& name, const std::optional<double>* v) {
    j[name] = *v ? nlohmann::ordered_json(**v) : nlohmann::ordered_json(nullptr);
  };
  for (const auto& [name, v] : numeric(s)) put(name, v);
  j["flags"] = s.flags;
  for (const auto& [name, v] : extra(s)) put(name, v);
  return j;
}

TrialSummary summary_from_json(const nlohmann::json& j) {
  TrialSummary s;
  auto text = [&](const char* key, std::string& out) {
    if (j.contains(key) && j[key].is_string()) out = j[key].get<std::string>();
  };
  text("dog", s.dog);
  text("trial", s.trial);
  text("status", s.status);
  text("direction", s.direction);
  text("flags", s.flags);
  auto fill = [&](const std::vector<std::pair<std::string, std::optional<double>*>>& cols) {
    for (const auto& [name, v] : cols) {
      if (j.contains(name) && j[name].is_number()) *v = j[name].get<double>();
    }
  };
  fill(numeric(s));
  fill(extra(s));
  return s;
}

}  // namespace quadwalk
