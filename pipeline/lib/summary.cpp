#include "pipeline/lib/summary.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string_view>

namespace quadwalk {
namespace {

// The interface's columns after dog, trial and status (docs/spec/interface.md: a contract that
// scripts read by position), then the extra columns in the order trials.csv has always had.
// Each name must be declared by some stage; the registry test checks that.
const std::vector<std::string>& contracted_order() {
  static const std::vector<std::string> order = {"direction",
                                                 "V_mps",
                                                 "T_s",
                                                 "phase_pct",
                                                 "theta_hind_deg",
                                                 "froude",
                                                 "ER",
                                                 "CR",
                                                 "Ep_amp_obs_J",
                                                 "Ep_amp_mod_J",
                                                 "dvx_resid_mps",
                                                 "dvz_resid_mps",
                                                 "flags",
                                                 "plate_mass_kg",
                                                 "Ek_amp_J",
                                                 "duty_factor_hind",
                                                 "duty_factor_fore",
                                                 "CR_biped",
                                                 "dE_hind_mod_J",
                                                 "dE_fore_mod_J"};
  return order;
}

std::string num(const std::optional<double>& v) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", *v);
  return buf;
}

}  // namespace

std::string csv_quoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

std::string csv_text(const std::string& s) {
  // A spreadsheet takes a cell starting with one of these for a formula (OWASP's list).
  if (!s.empty() && std::string_view("=+-@\t\r").find(s.front()) != std::string_view::npos) {
    return csv_quoted("'" + s);
  }
  return csv_quoted(s);
}

std::optional<double> TrialSummary::number(const std::string& column) const {
  const auto it = numbers.find(column);
  if (it == numbers.end()) return std::nullopt;
  return it->second;
}

std::string TrialSummary::text(const std::string& column) const {
  if (column == "flags") return flags;
  const auto it = texts.find(column);
  return it == texts.end() ? std::string() : it->second;
}

void TrialSummary::set_number(const std::string& column, std::optional<double> value) {
  if (value && std::isfinite(*value)) {
    numbers[column] = *value;
  } else {
    numbers.erase(column);
  }
}

std::vector<SummaryField> summary_layout(const Registry& registry) {
  std::vector<SummaryField> layout = {{"dog", true}, {"trial", true}, {"status", true}};
  std::map<std::string, bool> declared = {{"flags", true}};  // name -> text
  for (const StageDecl* s : registry.stages()) {
    for (const auto& c : s->columns) declared.emplace(c.name, c.text);
  }
  std::set<std::string> placed;
  for (const auto& c : contracted_order()) {
    if (const auto it = declared.find(c); it != declared.end()) {
      layout.push_back({c, it->second});
      placed.insert(c);
    }
  }
  for (const StageDecl* s : registry.stages()) {
    for (const auto& c : s->columns) {
      if (!placed.count(c.name)) layout.push_back({c.name, declared.at(c.name)});
    }
  }
  return layout;
}

std::vector<std::string> summary_columns(const Registry& registry) {
  std::vector<std::string> names;
  for (auto& c : summary_layout(registry)) names.push_back(std::move(c.name));
  return names;
}

std::string summary_csv_header(const Registry& registry) {
  std::string out;
  for (const auto& c : summary_columns(registry)) out += (out.empty() ? "" : ",") + c;
  return out;
}

std::string summary_csv_row(const TrialSummary& s, const Registry& registry) {
  return summary_csv_row(s, summary_layout(registry));
}

std::string summary_csv_row(const TrialSummary& s, const std::vector<SummaryField>& layout) {
  std::string out = csv_text(s.dog) + "," + csv_text(s.trial) + "," + csv_text(s.status);
  for (std::size_t i = 3; i < layout.size(); ++i) {
    const SummaryField& c = layout[i];
    out += ",";
    out += c.text ? csv_quoted(s.text(c.name)) : num(s.number(c.name));
  }
  return out;
}

nlohmann::ordered_json summary_json(const TrialSummary& s, const Registry& registry) {
  return summary_json(s, summary_layout(registry));
}

nlohmann::ordered_json summary_json(const TrialSummary& s,
                                    const std::vector<SummaryField>& layout) {
  nlohmann::ordered_json j;
  j["dog"] = s.dog;
  j["trial"] = s.trial;
  j["status"] = s.status;
  for (std::size_t i = 3; i < layout.size(); ++i) {
    const std::string& c = layout[i].name;
    if (c == "flags") {
      j[c] = s.flags;  // always a string ("" when none)
    } else if (layout[i].text) {
      const std::string t = s.text(c);
      j[c] = t.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(t);
    } else {
      const auto v = s.number(c);
      j[c] = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
    }
  }
  return j;
}

TrialSummary summary_from_json(const nlohmann::json& j) {
  TrialSummary s;
  for (const auto& [key, value] : j.items()) {
    if (key == "dog" && value.is_string()) {
      s.dog = value.get<std::string>();
    } else if (key == "trial" && value.is_string()) {
      s.trial = value.get<std::string>();
    } else if (key == "status" && value.is_string()) {
      s.status = value.get<std::string>();
    } else if (key == "flags" && value.is_string()) {
      s.flags = value.get<std::string>();
    } else if (value.is_number()) {
      s.set_number(key, value.get<double>());
    } else if (value.is_string()) {
      s.texts[key] = value.get<std::string>();
    }
  }
  return s;
}

}  // namespace quadwalk
