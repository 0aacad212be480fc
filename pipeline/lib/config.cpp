#include "pipeline/lib/config.hpp"

#include <yaml-cpp/yaml.h>

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "pipeline/lib/trial_runner.hpp"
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

long line_of(const YAML::Node& n) {
  return n.Mark().line + 1;
}
long col_of(const YAML::Node& n) {
  return n.Mark().column + 1;
}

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

// Plausible morphology of a dog, wide enough for a chihuahua and a mastiff: a value outside is
// a unit slip far more often than a real animal (hindlimb_m: 46 is centimetres).
struct PlausibleRange {
  double lo, hi;
};
constexpr PlausibleRange kLength_m{0.05, 1.5};
constexpr PlausibleRange kMass_kg{0.5, 150.0};

double plausible(double v, PlausibleRange r, const YAML::Node& n, const std::string& file,
                 const std::string& key, const char* unit) {
  if (v >= r.lo && v <= r.hi) return v;
  std::string hint;
  const bool length = std::string(unit) == "m";
  if (length && v > r.hi && v / 100.0 >= r.lo && v / 100.0 <= r.hi) {
    hint = "; is it in centimetres? " + canonical_number(v / 100.0) + " m";
  } else if (length && v > r.hi && v / 1000.0 >= r.lo && v / 1000.0 <= r.hi) {
    hint = "; is it in millimetres? " + canonical_number(v / 1000.0) + " m";
  } else if (!length && v > r.hi && v / 1000.0 >= r.lo && v / 1000.0 <= r.hi) {
    hint = "; is it in grams? " + canonical_number(v / 1000.0) + " kg";
  }
  char range[96];
  std::snprintf(range, sizeof range, "expected %g-%g %s for a dog", r.lo, r.hi, unit);
  throw ConfigError(file, key, n.Scalar() + " " + unit + " is not plausible: " + range + hint,
                    line_of(n), col_of(n));
}

std::string text(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) throw ConfigError(file, key, "expected a text value", line_of(n), col_of(n));
  return n.Scalar();
}

}  // namespace

std::string unsafe_name_reason(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name.size() > kMaxNameBytes) {
    return "it is longer than " + std::to_string(kMaxNameBytes) + " bytes";
  }
  if (name.front() == '.') return "it starts with '.' (a hidden name, or '.' or '..')";
  if (name.front() == '-') return "it starts with '-' (other programs would read it as an option)";
  for (const char c : name) {
    if (c == '/' || c == '\\') return "it holds a path separator ('/' or '\\')";
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return "it holds a control character";
  }
  return "";
}

std::string printable_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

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

DogConfig load_dog_file(const std::filesystem::path& file, const ParamSet& defaults) {
  return parse_dog(load_yaml(file), file, defaults);
}

