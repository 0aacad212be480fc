#include "pipeline/lib/params.hpp"

#include <stdexcept>

#include "pipeline/lib/config.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

ParamValue value_of(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) {
    throw ConfigError(file, key, "expected a single value, got a mapping or a list",
                      n.Mark().line + 1, n.Mark().column + 1);
  }
  return {n.Scalar(), file, key, n.Mark().line + 1, n.Mark().column + 1};
}

}  // namespace

ParamSet::ParamSet(const Registry& registry) : registry_(&registry) {
  for (const StageDecl* s : registry.stages()) params_[s->name] = s->default_params();
}

std::any& ParamSet::at(const std::string& stage) {
  const auto it = params_.find(stage);
  if (it == params_.end()) throw std::logic_error("no settings for stage '" + stage + "'");
  return it->second;
}

const std::any& ParamSet::at(const std::string& stage) const {
  const auto it = params_.find(stage);
  if (it == params_.end()) throw std::logic_error("no settings for stage '" + stage + "'");
  return it->second;
}

std::string ParamSet::section_text(const std::string& stage) const {
  const StageDecl* s = registry_->find(stage);
  if (!s) throw std::logic_error("no stage '" + stage + "'");
  std::string out;
  for (const auto& p : s->params) {
    out += (p.top_level ? p.key : stage + "." + p.key) + "=" + p.get(at(stage)) + "\n";
  }
  return out;
}

std::vector<std::string> ParamSet::validate() const {
  std::vector<std::string> out;
  for (const StageDecl* s : registry_->stages()) {
    for (const auto& problem : s->validate(at(s->name))) {
      // Some stages' messages already name their section.
      out.push_back(problem.rfind(s->name + ".", 0) == 0 ? problem : s->name + ": " + problem);
    }
  }
  return out;
}

void ParamSet::apply_section(const std::string& section, const YAML::Node& node,
                             const std::string& file) {
  const StageDecl* s = registry_->find(section);
  if (!s) throw std::logic_error("no stage '" + section + "'");
  if (!node.IsMap()) {
    throw ConfigError(file, section, "expected a mapping of " + section + " settings",
                      node.Mark().line + 1, node.Mark().column + 1);
  }
  std::vector<std::string> names;
  for (const auto& p : s->params) {
    if (!p.top_level) names.push_back(p.key);
  }
  if (s->on_section) s->on_section(at(section));
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const ParamField* field = s->param(name);
    if (!field || field->top_level) {
      throw ConfigError(
          file, section + "." + name,
          "unknown key; did you mean '" + section + "." + closest_key(name, names) + "'?",
          kv.first.Mark().line + 1, kv.first.Mark().column + 1);
    }
    field->set(at(section), value_of(kv.second, file, section + "." + name));
  }
}

bool ParamSet::apply_top_level(const std::string& key, const YAML::Node& value,
                               const std::string& file, const std::string& shown_key) {
  const StageDecl* s = registry_->owner_of_top_level(key);
  if (!s) return false;
  s->param(key)->set(at(s->name), value_of(value, file, shown_key));
  return true;
}

std::vector<std::string> ParamSet::top_level_keys() const {
  std::vector<std::string> out;
  for (const StageDecl* s : registry_->stages()) {
    for (const auto& p : s->params) {
      if (p.top_level) out.push_back(p.key);
    }
  }
  return out;
}

std::vector<ParamRow> param_rows(const Registry& registry) {
  std::vector<ParamRow> rows;
  for (const StageDecl* s : registry.stages()) {
    const std::any defaults = s->default_params();
    for (const auto& p : s->params) {
      rows.push_back({p.top_level ? "" : s->name, s->name, p.key, p.type, p.unit, p.get(defaults),
                      p.range.text(), p.doc});
    }
  }
  return rows;
}

namespace {

// Table cells: a '|' inside one would end it.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string param_reference_markdown(const Registry& registry) {
  std::string out;
  std::string current = "\x01";
  for (const ParamRow& r : param_rows(registry)) {
    const std::string heading =
        r.section.empty() ? "top level (dog file or `defaults:`)" : "`" + r.section + ":`";
    if (heading != current) {
      current = heading;
      const StageDecl* s = registry.find(r.stage);
      out += "\n### " + heading + "\n\n";
      if (!r.section.empty() && s) out += s->doc + " (stage `" + s->name + "`).\n\n";
      out += "| key | type | unit | default | valid | meaning |\n|---|---|---|---|---|---|\n";
    }
    out += "| `" + r.key + "` | " + cell(r.type) + " | " + cell(r.unit) + " | `" + r.default_value +
           "` | " + cell(r.range) + " | " + cell(r.doc) + " |\n";
  }
  return out;
}

std::string layout_reference_markdown(const Registry& registry) {
  std::string out;
  for (const StageDecl* s : registry.stages()) {
    out += "\n### `/" + s->name + "` (stage version " + std::to_string(s->version) + ")\n\n" +
           s->doc + ".\n\n| name | kind | unit | meaning |\n|---|---|---|---|\n";
    for (const auto& item : s->layout) {
      out += "| `" + item.name + "` | " + item.kind + " | " + cell(item.unit) + " | " +
             cell(item.doc) + " |\n";
    }
  }
  return out;
}

}  // namespace quadwalk
