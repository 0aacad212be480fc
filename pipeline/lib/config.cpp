#include "pipeline/lib/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

long line_of(const YAML::Node& n) { return n.Mark().line + 1; }
long col_of(const YAML::Node& n) { return n.Mark().column + 1; }

YAML::Node load_yaml(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), "", "cannot open the file");
  std::stringstream buf;
  buf << in.rdbuf();
  try {
    return YAML::Load(buf.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(file.string(), "", "not valid YAML: " + e.msg, e.mark.line + 1,
                      e.mark.column + 1);
  }
}

double positive_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  double v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw ConfigError(file, key, "expected a number, got '" + n.Scalar() + "'", line_of(n),
                      col_of(n));
  }
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw ConfigError(file, key, "must be a positive number, got " + n.Scalar(), line_of(n),
                      col_of(n));
  }
  return v;
}

std::string text(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) throw ConfigError(file, key, "expected a text value", line_of(n), col_of(n));
  return n.Scalar();
}

}  // namespace

std::string closest_key(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

DogConfig load_dog_file(const std::filesystem::path& file, const StageParams& defaults) {
  const std::string f = file.string();
  const YAML::Node root = load_yaml(file);
  if (!root.IsMap()) throw ConfigError(f, "", "expected a mapping of dog keys (id, mass_kg, ...)");
  DogConfig dog;
  dog.file = file;
  dog.params = defaults;
  static const std::vector<std::string> known = {
      "id",      "breed",   "sex",     "mass_kg", "hindlimb_m",       "back_m",
      "forelimb_m", "trials", "markers", "exclude_from_fig4", "mass_bias_p", "filter",
      "events",  "com"};
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    seen.insert(key);
    if (key == "id") {
      dog.id = text(v, f, key);
    } else if (key == "breed") {
      dog.breed = text(v, f, key);
    } else if (key == "sex") {
      dog.sex = text(v, f, key);
    } else if (key == "mass_kg") {
      dog.mass_kg = positive_number(v, f, key);
    } else if (key == "hindlimb_m") {
      dog.hindlimb_m = positive_number(v, f, key);
    } else if (key == "back_m") {
      dog.back_m = positive_number(v, f, key);
    } else if (key == "forelimb_m") {
      dog.forelimb_m = positive_number(v, f, key);
    } else if (key == "trials") {
      dog.trials = text(v, f, key);
    } else if (key == "markers") {
      if (!v.IsMap()) {
        throw ConfigError(f, key, "expected a mapping role -> marker name", line_of(v), col_of(v));
      }
      static const std::vector<std::string> roles = {"trunk", "LH", "RH", "LF", "RF"};
      for (const auto& r : v) {
        const std::string role = r.first.Scalar();
        if (std::find(roles.begin(), roles.end(), role) == roles.end()) {
          throw ConfigError(f, "markers." + role,
                            "unknown marker role; did you mean '" + closest_key(role, roles) +
                                "'? (roles: trunk, LH, RH, LF, RF)",
                            line_of(r.first), col_of(r.first));
        }
        dog.markers[role] = text(r.second, f, "markers." + role);
      }
    } else if (key == "exclude_from_fig4") {
      bool b = false;
      try {
        b = v.as<bool>();
      } catch (const YAML::Exception&) {
        throw ConfigError(f, key, "expected true or false, got '" + v.Scalar() + "'", line_of(v),
                          col_of(v));
      }
      dog.exclude_from_fig4 = b;
    } else if (key == "mass_bias_p") {
      dog.params.mass_bias_p = positive_number(v, f, key);
    } else if (!section_keys(key).empty()) {
      apply_section(dog.params, key, v, f);
    } else {
      throw ConfigError(f, key, "unknown key; did you mean '" + closest_key(key, known) + "'?",
                        line_of(kv.first), col_of(kv.first));
    }
  }
  for (const char* required : {"id", "mass_kg", "hindlimb_m", "back_m", "forelimb_m"}) {
    if (!seen.count(required)) {
      throw ConfigError(f, required, "missing required key", line_of(root), col_of(root));
    }
  }
  const auto problems = dog.params.validate();
  if (!problems.empty()) throw ConfigError(f, "", problems.front());
  return dog;
}

}  // namespace quadwalk
