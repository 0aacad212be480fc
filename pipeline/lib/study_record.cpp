#include "pipeline/lib/study_record.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "pipeline/lib/output_file.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/sha256.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

constexpr int kRecordFormat = 1;

DogInfo dog_from_json(const nlohmann::json& j) {
  DogInfo d;
  d.id = j.at("id").get<std::string>();
  d.breed = j.at("breed").get<std::string>();
  d.sex = j.at("sex").get<std::string>();
  d.mass_kg = j.at("mass_kg").get<double>();
  d.hindlimb_m = j.at("hindlimb_m").get<double>();
  d.back_m = j.at("back_m").get<double>();
  d.forelimb_m = j.at("forelimb_m").get<double>();
  d.exclude_from_fig4 = j.at("exclude_from_fig4").get<bool>();
  return d;
}

std::string file_sha256(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return sha256_hex(buf.str());
}

// What a trial file's root says it is; nullopt (and `why`) when it is no readable trial file.
struct FileIdentity {
  DogInfo dog;
  TrialSummary summary;
};
std::optional<FileIdentity> read_identity(const fs::path& f, std::string& why) {
  try {
    const h5::File file = h5::open_read(f.string());
    const h5::Group& root = file;
    FileIdentity id;
    id.summary = summary_from_json(nlohmann::json::parse(h5::attr_string(root, "summary_json")));
    DogInfo& d = id.dog;
    d.id = h5::attr_string(root, "dog");
    d.breed = h5::attr_string(root, "breed");
    d.sex = h5::attr_string(root, "sex");
    d.mass_kg = h5::attr_double(root, "mass_kg");
    d.hindlimb_m = h5::attr_double(root, "hindlimb_m");
    d.back_m = h5::attr_double(root, "back_m");
    d.forelimb_m = h5::attr_double(root, "forelimb_m");
    d.exclude_from_fig4 = h5::attr_long(root, "exclude_from_fig4") != 0;
    return id;
  } catch (const h5::Error& e) {
    why = std::string("not a readable HDF5 trial file (") + e.what() + ")";
  } catch (const std::exception& e) {
    why = std::string("not a trial file of quadwalk (") + e.what() + ")";
  }
  return std::nullopt;
}

}  // namespace

StudyRecord make_study_record(const StudyConfig& study, const std::vector<BatchJob>& jobs) {
  StudyRecord r;
  std::error_code ec;
  const fs::path abs = fs::absolute(study.file, ec);
  r.config_file = (ec ? study.file : abs).lexically_normal().string();
  r.config_sha256 = file_sha256(study.file);
  r.study = study.study;
  for (const auto& d : study.dogs) r.dogs.push_back(dog_info(d));
  for (const auto& j : jobs) r.trials.push_back(j.dog->id + "/" + trial_name(j.trial_dir));
  r.fig3_trials = study.fig3_trials;
  return r;
}

fs::path study_record_file(const fs::path& out_dir) {
  return out_dir / ".quadwalk" / "study.json";
}

void write_study_record(const fs::path& out_dir, const StudyRecord& record) {
  nlohmann::ordered_json j;
  j["format"] = kRecordFormat;
  j["config_file"] = record.config_file;
  j["config_sha256"] = record.config_sha256;
  j["study"] = record.study;
  j["dogs"] = nlohmann::ordered_json::array();
  for (const auto& d : record.dogs) j["dogs"].push_back(dog_info_json(d));
  j["trials"] = record.trials;
  j["fig3_trials"] = record.fig3_trials;
  const std::string text = j.dump(2) + "\n";

  const fs::path file = study_record_file(out_dir);
  // Its folder made like a dog's: a link planted there that leads outside OUT is refused.
  const fs::path dir = output_folder(out_dir, file.parent_path().filename().string());
  // Written like every other output (a temporary named by host and pid, then renamed: two
  // shards starting together each replace the record whole); a temporary left by a writer
  // killed here is removed by the next run or shard on this host (shards take no lock, so the
  // clean-up is here, not under the run's lock).
  remove_stale_temporaries(dir);
  write_file_atomically(file, text);
}

