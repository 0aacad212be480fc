#include "pipeline/lib/trial_runner.hpp"

#include <algorithm>
#include <map>
#include <new>
#include <optional>

#include "pipeline/lib/chain.hpp"
#include "pipeline/lib/interrupt.hpp"
#include "pipeline/lib/output_file.hpp"
#include "pipeline/lib/registry.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/provenance.hpp"
#include "stages/common/sha256.hpp"
#include "stages/common/version.hpp"
#include "stages/load/file_cache.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

// SHA-256 over the names and bytes of every input file in the trial folder
// (sorted by name; hidden files and outputs excluded): any edit of any input
// makes the whole chain stale.
std::string folder_hash(const fs::path& dir, FileCache& cache) {
  std::vector<fs::path> files;
  std::error_code ec;
  // A lab file given by hand (the Python module's read_trial) is a trial of that one file.
  if (fs::is_regular_file(dir, ec)) files.push_back(dir);
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.empty() || name[0] == '.') continue;
    if (e.path().extension() == kTrialFileExtension) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::string all;
  for (const auto& f : files) {
    all += f.filename().string() + " ";
    try {
      all += cache.sha256(f);
    } catch (const InputError&) {
      all += "unreadable";
    }
    all += "\n";
  }
  return sha256_hex(all);
}

}  // namespace

std::string code_identity() {
  return std::string("quadwalk ") + kQuadwalkVersion + " " + kBuildCommit;
}

std::vector<Provenance> expected_provenance(const fs::path& trial_dir, const DogConfig& dog,
                                            FileCache& files) {
  const Registry& registry = dog.params.registry();
  std::map<std::string, std::string> hash_of;
  std::vector<Provenance> out;
  for (const StageDecl* s : registry.stages()) {
    if (!s->is_enabled(dog.params.at(s->name))) continue;  // off: no group, not in the run hash
    // What the stage's result depends on: the code that computes it, the trial's files (for
    // the reader), the results of the stages it reads, its settings and the dog facts it uses.
    std::string upstream = code_identity() + "\n";
    if (s->reads_trial_files) upstream += "files " + folder_hash(trial_dir, files) + "\n";
    for (const auto& r : s->reads) upstream += r + " " + hash_of.at(r) + "\n";
    const std::string config = dog.params.section_text(s->name) + dog.canonical(s->reads_dog);
    out.push_back(make_provenance(s->name, s->version, config, upstream));
    hash_of[s->name] = out.back().input_hash;
  }
  return out;
}

namespace {

// The stored group of `stage` is fresh when its input_hash is the expected one.
bool group_fresh(const h5::File& file, const Provenance& expected) {
  if (!file.has(expected.stage)) return false;
  const h5::Group g = file.open_group(expected.stage);
  return h5::has_attr(g, "input_hash") && h5::attr_string(g, "input_hash") == expected.input_hash;
}

// When the file's stored run_hash is `run_hash` (run_hash_of(expected)), `run` becomes the run
// the file stands for (its summary row and /uncertainty stamp, every stage reused) and true is
// returned; else `run` is left as it was.
bool stored_run_if_current(const h5::File& file, const std::vector<Provenance>& expected,
                           const std::string& run_hash, TrialRun& run) {
  const h5::Group& root = file;
  if (!h5::has_attr(root, "run_hash") || h5::attr_string(root, "run_hash") != run_hash) {
    return false;
  }
  run.summary = summary_from_json(nlohmann::json::parse(h5::attr_string(root, "summary_json")));
  run.up_to_date = true;
  run.uncertainty = uncertainty_stamp(file);
  for (const auto& p : expected) run.reused.push_back(p.stage);
  return true;
}

// The row of a failed trial: its names and the reason, no numbers.
TrialSummary failed_row(const TrialSummary& s, const std::string& status) {
  TrialSummary failed;
  failed.dog = s.dog;
  failed.trial = s.trial;
  failed.status = status;
  return failed;
}

}  // namespace

std::string run_hash_of(const std::vector<Provenance>& expected) {
  std::string all;
  for (const auto& p : expected) all += p.stage + " " + p.input_hash + "\n";
  return sha256_hex(all);
}

