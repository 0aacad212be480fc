#include "pipeline/lib/stage_params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "pipeline/lib/config.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

// Shortest text that reads back to the same double: canonical for hashing.
std::string num_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Converters that name the key and its line on failure.
double as_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (n.IsScalar()) {
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
  }
  throw ConfigError(file, key,
                    "expected a number, got " +
                        (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a non-scalar value")),
                    n.Mark().line + 1, n.Mark().column + 1);
}

long as_integer(const YAML::Node& n, const std::string& file, const std::string& key) {
  const double v = as_number(n, file, key);
  if (v != std::floor(v)) {
    throw ConfigError(file, key, "expected an integer, got '" + n.Scalar() + "'", n.Mark().line + 1,
                      n.Mark().column + 1);
  }
  return static_cast<long>(v);
}

bool as_boolean(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (n.IsScalar()) {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  throw ConfigError(file, key, "expected true or false, got '" + n.Scalar() + "'",
                    n.Mark().line + 1, n.Mark().column + 1);
}

std::string as_text(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) {
    throw ConfigError(file, key, "expected a text value", n.Mark().line + 1, n.Mark().column + 1);
  }
  return n.Scalar();
}

#define QW_NUMBER(section, yaml, field, help)                                \
  ParamKey {                                                                 \
    yaml, "number",                                                          \
        [](StageParams& p, const YAML::Node& n, const std::string& f) {      \
          p.section.field = as_number(n, f, #section "." yaml);              \
        },                                                                   \
        [](const StageParams& p) { return num_text(p.section.field); }, help \
  }

const std::vector<ParamKey> filter_keys = {
    ParamKey{"reading", "one of: second_order_twice, fourth_order_design",
             [](StageParams& p, const YAML::Node& n, const std::string& f) {
               const std::string s = as_text(n, f, "filter.reading");
               const auto r = parse_filter_reading(s);
               if (!r) {
                 throw ConfigError(
                     f, "filter.reading",
                     "expected second_order_twice or fourth_order_design, got '" + s + "'",
                     n.Mark().line + 1, n.Mark().column + 1);
               }
               p.filter.reading = *r;
             },
             [](const StageParams& p) { return std::string(to_string(p.filter.reading)); },
             "which reading of the paper's zero-lag 4th-order Butterworth"},
    QW_NUMBER(filter, "cutoff_hz", force_cutoff_hz, "GRF low-pass cutoff, Hz"),
    QW_NUMBER(filter, "marker_cutoff_hz", marker_cutoff_hz, "marker low-pass cutoff, Hz"),
    ParamKey{"filter_markers", "boolean",
             [](StageParams& p, const YAML::Node& n, const std::string& f) {
               p.filter.filter_markers = as_boolean(n, f, "filter.filter_markers");
             },
             [](const StageParams& p) {
               return std::string(p.filter.filter_markers ? "true" : "false");
             },
             "low-pass the markers before differentiation"},
    ParamKey{"pad_factor", "integer",
             [](StageParams& p, const YAML::Node& n, const std::string& f) {
               p.filter.pad_factor = static_cast<int>(as_integer(n, f, "filter.pad_factor"));
             },
             [](const StageParams& p) { return std::to_string(p.filter.pad_factor); },
             "odd-reflection padding in filter lengths"},
    QW_NUMBER(filter, "max_force_gap_s", max_force_gap_s, "longest GRF gap filled, s"),
    QW_NUMBER(filter, "max_marker_gap_s", max_marker_gap_s, "longest marker gap filled, s"),
};

const std::vector<ParamKey> events_keys = {
    QW_NUMBER(events, "contact_speed_mps", contact_speed_mps, "foot speed below which in stance"),
    QW_NUMBER(events, "contact_height_m", contact_height_m, "height band above stance height"),
    QW_NUMBER(events, "stance_height_percentile", stance_height_percentile,
              "percentile of foot height taken as stance height"),
    QW_NUMBER(events, "min_stance_s", min_stance_s, "debounce: shortest stance, s"),
    QW_NUMBER(events, "min_swing_s", min_swing_s, "debounce: shortest swing, s"),
    QW_NUMBER(events, "max_gap_s", max_gap_s, "longest marker gap bridged, s"),
    QW_NUMBER(events, "force_margin_s", force_margin_s, "force record margin around the step, s"),
    QW_NUMBER(events, "min_travel_m", min_travel_m, "least trunk travel to trust the direction"),
    ParamKey{"phase_window", "one of: after, nearest",
             [](StageParams& p, const YAML::Node& n, const std::string& f) {
               p.events.phase_window = as_text(n, f, "events.phase_window");
             },
             [](const StageParams& p) { return p.events.phase_window; },
             "which fore-foot contact is F1 in Eq. 1"},
};

const std::vector<ParamKey> com_keys = {
    QW_NUMBER(com, "mass_tolerance", mass_tolerance,
              "largest |plate mass - mass| / mass before the trial fails"),
    QW_NUMBER(com, "drift_limit_mps", drift_limit_mps,
              "residual drift above which a trial is flagged"),
};

// An enumerated model setting, parsed by the model's own parse_* function.
#define QW_MODEL_ENUM(yaml, field, parse, allowed, help)                                        \
  ParamKey {                                                                                    \
    yaml, "one of: " allowed,                                                                   \
        [](StageParams& p, const YAML::Node& n, const std::string& f) {                         \
          const std::string s = as_text(n, f, "model." yaml);                                   \
          try {                                                                                 \
            p.model.field = model::parse(s);                                                    \
          } catch (const std::invalid_argument&) {                                              \
            throw ConfigError(f, "model." yaml, "expected one of " allowed ", got '" + s + "'", \
                              n.Mark().line + 1, n.Mark().column + 1);                          \
          }                                                                                     \
        },                                                                                      \
        [](const StageParams& p) { return model::to_string(p.model.field); }, help              \
  }

const std::vector<ParamKey> model_keys = {
    ParamKey{"increments_per_theta", "integer",
             [](StageParams& p, const YAML::Node& n, const std::string& f) {
               p.model.increments_per_theta =
                   static_cast<int>(as_integer(n, f, "model.increments_per_theta"));
             },
             [](const StageParams& p) { return std::to_string(p.model.increments_per_theta); },
             "hind-angle increments per theta_hind (the paper: 125)"},
    QW_MODEL_ENUM("integrator", integrator, parse_integrator, "increments, cvode",
                  "the paper's increments or SUNDIALS CVODE"),
    QW_MODEL_ENUM("strategy", strategy, parse_strategy, "immediate, after_fore, after_hind",
                  "when collision losses are put back"),
    QW_MODEL_ENUM("phase_input", phase_input, parse_phase_input, "geometric, timing",
                  "observed phase used as Eq. 3's geometric phase or matched as Eq. 1's"),
    QW_NUMBER(model, "speed_rel_tol", speed_rel_tol, "relative tolerance of the speed match"),
    QW_NUMBER(model, "inertia_kgm2", inertia_kgm2,
              "body moment of inertia about the COM, kg m^2 (<= 0: from p)"),
    QW_NUMBER(model, "sample_rate_hz", sample_rate_hz, "rate of the model's own series, Hz"),
};

#undef QW_MODEL_ENUM
#undef QW_NUMBER

}  // namespace

