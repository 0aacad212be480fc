#include "stages/load/trial_folder.hpp"

#include "stages/common/errors.hpp"
#include "stages/load/trial_yaml.hpp"

namespace fs = std::filesystem;

namespace quadwalk {

Raw load_trial_folder(const fs::path& dir, FileCache* files, const LoadOptions& options) {
  FileCache own;
  FileCache& cache = files ? *files : own;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(dir.string(),
                     "trial folder not found (expected a directory holding "
                     "grf.csv and markers.csv)");
  }
  const TrialFolder folder(dir, cache);

  const auto& readers = format_readers();
  const FormatReader* reader = nullptr;
  std::vector<fs::path> claimed;
  for (const FormatReader* r : readers) {
    claimed = r->claim_folder(folder, false);
    if (!claimed.empty()) {
      reader = r;
      break;
    }
  }
  if (!reader) {
    reader = readers.front();
    claimed = reader->claim_folder(folder, true);
  }
  // The names chose the reader; the content must agree (a .tsv that is no QTM export).
  for (const auto& p : claimed) {
    if (cache.exists(p) && !reader->claims_file(p, cache.bytes(p))) {
      throw InputError(p.string(), std::string("not a file of the ") + reader->name +
                                       " format (a trial of it is " + reader->files + ")");
    }
  }
  Raw raw = reader->load(claimed, cache, options);

  const fs::path meta_path = dir / "trial.yaml";
  if (cache.exists(meta_path)) {
    const std::string& meta_text = read_source(raw, meta_path, cache);
    raw.meta = parse_trial_yaml(meta_text, meta_path.string(), raw.warnings);
  }
  return raw;
}

}  // namespace quadwalk
