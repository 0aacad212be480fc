#pragma once
// The parameters of every stage, as one struct the configuration fills, and
// the table that binds each YAML key to a field. The same table gives the
// canonical text of a stage's parameters, whose hash goes into that stage's
// HDF5 group (config_hash), so every output can be traced to the settings
// that made it.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "stages/com/params.hpp"
#include "stages/events/params.hpp"
#include "stages/filter/params.hpp"
#include "stages/model/params.hpp"

namespace quadwalk {

struct StageParams {
  FilterParams filter;
  EventsParams events;
  ComParams com;
  model::ModelParams model;
  // Fraction of the back length from hip to the COM (the paper's p = 0.6,
  // after Jayes and Alexander 1978; Lee et al. 1999; Griffin et al. 2004).
  double mass_bias_p = 0.6;

  // Every problem of every stage, each prefixed with its section.
  std::vector<std::string> validate() const;
};

// One settable key of a section: its YAML name, what type it takes, how to
// set it from a node (throws ConfigError via the caller's context) and how
// to print its current value canonically.
struct ParamKey {
  std::string name;
  std::string type;  // "number", "integer", "boolean", or "one of: a, b"
  std::function<void(StageParams&, const YAML::Node&, const std::string& where)> set;
  std::function<std::string(const StageParams&)> get;
  std::string help;  // units and meaning, for docs and errors
};

// Sections that may appear in a dog or study file: "filter", "events",
// "com", "model". Empty for an unknown section.
const std::vector<ParamKey>& section_keys(const std::string& section);
std::vector<std::string> section_names();

// Canonical "key=value" lines of one section (the hashing input).
std::string section_text(const StageParams& p, const std::string& section);

// Applies a YAML mapping `node` of section `section` onto `p`. Unknown key,
// wrong type: ConfigError naming `file`, the line and `section.key`.
void apply_section(StageParams& p, const std::string& section, const YAML::Node& node,
                   const std::string& file);

}  // namespace quadwalk
