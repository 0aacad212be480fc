#pragma once
// Configuration: dog files (and, later, study files) in YAML exactly as
// docs/spec/interface.md shows. Every key has a documented default
// (docs/configuration.md); an unknown key, a wrong type or a missing
// required key is a ConfigError naming the file, the line and the key.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "pipeline/lib/stage_params.hpp"

namespace quadwalk {

struct DogConfig {
  std::filesystem::path file;  // the dog file it came from
  std::string id;
  std::string breed;
  std::string sex;
  double mass_kg = 0.0;
  double hindlimb_m = 0.0;  // floor to hip, standing (L_hind)
  double back_m = 0.0;      // hip to shoulder (B)
  double forelimb_m = 0.0;  // floor to shoulder, standing (L_fore)
  std::string trials;       // glob relative to the dog file
  long trials_line = 0;     // where `trials:` stands, for errors
  // role (trunk, LH, RH, LF, RF) -> marker name in the trial's files
  std::map<std::string, std::string> markers = {
      {"trunk", "trunk"}, {"LH", "LH"}, {"RH", "RH"}, {"LF", "LF"}, {"RF", "RF"}};
  bool exclude_from_fig4 = false;
  StageParams params;  // study defaults overridden by the dog file's sections
};

// Reads and validates one dog file. `defaults` are the stage parameters the
// dog file's own sections (filter:, events:, com:, model:, mass_bias_p)
// override. Throws ConfigError.
DogConfig load_dog_file(const std::filesystem::path& file, const StageParams& defaults = {});
// A dog given inline in a study file (relative paths against the study file).
DogConfig parse_dog(const YAML::Node& root, const std::filesystem::path& file,
                    const StageParams& defaults);

// The trial folders the dog's `trials:` glob matches, sorted. ConfigError
// naming the file, line and key when the glob is missing or matches no
// folder.
std::vector<std::filesystem::path> trial_folders(const DogConfig& dog);

// A study: dog files (or inline dogs) with study-wide defaults.
struct StudyConfig {
  std::filesystem::path file;
  std::string study;  // the study's name
  std::vector<DogConfig> dogs;
  // "dog/trial" names of the example trials drawn as Fig. 3.
  std::vector<std::string> fig3_trials;
};

StudyConfig load_study_file(const std::filesystem::path& file);

// A run configuration is a study file when it has a `study` or `dogs` key,
// else a dog file (run as a study of one dog).
StudyConfig load_run_config(const std::filesystem::path& file);

// The closest of `candidates` to `word` (edit distance), for "did you mean".
std::string closest_key(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace quadwalk