std::vector<std::string> section_names() {
  return {"filter", "events", "com", "model"};
}

const std::vector<ParamKey>& section_keys(const std::string& section) {
  static const std::vector<ParamKey> none;
  if (section == "filter") return filter_keys;
  if (section == "events") return events_keys;
  if (section == "com") return com_keys;
  if (section == "model") return model_keys;
  return none;
}

std::string section_text(const StageParams& p, const std::string& section) {
  std::string out;
  for (const auto& k : section_keys(section)) out += section + "." + k.name + "=" + k.get(p) + "\n";
  return out;
}

void apply_section(StageParams& p, const std::string& section, const YAML::Node& node,
                   const std::string& file) {
  if (!node.IsMap()) {
    throw ConfigError(file, section, "expected a mapping of " + section + " settings",
                      node.Mark().line + 1, node.Mark().column + 1);
  }
  const auto& keys = section_keys(section);
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const ParamKey* key = nullptr;
    for (const auto& k : keys) {
      if (k.name == name) key = &k;
    }
    if (!key) {
      std::vector<std::string> names;
      for (const auto& k : keys) names.push_back(k.name);
      throw ConfigError(
          file, section + "." + name,
          "unknown key; did you mean '" + section + "." + closest_key(name, names) + "'?",
          kv.first.Mark().line + 1, kv.first.Mark().column + 1);
    }
    key->set(p, kv.second, file);
  }
}

std::vector<std::string> StageParams::validate() const {
  std::vector<std::string> out;
  for (const auto& s : filter.validate()) out.push_back(s);
  for (const auto& s : events.validate()) out.push_back(s);
  for (const auto& s : com.validate()) out.push_back(s);
  for (const auto& s : model.validate()) out.push_back(s);
  if (!(mass_bias_p > 0.0 && mass_bias_p < 1.0)) {
    out.push_back("mass_bias_p must be a fraction in (0, 1), got " + num_text(mass_bias_p));
  }
  return out;
}

}  // namespace quadwalk
