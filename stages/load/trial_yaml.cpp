#include "stages/load/trial_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include "stages/common/errors.hpp"

namespace quadwalk {

TrialMeta parse_trial_yaml(std::string_view text, const std::string& file,
                           std::vector<std::string>& warnings) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(file, "not valid YAML: " + e.msg, e.mark.line + 1, e.mark.column + 1);
  }
  TrialMeta meta;
  if (!root || root.IsNull()) return meta;
  if (!root.IsMap()) {
    throw InputError(file, "expected a mapping of keys (dog, speed_label, notes, truth)",
                     root.Mark().line + 1);
  }
  for (const auto& kv : root) {
    const long line = kv.first.Mark().line + 1;
    // A complex or empty key (`? [a, b]`, `: x`) is no key of ours; as<std::string>() would
    // throw yaml-cpp's BadConversion, which names neither the file nor the line (fuzz finding).
    if (!kv.first.IsScalar()) {
      throw InputError(file, "expected a plain text key (dog, speed_label, notes, truth)", line,
                       kv.first.Mark().column + 1);
    }
    const std::string key = kv.first.Scalar();
    auto scalar = [&](std::string& out) {
      if (!kv.second.IsScalar()) {
        throw InputError(file, "expected a text value", line, kv.first.Mark().column + 1, key);
      }
      out = kv.second.as<std::string>();
    };
    if (key == "dog") {
      scalar(meta.dog);
    } else if (key == "speed_label") {
      scalar(meta.speed_label);
    } else if (key == "notes") {
      scalar(meta.notes);
    } else if (key == "truth") {
      // Written by synthetic generators for tests; processing never reads it.
    } else {
      warnings.push_back(file + ":" + std::to_string(line) + ": unknown key '" + key +
                         "' ignored (known: dog, speed_label, notes, truth)");
    }
  }
  return meta;
}

}  // namespace quadwalk
