#pragma once
// `--lab-up AXIS` of `inspect` and `convert`: the load stage's lab_up setting (raw.lab_up in a
// configuration file) for lab files given by hand. Its values are the setting's own.

#include <CLI/CLI.hpp>

#include <string>

#include "stages/common/errors.hpp"
#include "stages/load/force_plate.hpp"

namespace quadwalk::cli {

inline void add_lab_up_option(CLI::App* sub, std::string& value) {
  std::string names;
  for (const auto& n : lab_up_names()) names += (names.empty() ? "" : ", ") + n;
  sub->add_option("--lab-up", value,
                  "the lab axis pointing up in the files: " + names +
                      " (auto: from the force plates' normals; write --lab-up=-y for a sign)")
      ->check(CLI::IsMember(lab_up_names()));
}

// ForcePlateParams with the option's lab_up (a value CLI11 has already checked).
inline ForcePlateParams lab_up_params(const std::string& value) {
  ForcePlateParams p;
  if (const auto up = parse_lab_up(value)) p.lab_up = *up;
  return p;
}

}  // namespace quadwalk::cli
