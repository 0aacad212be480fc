#pragma once
// The settings of every stage of a registry, as one value a dog or study file fills: each
// stage's Params (held type-erased, typed access by get<T>), bound to YAML by the stages'
// parameter declarations (stages/common/param_field.hpp). The canonical text of a stage's
// settings (section_text) is what its provenance hashes, so every output can be traced to the
// settings that made it, and a key is settable exactly when it is hashed.

#include <yaml-cpp/yaml.h>

#include <any>
#include <map>
#include <string>
#include <vector>

#include "pipeline/lib/registry.hpp"

namespace quadwalk {

class ParamSet {
 public:
  // Every stage of `registry` at its defaults.
  explicit ParamSet(const Registry& registry = builtin_registry());

  template <class T>
  T& get(const std::string& stage) {
    return std::any_cast<T&>(at(stage));
  }
  template <class T>
  const T& get(const std::string& stage) const {
    return std::any_cast<const T&>(at(stage));
  }
  std::any& at(const std::string& stage);
  const std::any& at(const std::string& stage) const;
  const Registry& registry() const { return *registry_; }

  // Canonical "section.key=value" lines of one stage's settings (top-level keys as "key=").
  std::string section_text(const std::string& stage) const;
  // Every problem of every stage (Params::validate), each prefixed with its section.
  std::vector<std::string> validate() const;

  // Applies the YAML mapping `node` of section `section`. Unknown key, wrong type or value out
  // of range: ConfigError naming `file`, the line and `section.key`.
  void apply_section(const std::string& section, const YAML::Node& node, const std::string& file);
  // A top-level key of a dog file or of `defaults:` (mass_bias_p); false when no stage owns it.
  bool apply_top_level(const std::string& key, const YAML::Node& value, const std::string& file,
                       const std::string& shown_key);
  // The keys valid at the top of a dog file or of `defaults:` besides the sections.
  std::vector<std::string> top_level_keys() const;

 private:
  const Registry* registry_;
  std::map<std::string, std::any> params_;
};

// Every settable key of every stage, for `quadwalk params` and the docs.
struct ParamRow {
  std::string section;  // the stage ("" for a top-level key)
  std::string stage;
  std::string key, type, unit, default_value, range, doc;
};
std::vector<ParamRow> param_rows(const Registry& registry = builtin_registry());
// The reference tables of docs/configuration.md (between its generated-section markers).
std::string param_reference_markdown(const Registry& registry = builtin_registry());
// Every stage group's HDF5 layout (name, kind, unit, meaning), from the declarations'
// layouts: the tables at the end of docs/pipeline.md.
std::string layout_reference_markdown(const Registry& registry = builtin_registry());

}  // namespace quadwalk