h5::File start_trial_file(const fs::path& h5_file, const DogConfig& dog, const std::string& trial,
                          const fs::path& trial_dir) {
  h5::File file = h5::create_in_memory(h5_file.string());
  h5::Group& root = file;
  h5::set_attr(root, "quadwalk_version", std::string(kQuadwalkVersion));
  h5::set_attr(root, "build_commit", std::string(kBuildCommit));
  h5::set_attr(root, "dog", dog.id);
  h5::set_attr(root, "dog_file", dog.file.string());
  h5::set_attr(root, "breed", dog.breed);
  h5::set_attr(root, "sex", dog.sex);
  h5::set_attr(root, "exclude_from_fig4", static_cast<long>(dog.exclude_from_fig4 ? 1 : 0));
  h5::set_attr(root, "trial", trial);
  h5::set_attr(root, "trial_dir", trial_dir.string());
  h5::set_attr(root, "mass_kg", dog.mass_kg);
  h5::set_attr(root, "hindlimb_m", dog.hindlimb_m);
  h5::set_attr(root, "back_m", dog.back_m);
  h5::set_attr(root, "forelimb_m", dog.forelimb_m);
  return file;
}

void write_stage_group(h5::File& file, const StageDecl& stage, const std::any& output,
                       const Provenance& provenance) {
  h5::Group g = file.create_group(stage.name);
  stage.write(g, output);
  write_provenance(g, provenance);
}

void finish_trial_file(h5::File& file, const fs::path& h5_file, const TrialSummary& summary,
                       const Registry& registry, const std::string& run_hash) {
  h5::set_attr(file, "status", summary.status);
  h5::set_attr(file, "summary_json", summary_json(summary, registry).dump());
  h5::set_attr(file, "run_hash", run_hash);
  const std::string_view image = h5::close_to_image(file);
  OutputFile out(h5_file);
  out.write(image);
  out.commit();
}

void write_trial_file(const fs::path& h5_file, const DogConfig& dog, const std::string& trial,
                      const fs::path& trial_dir, const std::vector<Provenance>& provenance,
                      const std::string& run_hash, const StageData& data,
                      const TrialSummary& summary) {
  const Registry& registry = dog.params.registry();
  h5::File file = start_trial_file(h5_file, dog, trial, trial_dir);
  for (const StageDecl* stage : registry.stages()) {
    if (!data.has(stage->name)) continue;
    const auto p = std::find_if(provenance.begin(), provenance.end(),
                                [&](const Provenance& x) { return x.stage == stage->name; });
    if (p == provenance.end()) {
      throw std::logic_error("write_trial_file: no provenance for stage " + stage->name);
    }
    write_stage_group(file, *stage, data.at(stage->name), *p);
  }
  finish_trial_file(file, h5_file, summary, registry, run_hash);
}

