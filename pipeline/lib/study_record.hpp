#pragma once
// The study a run belongs to, recorded in its output folder (OUT/.quadwalk/study.json) by
// `quadwalk run` (every shard included), so that `quadwalk summarize OUT` knows, without the
// study file being given again, the study's name, its dogs in order, its Fig. 3 list and
// which trial files are the study's: a stray copy of a trial file, or the file of a trial the
// study no longer has, is reported and left out rather than counted (docs/batch.md).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/summaries.hpp"

namespace quadwalk {

struct StudyRecord {
  std::string config_file;               // the run's configuration file (absolute), for the reader
  std::string config_sha256;             // its bytes' hash when the run started
  std::string study;                     // the study's name
  std::vector<DogInfo> dogs;             // in the study's order
  std::vector<std::string> trials;       // "dog/trial" of every trial, in the batch's order
  std::vector<std::string> fig3_trials;  // "dog/trial"
};

// From a loaded study and all its jobs (before --shard).
StudyRecord make_study_record(const StudyConfig& study, const std::vector<BatchJob>& jobs);

// OUT/.quadwalk/study.json (the folder is hidden: it is no dog's).
std::filesystem::path study_record_file(const std::filesystem::path& out_dir);

// Writes the record whole (a temporary file renamed into place). Throws std::runtime_error
// naming the file when it cannot be written.
void write_study_record(const std::filesystem::path& out_dir, const StudyRecord& record);

// The recorded study, or nothing when OUT holds no record. A record that cannot be read is a
// ConfigError naming its file (exit 2): summarize must not guess.
std::optional<StudyRecord> read_study_record(const std::filesystem::path& out_dir);

// What summarize found in OUT: the study's summary (rows in the record's order when there is
// one), a warning for every file left out, and the trials of the study without a file.
struct CollectedStudy {
  StudySummary summary;
  std::vector<std::string> warnings;
  std::vector<std::string> missing;  // "dog/trial" of the study's trials with no readable file
};

// Reads the trial files OUT/<dog>/<trial>.h5. A file is counted only at its own place (the
// dog and trial its root records), so a copy under another name or folder is reported, not
// counted twice; an unreadable or non-HDF5 file is reported and skipped; a file whose names
// are unsafe (unsafe_name_reason) is skipped. With a record: only the study's trials, in its
// order, the dogs as recorded, and a failed row for each study trial with no readable file.
// Without one: every trial file, dogs in folder order, dog facts from the files.
CollectedStudy collect_study(const std::filesystem::path& out_dir, const StudyRecord* record);

}  // namespace quadwalk
