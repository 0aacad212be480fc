#include "stages/load/lab_files.hpp"

#include <algorithm>
#include <cctype>

#include "stages/common/errors.hpp"
#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/opensim/opensim.hpp"
#include "stages/load/formats/qtm_tsv/qtm_tsv.hpp"
#include "stages/load/reader.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {}  // namespace

const char* lab_format_name(LabFormat f) {
  switch (f) {
    case LabFormat::c3d:
      return "c3d";
    case LabFormat::qtm_3d:
    case LabFormat::qtm_force:
      return "qtm-tsv";
    case LabFormat::trc:
      return "trc";
    case LabFormat::mot:
      return "mot";
    case LabFormat::csv:
      return "csv";
    case LabFormat::unknown:
      break;
  }
  return "unknown";
}

LabFormat sniff_lab_format(const fs::path& path, std::string_view bytes) {
  if (c3d::looks_like_c3d({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()})) {
    return LabFormat::c3d;
  }
  if (qtm::looks_like_qtm_tsv(bytes)) {
    return qtm::is_force_export(bytes) ? LabFormat::qtm_force : LabFormat::qtm_3d;
  }
  if (opensim::looks_like_trc(bytes)) return LabFormat::trc;
  if (opensim::looks_like_mot(bytes)) return LabFormat::mot;
  const std::string e = lower_extension(path);
  if (e == ".csv") return LabFormat::csv;
  if (e == ".c3d") return LabFormat::c3d;  // let the C3D reader say what is wrong
  return LabFormat::unknown;
}

Raw load_lab_files(const std::vector<fs::path>& files, const LoadOptions& options,
                   FileCache* cache) {
  if (files.empty()) throw InputError("", "no input files");
  FileCache own;
  FileCache& c = cache ? *cache : own;
  const auto& readers = format_readers();
  // The first reader that claims each file, by content (or name).
  std::vector<const FormatReader*> claimed;
  for (const auto& p : files) {
    const std::string& bytes = c.bytes(p);
    const auto it = std::find_if(readers.begin(), readers.end(),
                                 [&](const FormatReader* r) { return r->claims_file(p, bytes); });
    if (it == readers.end()) {
      throw InputError(p.string(), "not a C3D, QTM TSV, TRC or MOT file");
    }
    claimed.push_back(*it);
  }
  if (std::all_of(claimed.begin(), claimed.end(),
                  [&](const FormatReader* r) { return r == claimed.front(); })) {
    return claimed.front()->load(files, c, options);
  }
  throw InputError(files.front().string(),
                   "these files do not make one trial: give one .c3d, or one QTM 3D export with "
                   "its force exports, or one .trc with one .mot");
}

}  // namespace quadwalk
