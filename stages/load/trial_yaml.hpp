#pragma once
// trial.yaml, read for every format: dog, speed_label, notes, and truth (the synthetic trials'
// generator values: parsed with the rest of the file, as YAML, and ignored by processing).

#include <string>
#include <string_view>
#include <vector>

#include "stages/load/raw.hpp"

namespace quadwalk {

// Unknown keys are reported as warnings, not errors: the file is free-form metadata. A YAML
// fault anywhere (inside `truth:` too) is an InputError naming the file, line and column.
TrialMeta parse_trial_yaml(std::string_view text, const std::string& file,
                           std::vector<std::string>& warnings);

}  // namespace quadwalk
