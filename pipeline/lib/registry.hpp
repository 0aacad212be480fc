#pragma once
// The registry: the ordered list of the trial stages (each declared once in its own folder,
// stages/<x>/<x>_stage.cpp). Everything the pipeline does per stage comes from here: the trial
// runner's order and provenance chain, the YAML sections and their keys, the config hashes,
// the HDF5 groups, the summary row, `quadwalk params` and docs/configuration.md.
//
// Adding a stage: its folder with a declaration, and one line in builtin_registry()
// (registry.cpp). DEVELOPERS.md, "Adding a stage".

#include <string>
#include <vector>

#include "stages/common/stage.hpp"

namespace quadwalk {

class Registry {
 public:
  // The stages in pipeline order. std::logic_error when the declarations do not fit together
  // (a repeated name or column, a stage reading one that does not come before it, a parameter
  // without its accessors): a programming error, caught by the registry's own test.
  explicit Registry(std::vector<const StageDecl*> stages);

  const std::vector<const StageDecl*>& stages() const { return stages_; }
  const StageDecl* find(const std::string& name) const;
  std::vector<std::string> names() const;
  // The stages that have settings: the YAML sections a dog or study file may hold.
  std::vector<std::string> sections() const;
  // The stage owning a top-level key (mass_bias_p), or nullptr.
  const StageDecl* owner_of_top_level(const std::string& key) const;
  // A copy with `extra` appended (tests and extensions).
  Registry with(const StageDecl* extra) const;

 private:
  std::vector<const StageDecl*> stages_;
};

// load -> filter -> events -> com -> energetics -> model (-> uncertainty, when asked for).
const Registry& builtin_registry();

}  // namespace quadwalk
