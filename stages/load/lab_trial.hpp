#pragma once
// Lab files into the load stage's Raw: a C3D file, a Qualisys TSV set (3D
// export plus one force export per plate) or an OpenSim .trc/.mot pair.
// Units to SI (mm -> m), forces to the force on the animal in lab axes
// (z up), marker names kept as stored. The rule for picking the reader is in
// docs/formats.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "stages/load/c3d.hpp"
#include "stages/load/c3d_forceplate.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {

enum class LabFormat { unknown, c3d, qtm_3d, qtm_force, trc, mot, csv };
// "c3d", "qtm-tsv", "trc", "mot", "csv", "unknown" (the names of `inspect`).
const char* lab_format_name(LabFormat f);
// By content first (C3D key bytes, QTM header keys, PathFileType, endheader),
// then by extension (.csv).
LabFormat sniff_lab_format(const std::filesystem::path& path, std::string_view bytes);

struct LabLoadOptions {
  c3d::ForcePlateParams plates;  // also the COP threshold for QTM force exports
};

Raw raw_from_c3d(const c3d::C3dFile& f, const c3d::PlateForces& plates);

// Reads one C3D file, or one QTM 3D export with its force exports, or one
// .trc with one .mot (in any order). InputError names the file at fault.
Raw load_lab_files(const std::vector<std::filesystem::path>& files,
                   const LabLoadOptions& options = {});

// The lab files of a trial folder, sorted: the .c3d files, else the QTM .tsv
// files, else the .trc and .mot files (empty when none).
std::vector<std::filesystem::path> find_lab_files(const std::filesystem::path& dir);

}  // namespace quadwalk
