#pragma once
// Lab files given by hand (`quadwalk convert`, `quadwalk inspect`): which format a file is,
// and a set of files into Raw through the reader registry (reader.hpp). The rule for a trial
// folder is in trial_folder.hpp; both are described in docs/formats.md.

#include <filesystem>
#include <string_view>
#include <vector>

#include "stages/load/file_cache.hpp"
#include "stages/load/raw.hpp"
#include "stages/load/reader.hpp"

namespace quadwalk {

enum class LabFormat { unknown, c3d, qtm_3d, qtm_force, trc, mot, csv };
// "c3d", "qtm-tsv", "trc", "mot", "csv", "unknown" (the names of `inspect`).
const char* lab_format_name(LabFormat f);
// By content first (C3D key bytes, QTM header keys, PathFileType, endheader),
// then by extension (.csv, .c3d).
LabFormat sniff_lab_format(const std::filesystem::path& path, std::string_view bytes);

// Reads one C3D file, or one QTM 3D export with its force exports, or one
// .trc with one .mot (in any order): the reader that claims every file loads them.
// InputError names the file at fault.
Raw load_lab_files(const std::vector<std::filesystem::path>& files, const LoadOptions& options = {},
                   FileCache* cache = nullptr);

}  // namespace quadwalk
