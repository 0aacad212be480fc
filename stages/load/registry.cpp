// The one list of input formats. Each line names a folder stages/load/formats/<name>/ whose
// reader.cpp defines `const FormatReader& <name>_reader()`; the order is the precedence when a
// trial folder holds several formats' files (docs/formats.md).
#define QUADWALK_LOAD_FORMATS(X) \
  X(plain_text)                  \
  X(c3d)                         \
  X(qtm_tsv)                     \
  X(opensim)

#include "stages/load/reader.hpp"

#include <algorithm>
#include <cctype>

namespace quadwalk {

#define QUADWALK_DECLARE_READER(name) const FormatReader& name##_reader();
QUADWALK_LOAD_FORMATS(QUADWALK_DECLARE_READER)
#undef QUADWALK_DECLARE_READER

const std::vector<const FormatReader*>& format_readers() {
#define QUADWALK_LIST_READER(name) &name##_reader(),
  static const std::vector<const FormatReader*> readers = {
      QUADWALK_LOAD_FORMATS(QUADWALK_LIST_READER)};
#undef QUADWALK_LIST_READER
  return readers;
}

const std::vector<std::filesystem::path>& TrialFolder::files() const {
  if (!files_) {
    files_.emplace();
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
      if (e.is_regular_file(ec)) files_->push_back(e.path());
    }
    std::sort(files_->begin(), files_->end());
  }
  return *files_;
}

const std::string& read_source(Raw& raw, const std::filesystem::path& path, FileCache& cache) {
  const std::string& bytes = cache.bytes(path);
  raw.sources.push_back({path.string(), cache.sha256(path)});
  return bytes;
}

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::vector<std::filesystem::path> TrialFolder::files_with_extension(const std::string& ext) const {
  std::vector<std::filesystem::path> out;
  for (const auto& p : files()) {
    if (lower_extension(p) == ext) out.push_back(p);
  }
  return out;
}

}  // namespace quadwalk
