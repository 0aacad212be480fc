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

#include "pipeline/lib/params.hpp"
#include "stages/common/subject.hpp"

namespace quadwalk {

// A dog: the facts stages read (Subject: id, morphology, marker names) and the rest of its file.
struct DogConfig : Subject {
  std::filesystem::path file;  // the dog file it came from
  std::string breed;
  std::string sex;
  std::string trials;    // glob relative to the dog file
  long trials_line = 0;  // where `trials:` stands, for errors
  bool exclude_from_fig4 = false;
  ParamSet params;  // study defaults overridden by the dog file's sections
};

// Reads and validates one dog file. `defaults` are the stage parameters the dog file's own
// sections (one per stage with settings: filter:, events:, com:, model:) and top-level stage
// keys (mass_bias_p) override; their registry decides which sections exist. Throws ConfigError.
DogConfig load_dog_file(const std::filesystem::path& file, const ParamSet& defaults = ParamSet());
// A dog given inline in a study file (relative paths against the study file).
DogConfig parse_dog(const YAML::Node& root, const std::filesystem::path& file,
                    const ParamSet& defaults);

// The trial folders the dog's `trials:` glob matches, sorted. ConfigError
// naming the file, line and key when the glob is missing or matches no
// folder, when a folder's name is no safe trial name (unsafe_name_reason), or when two
// folders have the same name (day1/trial_01, day2/trial_01: both would write
// OUT/<dog>/trial_01.h5).
std::vector<std::filesystem::path> trial_folders(const DogConfig& dog);

// A study: dog files (or inline dogs) with study-wide defaults.
struct StudyConfig {
  std::filesystem::path file;
  std::string study;  // the study's name
  std::vector<DogConfig> dogs;
  // "dog/trial" names of the example trials drawn as Fig. 3, and the line of each in `file`.
  std::vector<std::string> fig3_trials;
  std::vector<long> fig3_lines;
};

StudyConfig load_study_file(const std::filesystem::path& file,
                            const Registry& registry = builtin_registry());

// A run configuration is a study file when it has a `study` or `dogs` key,
// else a dog file (run as a study of one dog).
StudyConfig load_run_config(const std::filesystem::path& file,
                            const Registry& registry = builtin_registry());

// Dog ids and trial names each become one folder or file name under OUT (OUT/<dog>/<trial>.h5):
// why `name` cannot be one, or "" when it can. Refused: an empty name, '/' or '\\', a leading
// '.' (hidden files, "." and "..") or '-' (read as an option by other tools), control characters,
// and more than kMaxNameBytes bytes.
std::string unsafe_name_reason(const std::string& name);
// The temporary trial file adds ".h5.tmp-<host>-<pid>" to a trial's name; names stay well
// inside the file systems' 255-byte limit.
inline constexpr std::size_t kMaxNameBytes = 128;
// `name` with control characters written as \xNN, for messages.
std::string printable_name(const std::string& name);

// The closest of `candidates` to `word` (edit distance), for "did you mean".
std::string closest_key(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace quadwalk