std::optional<StudyRecord> read_study_record(const fs::path& out_dir) {
  const fs::path file = study_record_file(out_dir);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  if (!in) throw ConfigError(file.string(), "", "cannot read the study record");
  try {
    const nlohmann::json j = nlohmann::json::parse(buf.str());
    if (j.at("format").get<int>() != kRecordFormat) {
      throw ConfigError(file.string(), "format",
                        "a study record of format " + j.at("format").dump() + ", expected " +
                            std::to_string(kRecordFormat) + "; run `quadwalk run` again");
    }
    StudyRecord r;
    r.config_file = j.at("config_file").get<std::string>();
    r.config_sha256 = j.at("config_sha256").get<std::string>();
    r.study = j.at("study").get<std::string>();
    for (const auto& d : j.at("dogs")) r.dogs.push_back(dog_from_json(d));
    r.trials = j.at("trials").get<std::vector<std::string>>();
    r.fig3_trials = j.at("fig3_trials").get<std::vector<std::string>>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file.string(), "",
                      std::string("not a study record of quadwalk run (") + e.what() +
                          "); give the study with --study STUDY.yaml, or run again");
  }
}

CollectedStudy collect_study(const fs::path& out_dir, const StudyRecord* record) {
  CollectedStudy c;
  StudySummary& s = c.summary;
  std::error_code ec;
  std::vector<fs::path> dog_dirs;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string name = e.path().filename().string();
    // Hidden folders (.quadwalk) are nobody's: no dog id starts with '.'.
    if (name == "summary" || !unsafe_name_reason(name).empty()) continue;
    if (e.is_directory(ec) && !e.is_symlink(ec)) dog_dirs.push_back(e.path());
  }
  std::sort(dog_dirs.begin(), dog_dirs.end());

  // The readable files at their own place, by "dog/trial".
  std::map<std::string, std::pair<fs::path, FileIdentity>> found;
  std::vector<std::string> found_order;  // without a record: the rows' order
  for (const auto& dir : dog_dirs) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (e.path().extension() == kTrialFileExtension && e.is_regular_file(ec)) {
        files.push_back(e.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::string why;
      std::optional<FileIdentity> id = read_identity(f, why);
      if (!id) {
        c.warnings.push_back("skipped " + f.string() + ": " + why);
        continue;
      }
      const std::string& dog = id->summary.dog;
      const std::string& trial = id->summary.trial;
      if (!unsafe_name_reason(dog).empty() || !unsafe_name_reason(trial).empty() ||
          dog != id->dog.id) {
        c.warnings.push_back("skipped " + f.string() + ": the dog or trial name it records ('" +
                             printable_name(dog) + "/" + printable_name(trial) +
                             "') is no safe folder name");
        continue;
      }
      const fs::path own = study_trial_file(out_dir, dog, trial);
      if (dir.filename() != dog || f.filename() != own.filename()) {
        c.warnings.push_back("skipped " + f.string() + ": it holds the trial " + dog + "/" + trial +
                             ", whose file is " + own.string() +
                             " (a copy or a renamed file is not counted)");
        continue;
      }
      const std::string key = dog + "/" + trial;  // before *id is moved from
      found_order.push_back(key);
      found.emplace(key, std::make_pair(f, std::move(*id)));
    }
  }

  if (record) {
    s.study = record->study;
    s.dogs = record->dogs;
    s.fig3_trials = record->fig3_trials;
    const std::set<std::string> wanted(record->trials.begin(), record->trials.end());
    for (const auto& name : found_order) {
      if (!wanted.count(name)) {
        c.warnings.push_back("skipped " + found.at(name).first.string() +
                             ": it belongs to no trial of the study '" + record->study + "'");
      }
    }
    std::vector<std::string>& missing = c.missing;
    for (const auto& name : record->trials) {
      const auto it = found.find(name);
      const auto slash = name.find('/');
      if (it == found.end()) {
        missing.push_back(name);
        TrialSummary t;
        t.dog = name.substr(0, slash);
        t.trial = name.substr(slash + 1);
        const fs::path f = study_trial_file(out_dir, t.dog, t.trial);
        t.status = "failed: no readable trial file " + f.string() +
                   " (not run yet, or its shard has not finished)";
        s.trials.push_back(t);
        s.trial_files.push_back(f);
        continue;
      }
      s.trials.push_back(it->second.second.summary);
      s.trial_files.push_back(it->second.first);
    }
    return c;
  }

  for (const auto& name : found_order) {
    const auto& [file, id] = found.at(name);
    // A named copy for the lambda: clang 14 cannot capture a structured binding.
    const std::string& dog_id = id.dog.id;
    if (std::none_of(s.dogs.begin(), s.dogs.end(),
                     [&](const DogInfo& d) { return d.id == dog_id; })) {
      s.dogs.push_back(id.dog);
    }
    s.trials.push_back(id.summary);
    s.trial_files.push_back(file);
  }
  return c;
}

}  // namespace quadwalk
