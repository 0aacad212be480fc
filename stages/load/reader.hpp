#pragma once
// The load stage's reader registry. Each input format lives in its own folder,
// stages/load/formats/<name>/, and is one FormatReader: it claims a trial folder (by the files'
// names) or a file given by hand (by its content), and loads the claimed files into Raw
// through the FileCache. The list of readers is declared once, in registry.cpp; adding a
// format is one folder and one line there (docs/stages/load.md).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stages/load/file_cache.hpp"
#include "stages/load/force_plate.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {

// The load stage's settings (its Params: load_stage.cpp declares the configuration keys).
struct LoadOptions {
  ForcePlateParams plates;  // every format's plates (C3D, QTM force exports, OpenSim forces)
  std::vector<std::string> validate() const { return {}; }
};

// A trial folder as the readers see it when claiming: its files, listed on first use, and
// whether a named file is there, asked of the trial's FileCache (no system call for a file
// the provenance already read).
class TrialFolder {
 public:
  TrialFolder(std::filesystem::path dir, const FileCache& cache)
      : dir_(std::move(dir)), cache_(cache) {}
  const std::filesystem::path& dir() const { return dir_; }
  bool has(const std::string& name) const { return cache_.exists(dir_ / name); }
  // The folder's regular files, sorted.
  const std::vector<std::filesystem::path>& files() const;
  // Those whose extension is `ext` (".c3d"), in any case.
  std::vector<std::filesystem::path> files_with_extension(const std::string& ext) const;

 private:
  std::filesystem::path dir_;
  const FileCache& cache_;
  mutable std::optional<std::vector<std::filesystem::path>> files_;
};

struct FormatReader {
  const char* name;   // "plain-text", "c3d", "qtm-tsv", "opensim"
  const char* files;  // what a trial of this format is, for messages ("one .c3d file")
  // The files of the trial folder this reader loads, found by their names; empty when the
  // folder is not this format's. `fallback`: no reader claimed the folder; the first reader
  // then claims it anyway, so that its error names what a trial folder needs.
  std::vector<std::filesystem::path> (*claim_folder)(const TrialFolder& folder, bool fallback);
  // True when one file, by its name and bytes, is this format's.
  bool (*claims_file)(const std::filesystem::path& path, std::string_view bytes);
  // Loads the claimed files into Raw: samples, markers_file, force_file, warnings and each
  // file in sources. InputError names the file at fault.
  Raw (*load)(const std::vector<std::filesystem::path>& files, FileCache& cache,
              const LoadOptions& options);
};

// The readers in order of precedence (the first is the plain-text format, the default).
const std::vector<const FormatReader*>& format_readers();

// Reads `path` through the cache and records it in raw.sources.
const std::string& read_source(Raw& raw, const std::filesystem::path& path, FileCache& cache);

// A file's extension in lower case (".c3d", ".tsv"): lab tools write both cases.
std::string lower_extension(const std::filesystem::path& p);

}  // namespace quadwalk
