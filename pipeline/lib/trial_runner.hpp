#pragma once
// One trial through every stage: load -> filter -> events -> com ->
// energetics (-> model), each stage's result written to its group of the
// trial's HDF5 file. The only place that wires stages together; it owns the
// I/O and turns any fault into the trial's status, so one bad trial never
// stops a batch.
//
// The stages and their order come from the registry the dog's settings were made with
// (dog.params.registry(), normally builtin_registry()).
//
// Incremental: before any work, the input_hash every stage would get is computed from the code
// identity, the trial folder's file hashes, the hashes of the stages it reads, its version and
// its settings (stages/common/provenance.hpp). Stages whose stored hash matches are reused from
// the existing file (copied group, outputs read back through the same layout); the others are
// recomputed, and with them everything that reads them. A file whose run hash matches is left
// untouched.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/summary.hpp"
#include "pipeline/lib/uncertainty_stamp.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/provenance.hpp"

namespace quadwalk {

class FileCache;

struct TrialOptions {
  bool force = false;  // recompute every stage even if the stored results are fresh
};

struct TrialRun {
  TrialSummary summary;
  std::filesystem::path h5_file;        // trial_file(): complete or absent
  bool up_to_date = false;              // nothing recomputed, file untouched
  std::vector<std::string> recomputed;  // stage groups computed in this run
  std::vector<std::string> reused;      // stage groups taken from the existing file
  std::vector<std::string> log;         // warnings and notes, for the caller to print
  // The /uncertainty stamp of h5_file, when this run knows what the file holds (it wrote it, or
  // found it up to date); else nullopt, and whoever needs it reads the file.
  std::optional<UncertaintyStamp> uncertainty;
};

// The trial's name: the last component of its folder.
std::string trial_name(const std::filesystem::path& trial_dir);

// Where a trial's results live: DOG_DIR/<trial>.h5, where a study run's DOG_DIR is OUT/<dog>
// (study_trial_file). The one place that names a trial file; kTrialFileExtension tells a trial
// file from an input in a folder listing.
inline constexpr const char* kTrialFileExtension = ".h5";
std::filesystem::path trial_file(const std::filesystem::path& dog_dir, const std::string& trial);
std::filesystem::path study_trial_file(const std::filesystem::path& out_dir, const std::string& dog,
                                       const std::string& trial);

// What every result depends on besides its inputs and settings: "quadwalk <version> <commit>"
// (stages/common/version.hpp). Part of every stage's input hash, so an upgrade recomputes.
std::string code_identity();

// The provenance every stage group of the dog's registry would get for this trial folder and
// these settings, in pipeline order.
std::vector<Provenance> expected_provenance(const std::filesystem::path& trial_dir,
                                            const DogConfig& dog, FileCache& files);

// Runs the stages on `trial_dir` with the dog's morphology and parameters
// and writes `out_dir/<trial>.h5` atomically (built in memory, written through an OutputFile,
// pipeline/lib/output_file.hpp). Never throws for a fault in the trial's data: the summary's
// status says "failed: <reason>" and the file holds the groups of the stages that completed,
// with the status as a root attribute. A failure of the machine (the disk full or failing,
// HDF5, memory) is reported in the status too but writes no file, so it is never taken for the
// trial's result: the next run computes the trial again. Throws Interrupted
// (pipeline/lib/interrupt.hpp) at a stage boundary after SIGINT or SIGTERM; nothing is left.
TrialRun process_trial(const std::filesystem::path& trial_dir, const DogConfig& dog,
                       const std::filesystem::path& out_dir, const TrialOptions& options = {});

// The run process_trial would report for a trial whose file out_dir/<trial>.h5 is up to date
// (its run hash matches these inputs, settings and code): the stored summary row, nothing
// computed or written. nullopt when there is no such file, it is stale, or anything cannot be
// read (process_trial then computes the trial and reports any fault). What lets a batch whose
// trials are all current start no worker process.
std::optional<TrialRun> up_to_date_run(const std::filesystem::path& trial_dir, const DogConfig& dog,
                                       const std::filesystem::path& out_dir);

// The pieces of a trial file, shared by process_trial and the Python module's to_hdf5 so both
// write the same file. start_trial_file: an in-memory file with the root attributes (dog,
// trial, morphology, versions); write_stage_group: one stage's group with its provenance;
// finish_trial_file: status, summary_json and run_hash, then the file written atomically
// (OutputFile; OutputError, h5::Error).
h5::File start_trial_file(const std::filesystem::path& h5_file, const DogConfig& dog,
                          const std::string& trial, const std::filesystem::path& trial_dir);
void write_stage_group(h5::File& file, const StageDecl& stage, const std::any& output,
                       const Provenance& provenance);
void finish_trial_file(h5::File& file, const std::filesystem::path& h5_file,
                       const TrialSummary& summary, const Registry& registry,
                       const std::string& run_hash);
// The whole file of outputs held in memory (run_chain, or read back): every stage `data`
// holds, each with its entry of `provenance` (by stage name: expected_provenance, or the
// groups' stored provenance), and `run_hash` (run_hash_of(expected_provenance(...)), or the
// file's stored one).
void write_trial_file(const std::filesystem::path& h5_file, const DogConfig& dog,
                      const std::string& trial, const std::filesystem::path& trial_dir,
                      const std::vector<Provenance>& provenance, const std::string& run_hash,
                      const StageData& data, const TrialSummary& summary);
// The file's run_hash: every stage's expected input hash, in order (a file whose run_hash
// matches is up to date).
std::string run_hash_of(const std::vector<Provenance>& expected);

// The summary row stored in a trial file (root attribute summary_json).
TrialSummary read_trial_summary(const std::filesystem::path& h5_file);

}  // namespace quadwalk