std::string trial_name(const fs::path& trial_dir) {
  fs::path p = trial_dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

fs::path trial_file(const fs::path& dog_dir, const std::string& trial) {
  return dog_dir / (trial + kTrialFileExtension);
}

fs::path study_trial_file(const fs::path& out_dir, const std::string& dog,
                          const std::string& trial) {
  return trial_file(out_dir / dog, trial);
}

TrialSummary read_trial_summary(const fs::path& h5_file) {
  const h5::File f = h5::open_read(h5_file.string());
  return summary_from_json(nlohmann::json::parse(h5::attr_string(f, "summary_json")));
}

TrialRun process_trial(const fs::path& trial_dir, const DogConfig& dog, const fs::path& out_dir,
                       const TrialOptions& options) {
  TrialRun run;
  TrialSummary& s = run.summary;
  s.dog = dog.id;
  s.trial = trial_name(trial_dir);
  const Registry& registry = dog.params.registry();
  // The configuration and the command line refuse such names; a caller that did not check
  // still cannot write outside out_dir.
  for (const std::string* name : {&s.dog, &s.trial}) {
    const std::string why = unsafe_name_reason(*name);
    if (!why.empty()) {
      s.status = "failed: '" + printable_name(*name) + "' is no safe dog or trial name: " + why;
      return run;
    }
  }

  throw_if_interrupted();
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  run.h5_file = trial_file(out_dir, s.trial);
  FileCache files;  // each input read and hashed once, for the provenance and the loader
  const std::vector<Provenance> expected = expected_provenance(trial_dir, dog, files);
  const std::string run_hash = run_hash_of(expected);

  // What the existing file already holds.
  std::optional<h5::File> old;
  std::vector<bool> fresh(expected.size(), false);
  if (!options.force && fs::exists(run.h5_file, ec)) {
    try {
      old.emplace(h5::open_read(run.h5_file.string()));
      if (stored_run_if_current(*old, expected, run_hash, run)) return run;
      for (std::size_t i = 0; i < expected.size(); ++i) fresh[i] = group_fresh(*old, expected[i]);
    } catch (const h5::Error&) {
      old.reset();  // unreadable: recompute everything
      fresh.assign(expected.size(), false);
    } catch (const nlohmann::json::exception&) {
      fresh.assign(expected.size(), false);
    }
  }

  // Built in memory and written out whole at the end: a full disk fails one checked write
  // (with the OS reason), never HDF5 half-way through the file.
  std::optional<h5::File> file;
  try {
    file.emplace(start_trial_file(run.h5_file, dog, s.trial, trial_dir));
  } catch (const h5::Error& e) {
    s.status = "failed: cannot create " + run.h5_file.string() + " in memory: " + e.what();
    return run;
  }

  StageContext context;
  context.dog = &dog;
  context.trial_dir = trial_dir;
  context.config_file = dog.file.string();
  context.files = &files;
  StageData data;
  // A failure of the machine rather than of the trial's data (HDF5, memory, the disk): reported
  // for this run only, never stored as the trial's result, so the next run tries again.
  bool cacheable = true;
  try {
    // Fresh groups: copied as they are, their outputs read back for the stages after them.
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (!fresh[i] || !old) continue;
      throw_if_interrupted();
      const StageDecl& stage = *registry.find(expected[i].stage);
      if (H5Ocopy(old->id(), stage.name.c_str(), file->id(), stage.name.c_str(), H5P_DEFAULT,
                  H5P_DEFAULT) < 0) {
        throw h5::Error("cannot copy the group /" + stage.name + " of " + old->where());
      }
      data.put(stage.name, stage.read(old->open_group(stage.name)));
      run.reused.push_back(stage.name);
    }
    // The others computed, each written to its group with the provenance expected for it.
    std::map<std::string, const Provenance*> provenance_of;
    for (const auto& p : expected) provenance_of[p.stage] = &p;
    run_chain(
        registry, dog.params, context, data, [&](const StageDecl& stage, const StageData& outputs) {
          write_stage_group(*file, stage, outputs.at(stage.name), *provenance_of.at(stage.name));
          run.recomputed.push_back(stage.name);
        });
    fill_summary(s, registry, data);
  } catch (const InputError& e) {
    s.status = std::string("failed: ") + e.what();
  } catch (const ConfigError& e) {
    s.status = std::string("failed: configuration: ") + e.what();
  } catch (const NumericsError& e) {
    s.status = std::string("failed: ") + e.what();
  } catch (const h5::Error& e) {
    s.status = std::string("failed: HDF5: ") + e.what();
    cacheable = false;
  } catch (const std::bad_alloc&) {
    s.status = "failed: out of memory";
    cacheable = false;
  } catch (const std::exception& e) {
    s.status = std::string("failed: ") + e.what();
  }
  // What the completed stages found, also when a later one failed.
  for (auto& w : chain_warnings(registry, data)) run.log.push_back(std::move(w));
  // A failed trial reports no numbers: a partial row would be mistaken for a result.
  if (!s.ok()) s = failed_row(s, s.status);
  old.reset();
  if (!cacheable) return run;  // nothing written: the existing file (if any) is left as it was
  throw_if_interrupted();
  try {
    const UncertaintyStamp stamp = uncertainty_stamp(*file);  // what the file will hold
    finish_trial_file(*file, run.h5_file, s, registry, run_hash);
    file.reset();
    run.uncertainty = stamp;
  } catch (const h5::Error& e) {
    s = failed_row(s, "failed: HDF5: cannot make " + run.h5_file.string() + ": " + e.what());
  } catch (const OutputError& e) {
    // Reported, not stored: the next run recomputes this trial once the cause is gone.
    s = failed_row(s, std::string("failed: ") + e.what());
  }
  return run;
}

std::optional<TrialRun> up_to_date_run(const fs::path& trial_dir, const DogConfig& dog,
                                       const fs::path& out_dir) {
  TrialRun run;
  run.summary.dog = dog.id;
  run.summary.trial = trial_name(trial_dir);
  for (const std::string* name : {&run.summary.dog, &run.summary.trial}) {
    if (!unsafe_name_reason(*name).empty()) return std::nullopt;  // process_trial says why
  }
  run.h5_file = trial_file(out_dir, run.summary.trial);
  std::error_code ec;
  if (!fs::is_regular_file(run.h5_file, ec)) return std::nullopt;
  // Any fault (an input gone, the file unreadable) is process_trial's to report.
  try {
    FileCache files;
    const std::vector<Provenance> expected = expected_provenance(trial_dir, dog, files);
    const h5::File old = h5::open_read(run.h5_file.string());
    if (stored_run_if_current(old, expected, run_hash_of(expected), run)) return run;
  } catch (const std::exception&) {  // h5::Error among them
  }
  return std::nullopt;
}

}  // namespace quadwalk
