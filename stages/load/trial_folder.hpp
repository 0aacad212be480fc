#pragma once
// The load stage's entry point: one trial folder into Raw. The folder's files are offered to
// the registered readers (reader.hpp) in order; the first that claims them loads them through
// the FileCache; trial.yaml is read in every case (trial_yaml.hpp).

#include <filesystem>

#include "stages/load/file_cache.hpp"
#include "stages/load/raw.hpp"
#include "stages/load/reader.hpp"

namespace quadwalk {

// `files` (optional) supplies bytes and digests already read for this trial.
Raw load_trial_folder(const std::filesystem::path& dir, FileCache* files = nullptr,
                      const LoadOptions& options = {});

}  // namespace quadwalk
