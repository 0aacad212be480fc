#pragma once
// The load stage's file adapter: reads one trial folder in the plain-text
// format (grf.csv, markers.csv, optional trial.yaml), records each file's
// SHA-256, and builds Raw with the pure parsers of plain_text.hpp.

#include <filesystem>
#include <string>

#include "stages/load/file_cache.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {

// The whole file as bytes; InputError naming the path if it cannot be read.
std::string read_file_bytes(const std::filesystem::path& path);

// `files` (optional) supplies bytes and digests already read for this trial.
Raw load_trial_folder(const std::filesystem::path& dir, FileCache* files = nullptr);

}  // namespace quadwalk
