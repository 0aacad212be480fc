#pragma once
// One trial through every stage: load -> filter -> events -> com ->
// energetics (-> model), each stage's result written to its group of the
// trial's HDF5 file. The only place that wires stages together; it owns the
// I/O and turns any fault into the trial's status, so one bad trial never
// stops a batch.

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/summary.hpp"

namespace quadwalk {

struct TrialRun {
  TrialSummary summary;
  std::filesystem::path h5_file;   // OUT/<trial>.h5, complete or absent
  std::vector<std::string> log;    // warnings and notes, for the caller to print
};

// The trial's name: the last component of its folder.
std::string trial_name(const std::filesystem::path& trial_dir);

// Runs every stage on `trial_dir` with the dog's morphology and parameters
// and writes `out_dir/<trial>.h5` atomically (temporary file, then rename).
// Never throws for a fault in the trial's data: the summary's status says
// "failed: <reason>" and the file holds the groups of the stages that
// completed, with the status as a root attribute.
TrialRun process_trial(const std::filesystem::path& trial_dir, const DogConfig& dog,
                       const std::filesystem::path& out_dir);

}  // namespace quadwalk