DogConfig parse_dog(const YAML::Node& root, const std::filesystem::path& file,
                    const ParamSet& defaults) {
  const std::string f = file.string();
  if (!root.IsMap()) throw ConfigError(f, "", "expected a mapping of dog keys (id, mass_kg, ...)");
  DogConfig dog;
  dog.file = file;
  dog.params = defaults;
  std::vector<std::string> known = {
      "id",     "breed",      "sex",    "mass_kg", "hindlimb_m",
      "back_m", "forelimb_m", "trials", "markers", "exclude_from_fig4"};
  const std::vector<std::string> sections = defaults.registry().sections();
  const std::vector<std::string> top_level = defaults.top_level_keys();
  known.insert(known.end(), top_level.begin(), top_level.end());
  known.insert(known.end(), sections.begin(), sections.end());
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    seen.insert(key);
    if (key == "id") {
      dog.id = text(v, f, key);
      // The id names the dog's output folder OUT/<id>/ (and its files in OUT/summary/).
      std::string why = unsafe_name_reason(dog.id);
      if (why.empty() && dog.id == "summary") why = "OUT/summary/ holds the study's summaries";
      if (!why.empty()) {
        throw ConfigError(f, key,
                          "'" + printable_name(dog.id) + "' cannot be a dog id: " + why +
                              "; an id is one folder name (letters, digits, '_', ...)",
                          line_of(v), col_of(v));
      }
    } else if (key == "breed") {
      dog.breed = text(v, f, key);
    } else if (key == "sex") {
      dog.sex = text(v, f, key);
    } else if (key == "mass_kg") {
      dog.mass_kg = plausible(positive_number(v, f, key), kMass_kg, v, f, key, "kg");
    } else if (key == "hindlimb_m") {
      dog.hindlimb_m = plausible(positive_number(v, f, key), kLength_m, v, f, key, "m");
    } else if (key == "back_m") {
      dog.back_m = plausible(positive_number(v, f, key), kLength_m, v, f, key, "m");
    } else if (key == "forelimb_m") {
      dog.forelimb_m = plausible(positive_number(v, f, key), kLength_m, v, f, key, "m");
    } else if (key == "trials") {
      dog.trials = text(v, f, key);
      dog.trials_line = line_of(kv.first);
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
    } else if (dog.params.apply_top_level(key, v, f, key)) {
    } else if (std::find(sections.begin(), sections.end(), key) != sections.end()) {
      dog.params.apply_section(key, v, f);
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

namespace quadwalk {

std::vector<std::filesystem::path> trial_folders(const DogConfig& dog) {
  const std::string f = dog.file.string();
  if (dog.trials.empty()) {
    throw ConfigError(f, "trials",
                      "missing: the glob of this dog's trial folders is needed to run it");
  }
  std::filesystem::path pattern = dog.trials;
  if (pattern.is_relative()) pattern = dog.file.parent_path() / pattern;
  glob_t g{};
  const int rc = ::glob(pattern.string().c_str(), GLOB_MARK, nullptr, &g);
  std::vector<std::filesystem::path> out;
  if (rc == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) {
      const std::filesystem::path p = g.gl_pathv[i];
      std::error_code ec;
      if (std::filesystem::is_directory(p, ec)) out.push_back(p.lexically_normal());
    }
  }
  globfree(&g);
  if (out.empty()) {
    throw ConfigError(f, "trials",
                      "the glob '" + dog.trials + "' matches no trial folder (looked for " +
                          pattern.lexically_normal().string() + ")",
                      dog.trials_line);
  }
  std::sort(out.begin(), out.end());
  // Each folder's name is its trial's name and its output file's: OUT/<dog>/<trial>.h5.
  std::map<std::string, std::filesystem::path> by_name;
  for (const auto& dir : out) {
    const std::string name = trial_name(dir);
    const std::string why = unsafe_name_reason(name);
    if (!why.empty()) {
      throw ConfigError(f, "trials",
                        "the glob '" + dog.trials + "' matches the folder " +
                            printable_name(dir.string()) + " whose name '" + printable_name(name) +
                            "' cannot be a trial name: " + why +
                            "; rename the folder or narrow the glob",
                        dog.trials_line);
    }
    const auto [it, fresh] = by_name.emplace(name, dir);
    if (!fresh) {
      throw ConfigError(f, "trials",
                        "the glob '" + dog.trials + "' matches two trial folders named '" + name +
                            "': " + it->second.string() + " and " + dir.string() +
                            "; both would write the trial file " + dog.id + "/" + name +
                            ".h5. Rename one (e.g. day2_" + name +
                            ") or give each its own dog file",
                        dog.trials_line);
    }
  }
  return out;
}

StudyConfig load_study_file(const std::filesystem::path& file, const Registry& registry) {
  const std::string f = file.string();
  const YAML::Node root = load_yaml(file);
  if (!root.IsMap())
    throw ConfigError(f, "", "expected a mapping of study keys (study, dogs, defaults)");
  StudyConfig study;
  study.file = file;
  ParamSet defaults(registry);
  // defaults first: they apply to every dog whatever the key order.
  if (const YAML::Node d = root["defaults"]) {
    if (!d.IsMap()) {
      throw ConfigError(f, "defaults", "expected a mapping of stage settings", line_of(d),
                        col_of(d));
    }
    const std::vector<std::string> sections = registry.sections();
    std::vector<std::string> allowed = sections;
    for (const auto& k : defaults.top_level_keys()) allowed.push_back(k);
    for (const auto& kv : d) {
      const std::string key = kv.first.Scalar();
      if (defaults.apply_top_level(key, kv.second, f, "defaults." + key)) {
      } else if (std::find(sections.begin(), sections.end(), key) != sections.end()) {
        defaults.apply_section(key, kv.second, f);
      } else {
        throw ConfigError(f, "defaults." + key,
                          "unknown key; did you mean 'defaults." + closest_key(key, allowed) + "'?",
                          line_of(kv.first), col_of(kv.first));
      }
    }
    const auto problems = defaults.validate();
    if (!problems.empty()) throw ConfigError(f, "defaults", problems.front(), line_of(d));
  }
  static const std::vector<std::string> known = {"study", "dogs", "defaults", "fig3_trials"};
  bool have_dogs = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (key == "study") {
      study.study = text(v, f, key);
    } else if (key == "defaults") {
      continue;
    } else if (key == "dogs") {
      have_dogs = true;
      if (!v.IsSequence()) {
        throw ConfigError(f, key, "expected a list of dog files or inline dogs", line_of(v),
                          col_of(v));
      }
      for (const auto& item : v) {
        if (item.IsScalar()) {
          std::filesystem::path p = item.Scalar();
          if (p.is_relative()) p = file.parent_path() / p;
          std::error_code ec;
          if (!std::filesystem::exists(p, ec)) {
            throw ConfigError(f, "dogs",
                              "dog file '" + item.Scalar() + "' not found (looked for " +
                                  p.lexically_normal().string() + ")",
                              line_of(item), col_of(item));
          }
          study.dogs.push_back(load_dog_file(p.lexically_normal(), defaults));
        } else if (item.IsMap()) {
          study.dogs.push_back(parse_dog(item, file, defaults));
        } else {
          throw ConfigError(f, "dogs", "expected a dog file name or an inline dog mapping",
                            line_of(item), col_of(item));
        }
      }
    } else if (key == "fig3_trials") {
      if (!v.IsSequence()) {
        throw ConfigError(f, key, "expected a list of dog/trial names", line_of(v), col_of(v));
      }
      for (const auto& item : v) {
        study.fig3_trials.push_back(text(item, f, key));
        study.fig3_lines.push_back(line_of(item));
      }
    } else {
      throw ConfigError(f, key, "unknown key; did you mean '" + closest_key(key, known) + "'?",
                        line_of(kv.first), col_of(kv.first));
    }
  }
  if (!have_dogs || study.dogs.empty()) {
    throw ConfigError(f, "dogs", "missing required key: the list of dogs", line_of(root),
                      col_of(root));
  }
  if (study.study.empty()) study.study = file.stem().string();
  std::set<std::string> ids;
  for (const auto& d : study.dogs) {
    if (!ids.insert(d.id).second) {
      throw ConfigError(f, "dogs", "two dogs have the id '" + d.id + "'");
    }
  }
  // The dog part of each fig3_trials entry now; the trial part against the trial folders
  // (check_fig3_trials, batch.hpp), which only a run resolves.
  const std::vector<std::string> id_list(ids.begin(), ids.end());
  for (std::size_t i = 0; i < study.fig3_trials.size(); ++i) {
    const std::string& name = study.fig3_trials[i];
    const auto slash = name.find('/');
    const std::string dog = name.substr(0, slash);
    if (slash == std::string::npos || name.find('/', slash + 1) != std::string::npos) {
      throw ConfigError(f, "fig3_trials",
                        "'" + printable_name(name) + "': expected dog/trial, e.g. '" +
                            study.dogs.front().id + "/trial_01'",
                        study.fig3_lines[i]);
    }
    if (!ids.count(dog)) {
      throw ConfigError(f, "fig3_trials",
                        "'" + printable_name(name) + "': no dog '" + printable_name(dog) +
                            "' in the study; did you mean '" + closest_key(dog, id_list) + "'?",
                        study.fig3_lines[i]);
    }
  }
  return study;
}

StudyConfig load_run_config(const std::filesystem::path& file, const Registry& registry) {
  const YAML::Node root = load_yaml(file);
  if (root.IsMap() && (root["study"] || root["dogs"])) return load_study_file(file, registry);
  StudyConfig study;
  study.file = file;
  study.dogs.push_back(parse_dog(root, file, ParamSet(registry)));
  study.study = study.dogs.front().id;
  return study;
}

}  // namespace quadwalk
