#include "pipeline/lib/registry.hpp"

#include <set>
#include <stdexcept>

#include "pipeline/lib/uncertainty_stage.hpp"
#include "stages/com/com_stage.hpp"
#include "stages/energetics/energetics_stage.hpp"
#include "stages/events/events_stage.hpp"
#include "stages/filter/filter_stage.hpp"
#include "stages/load/load_stage.hpp"
#include "stages/model/model_stage.hpp"

namespace quadwalk {

Registry::Registry(std::vector<const StageDecl*> stages) : stages_(std::move(stages)) {
  std::set<std::string> names, columns, top_level;
  for (const StageDecl* s : stages_) {
    if (!s || s->name.empty()) throw std::logic_error("registry: a stage without a name");
    const std::string& n = s->name;
    for (const auto& r : s->reads) {
      if (!names.count(r)) {
        throw std::logic_error("registry: stage '" + n + "' reads '" + r +
                               "', which is not an earlier stage");
      }
    }
    if (!names.insert(n).second) throw std::logic_error("registry: stage '" + n + "' twice");
    if (!s->compute || !s->write || !s->read || !s->default_params || !s->validate) {
      throw std::logic_error("registry: stage '" + n + "' lacks compute, layout or params");
    }
    for (const auto& c : s->columns) {
      if (!columns.insert(c.name).second) {
        throw std::logic_error("registry: summary column '" + c.name + "' declared twice");
      }
    }
    std::set<std::string> keys;
    for (const auto& p : s->params) {
      if (!p.set || !p.get) throw std::logic_error("registry: " + n + "." + p.key + " unbound");
      if (!keys.insert(p.key).second) {
        throw std::logic_error("registry: " + n + "." + p.key + " declared twice");
      }
      if (p.top_level && !top_level.insert(p.key).second) {
        throw std::logic_error("registry: top-level key '" + p.key + "' declared twice");
      }
    }
    (void)Subject{}.canonical(s->reads_dog);  // throws for a field Subject does not have
  }
}

const StageDecl* Registry::find(const std::string& name) const {
  for (const StageDecl* s : stages_) {
    if (s->name == name) return s;
  }
  return nullptr;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const StageDecl* s : stages_) out.push_back(s->name);
  return out;
}

std::vector<std::string> Registry::sections() const {
  std::vector<std::string> out;
  for (const StageDecl* s : stages_) {
    for (const auto& p : s->params) {
      if (!p.top_level) {
        out.push_back(s->name);
        break;
      }
    }
  }
  return out;
}

const StageDecl* Registry::owner_of_top_level(const std::string& key) const {
  for (const StageDecl* s : stages_) {
    for (const auto& p : s->params) {
      if (p.top_level && p.key == key) return s;
    }
  }
  return nullptr;
}

Registry Registry::with(const StageDecl* extra) const {
  std::vector<const StageDecl*> s = stages_;
  s.push_back(extra);
  return Registry(std::move(s));
}

const Registry& builtin_registry() {
  // The pipeline, in order: one line per stage.
  static const Registry r({
      &load_stage(), &filter_stage(), &events_stage(), &com_stage(), &energetics_stage(),
      &model_stage(),
      &uncertainty_stage(),  // optional: only with an uncertainty: section (off by default)
  });
  return r;
}

}  // namespace quadwalk
