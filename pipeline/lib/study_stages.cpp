#include "pipeline/lib/study_stages.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "pipeline/lib/fig3.hpp"
#include "pipeline/lib/interrupt.hpp"
#include "pipeline/lib/output_file.hpp"
#include "pipeline/lib/plots.hpp"
#include "pipeline/lib/tornado.hpp"
#include "pipeline/lib/uncertainty_summary.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/sha256.hpp"
#include "stages/common/version.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

using Names = std::vector<std::string>;

std::function<Names(const StudyRun&)> fixed(Names names) {
  return [names = std::move(names)](const StudyRun&) { return names; };
}

const Names kFigureSuffixes = {".gp", ".png", ".svg"};

Names figure_files(const std::string& stem) {
  Names out;
  for (const auto& suffix : kFigureSuffixes) out.push_back(stem + suffix);
  return out;
}

// Draws stem.gp/.png/.svg from a gnuplot body, recording what was made.
void draw(StudyBuild& b, const std::string& stem, const std::string& body, int width_px,
          int height_px) {
  std::string note;
  for (const auto& p : render_gnuplot(b.dir / stem, body, width_px, height_px, note)) b.made(p);
  if (!note.empty()) b.note(note);
}

// The run_hash root attribute of a trial file ("" when it has none, "unreadable" when it
// cannot be opened): it changes whenever anything the trial file was computed from changes.
std::string trial_run_hash(const fs::path& file) {
  try {
    const h5::File f = h5::open_read(file.string());
    return h5::has_attr(f, "run_hash") ? h5::attr_string(f, "run_hash") : "";
  } catch (const h5::Error&) {
    return "unreadable";
  }
}

// The figures the report can show: fig4, the Fig. 3 and the tornado stems whose .svg is in `dir`.
std::set<std::string> figures_drawn(const StudyRun& run, const fs::path& dir) {
  std::set<std::string> drawn;
  std::vector<std::string> stems = {"fig4"};
  for (const auto& f : fig3_selection(run.summary)) stems.push_back(f.stem);
  for (const auto& dog : run.tornado_dogs()) stems.push_back(tornado_stem(dog));
  std::error_code ec;
  for (const auto& stem : stems) {
    if (fs::is_regular_file(dir / (stem + ".svg"), ec)) drawn.insert(stem);
  }
  return drawn;
}

std::string section(const std::string& name, const std::string& text) {
  return name + " " + std::to_string(text.size()) + "\n" + text + "\n";
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out.empty() ? "-" : out;
}

// Whether a record (from provenance.json, so of any shape) says this version and hash.
bool recorded_as(const nlohmann::ordered_json& record, int version, const std::string& hash) {
  const auto v = record.find("version");
  const auto h = record.find("input_hash");
  return v != record.end() && v->is_number_integer() && v->get<int>() == version &&
         h != record.end() && h->is_string() && h->get<std::string>() == hash;
}

}  // namespace

std::string study_stages_line(const StudyStagesResult& r) {
  std::string line = "summaries: rebuilt " + join(r.rebuilt) + "; up to date " + join(r.up_to_date);
  if (!r.skipped.empty()) line += "; skipped " + join(r.skipped);
  if (!r.failed.empty()) line += "; failed " + join(r.failed) + " (built again by the next run)";
  return line;
}

const char* study_input_name(StudyInput in) {
  switch (in) {
    case StudyInput::trial_rows:
      return "trial_rows";
    case StudyInput::dogs:
      return "dogs";
    case StudyInput::study_name:
      return "study_name";
    case StudyInput::fig3_trials:
      return "fig3_trials";
    case StudyInput::fig3_trial_files:
      return "fig3_trial_files";
    case StudyInput::figures:
      return "figures";
    case StudyInput::figures_drawn:
      return "figures_drawn";
    case StudyInput::uncertainty:
      return "uncertainty";
  }
  return "?";
}

StudyRun StudyRun::read(const StudySummary& study_summary) {
  const auto& known = study_summary.uncertainty_stamps;
  std::vector<UncertaintyStamp> stamps;
  for (std::size_t i = 0; i < study_summary.trial_files.size(); ++i) {
    stamps.push_back(i < known.size() && known[i]
                         ? *known[i]
                         : read_uncertainty_stamp(study_summary.trial_files[i]));
  }
  return StudyRun(study_summary, std::move(stamps));
}

const UncertaintyStamp& StudyRun::uncertainty_stamp(std::size_t i) const {
  static const UncertaintyStamp none;
  return i < stamps_.size() ? stamps_[i] : none;
}

bool StudyRun::any_uncertainty() const {
  for (std::size_t i = 0; i < summary.trials.size(); ++i) {
    if (summary.trials[i].ok() && !uncertainty_stamp(i).input_hash.empty()) return true;
  }
  return false;
}

std::vector<std::string> StudyRun::tornado_dogs() const {
  std::vector<bool> processing;
  for (std::size_t i = 0; i < summary.trials.size(); ++i) {
    processing.push_back(uncertainty_stamp(i).processing);
  }
  return quadwalk::tornado_dogs(summary, processing);
}

const TrialUncertainties& StudyRun::uncertainties() {
  if (!uncertainties_) {
    // Only the trials that passed: no summary uses another's draws.
    groups_.resize(summary.trials.size());
    TrialUncertainties u(summary.trials.size(), nullptr);
    for (std::size_t i = 0; i < summary.trials.size(); ++i) {
      if (!summary.trials[i].ok() || uncertainty_stamp(i).input_hash.empty()) continue;
      groups_[i] = read_trial_uncertainty(summary.trial_files[i]);
      if (groups_[i]) u[i] = &*groups_[i];
    }
    uncertainties_ = std::move(u);
  }
  return *uncertainties_;
}

const Fig4Texts& StudyRun::fig4_texts() {
  if (!fig4_texts_) fig4_texts_ = quadwalk::fig4_texts(summary, uncertainties());
  return *fig4_texts_;
}

const std::string& StudyRun::trials_csv() const {
  if (!trials_csv_) trials_csv_ = quadwalk::trials_csv(summary);
  return *trials_csv_;
}

void StudyBuild::put(const std::string& name, const std::string& text) {
  throw_if_interrupted();
  write_file_atomically(dir / name, text);  // a summary is never half-written
  written_.push_back(dir / name);
}

void StudyBuild::made(const fs::path& file) {
  written_.push_back(file);
}

void StudyBuild::note(const std::string& text) {
  notes_.push_back(text);
}

const std::vector<StudyStage>& study_stages() {
  static const std::vector<StudyStage> stages = {
      {.name = "trials",
       .version = 1,
       .reads = {StudyInput::trial_rows},
       .outputs = fixed({"trials.csv"}),
       .build = [](StudyBuild& b) { b.put("trials.csv", b.run.trials_csv()); }},
      {.name = "table1",
       // 2: the bootstrap intervals of the means (issue 17); 3: only with the analysis on
       .version = 3,
       .reads = {StudyInput::trial_rows, StudyInput::dogs, StudyInput::uncertainty},
       .outputs = fixed({"table1.csv"}),
       .build =
           [](StudyBuild& b) { b.put("table1.csv", table1_csv(b.study, b.run.uncertainties())); }},
      // fig4_bands.csv only when some trial has draws (docs/stages/uncertainty.md).
      {.name = "fig4_fits",
       // 2: the bootstrap intervals of the fits; 3: their bands (issue 17); 4: the intervals
       // only with the analysis on
       .version = 4,
       .reads = {StudyInput::trial_rows, StudyInput::dogs, StudyInput::uncertainty},
       .outputs =
           [](const StudyRun& r) {
             Names out = {"fig4_fits.csv", "fig4_data.csv", "fig4_caption.txt"};
             if (r.any_uncertainty()) out.push_back("fig4_bands.csv");
             return out;
           },
       .build =
           [](StudyBuild& b) {
             const Fig4Texts& t = b.run.fig4_texts();
             b.put("fig4_fits.csv", t.fits);
             b.put("fig4_data.csv", t.data);
             b.put("fig4_caption.txt", t.caption);
             if (!t.bands.empty()) b.put("fig4_bands.csv", t.bands);
           }},
      // Drawn from what fig4_fits computes: fig4_fits' hash covers the rows, dogs and draws.
      {.name = "fig4",
       .version = 2,  // the fits' confidence bands (issue 17)
       .after = {"fig4_fits"},
       .figure = true,
       .outputs =
           [](const StudyRun& r) {
             return fig4_draws_a_dog(r.summary) ? figure_files("fig4") : Names{};
           },
       .build =
           [](StudyBuild& b) {
             const std::string& body = b.run.fig4_texts().gnuplot_body;
             if (!body.empty()) draw(b, "fig4", body, 900, 560);
           }},
      {.name = "fig3",
       .version = 1,
       .reads = {StudyInput::fig3_trials, StudyInput::fig3_trial_files},
       .figure = true,
       .outputs =
           [](const StudyRun& r) {
             Names out;
             for (const auto& f : fig3_selection(r.summary)) {
               for (const auto& n : figure_files(f.stem)) out.push_back(n);
             }
             return out;
           },
       .build =
           [](StudyBuild& b) {
             for (const auto& f : fig3_selection(b.study)) {
               std::string note;
               for (const auto& p :
                    plot_trial(b.study.trial_files[f.trial], b.dir / f.stem, note)) {
                 b.made(p);
               }
               if (!note.empty()) b.note(note);
             }
           }},
      // The per-trial intervals; no file when no trial has an /uncertainty group.
      {.name = "uncertainty",
       .version = 1,
       .reads = {StudyInput::uncertainty},
       .outputs =
           [](const StudyRun& r) {
             return r.any_uncertainty() ? Names{"uncertainty.csv"} : Names{};
           },
       .build =
           [](StudyBuild& b) {
             if (b.run.any_uncertainty()) {
               b.put("uncertainty.csv", uncertainty_csv(b.study, b.run.uncertainties()));
             }
           }},
      // Per dog with processing variations, its tornado chart and tornado.csv (the numbers);
      // nothing when no dog has them. The groups' hashes cover their settings and variations,
      // and the trials' names which dog each belongs to.
      {.name = "tornado",
       .version = 1,
       .reads = {StudyInput::uncertainty},
       .figure = true,
       .outputs =
           [](const StudyRun& r) {
             const Names dogs = r.tornado_dogs();
             if (dogs.empty()) return Names{};
             Names out = {"tornado.csv"};
             for (const auto& dog : dogs) {
               for (const auto& n : figure_files(tornado_stem(dog))) out.push_back(n);
             }
             return out;
           },
       .build =
           [](StudyBuild& b) {
             const Names dogs = b.run.tornado_dogs();
             if (dogs.empty()) return;
             const TrialUncertainties& u = b.run.uncertainties();
             b.put("tornado.csv", tornado_csv(b.study, u, dogs));
             for (const auto& dog : dogs) {
               draw(b, tornado_stem(dog), tornado_gnuplot_body(b.study, u, dog), 1000, 480);
             }
           }},
      // Embeds Table 1 and Fig. 4's caption, and links to every figure drawn (a placeholder
      // for each one that is not); a tornado section for each dog with processing variations.
      {.name = "report",
       .version = 3,  // 3: the tornado charts (issue 17)
       .reads = {StudyInput::study_name, StudyInput::trial_rows, StudyInput::dogs,
                 StudyInput::fig3_trials, StudyInput::figures, StudyInput::figures_drawn,
                 StudyInput::uncertainty},
       .after = {"table1", "fig4_fits", "tornado"},
       .outputs = fixed({"report.html"}),
       .build =
           [](StudyBuild& b) {
             b.put("report.html", report_html(b.study, b.run.fig4_texts(),
                                              {.figures = b.figures,
                                               .drawn = figures_drawn(b.run, b.dir),
                                               .tornado_dogs = b.run.tornado_dogs()}));
           }},
  };
  return stages;
}

std::string study_stage_input_text(const StudyStage& stage, const StudyRun& run,
                                   const StudyStageOptions& options,
                                   const std::vector<std::string>& after_hashes,
                                   const fs::path& summary_dir) {
  const StudySummary& s = run.summary;
  std::string text =
      section("stage", stage.name) + section("version", std::to_string(stage.version)) +
      section("quadwalk_version", kQuadwalkVersion) + section("build_commit", kBuildCommit);
  for (const StudyInput in : stage.reads) {
    std::string v;
    switch (in) {
      case StudyInput::trial_rows:
        v = run.trials_csv();
        break;
      case StudyInput::dogs: {
        nlohmann::ordered_json dogs = nlohmann::ordered_json::array();
        for (const DogInfo& d : s.dogs) dogs.push_back(dog_info_json(d));
        v = dogs.dump();
        break;
      }
      case StudyInput::study_name:
        v = s.study;
        break;
      case StudyInput::fig3_trials:
        v = nlohmann::json(s.fig3_trials).dump();
        break;
      case StudyInput::fig3_trial_files:
        for (std::size_t i = 0; i < s.trials.size(); ++i) {
          const std::string name = s.trials[i].dog + "/" + s.trials[i].trial;
          bool named = false;
          for (const auto& f : s.fig3_trials) named = named || f == name;
          if (!named) continue;
          v += section("row", summary_csv_row(s.trials[i]));
          v +=
              section("run_hash", i < s.trial_files.size() ? trial_run_hash(s.trial_files[i]) : "");
        }
        break;
      case StudyInput::figures:
        v = options.figures ? "true" : "false";
        break;
      case StudyInput::figures_drawn:
        for (const auto& stem : figures_drawn(run, summary_dir)) v += stem + "\n";
        break;
      case StudyInput::uncertainty:
        // The group's hash chains every result it was computed from; the name and status say
        // which rows the file gets.
        for (std::size_t i = 0; i < s.trials.size() && i < s.trial_files.size(); ++i) {
          v += section(s.trials[i].dog + "/" + s.trials[i].trial + (s.trials[i].ok() ? " ok" : ""),
                       run.uncertainty_stamp(i).input_hash);
        }
        break;
    }
    text += section(study_input_name(in), v);
  }
  for (std::size_t i = 0; i < stage.after.size(); ++i) {
    text += section("after " + stage.after[i], i < after_hashes.size() ? after_hashes[i] : "");
  }
  return text;
}

StudyStagesResult run_study_stages(const StudySummary& s, const fs::path& out_dir,
                                   const StudyStageOptions& options,
                                   const std::vector<StudyStage>& stages) {
  StudyRun run = StudyRun::read(s);
  const fs::path dir = output_folder(out_dir, "summary");
  remove_stale_temporaries(dir);
  const fs::path record_file = dir / kStudyProvenanceFile;

  // The records of the last builds; an unreadable record file means nothing is up to date.
  nlohmann::ordered_json old_records = nlohmann::ordered_json::object();
  if (fs::exists(record_file)) {
    try {
      std::ifstream in(record_file, std::ios::binary);
      const auto j = nlohmann::ordered_json::parse(in);
      if (j.contains("stages") && j["stages"].is_object()) old_records = j["stages"];
    } catch (const nlohmann::json::exception&) {
      old_records = nlohmann::ordered_json::object();
    }
  }

  StudyStagesResult result;
  std::map<std::string, std::string> hashes;
  nlohmann::ordered_json records = nlohmann::ordered_json::object();
  for (const StudyStage& stage : stages) {
    throw_if_interrupted();
    if (hashes.count(stage.name)) {
      throw std::logic_error("study stage '" + stage.name + "' is declared twice");
    }
    std::vector<std::string> after_hashes;
    for (const auto& a : stage.after) {
      const auto it = hashes.find(a);
      if (it == hashes.end()) {
        throw std::logic_error("study stage '" + stage.name + "' comes after '" + a +
                               "', which is not an earlier study stage");
      }
      after_hashes.push_back(it->second);
    }
    const nlohmann::ordered_json* old =
        old_records.contains(stage.name) && old_records[stage.name].is_object()
            ? &old_records[stage.name]
            : nullptr;

    if (stage.figure && !options.figures) {
      // Not built: what exists is the last build's result, so a later stage that comes after
      // this one sees that build's hash. Its inputs are not even gathered (Fig. 3's would
      // open the trials' HDF5 files).
      if (old) records[stage.name] = *old;
      hashes[stage.name] = old && old->contains("input_hash") && (*old)["input_hash"].is_string()
                               ? (*old)["input_hash"].get<std::string>()
                               : std::string();
      result.skipped.push_back(stage.name);
      continue;
    }
    const std::string hash =
        sha256_hex(study_stage_input_text(stage, run, options, after_hashes, dir));
    hashes[stage.name] = hash;
    const std::vector<std::string> outputs = stage.outputs(run);
    bool fresh = !options.force && old && recorded_as(*old, stage.version, hash);
    for (const auto& o : outputs) fresh = fresh && fs::exists(dir / o);
    if (fresh) {
      records[stage.name] = *old;
      result.up_to_date.push_back(stage.name);
      continue;
    }

    result.rebuilt.push_back(stage.name);
    StudyBuild b(run, dir, options.figures);
    bool ok = true;
    try {
      stage.build(b);
    } catch (const std::exception& e) {  // h5::Error too
      ok = false;
      result.errors.push_back(stage.name + ": " + e.what());
    }
    std::set<fs::path> written(b.written().begin(), b.written().end());
    std::string missing;
    for (const auto& o : outputs) {
      if (!written.count(dir / o)) missing += (missing.empty() ? "" : ", ") + o;
    }
    result.written.insert(result.written.end(), b.written().begin(), b.written().end());
    result.notes.insert(result.notes.end(), b.notes().begin(), b.notes().end());
    if (ok && !missing.empty()) {
      ok = false;
      // Without a note (gnuplot not installed: the documented way to have no figures), a
      // file not made is an error.
      if (b.notes().empty()) result.errors.push_back(stage.name + ": did not write " + missing);
    }
    if (!ok) {
      result.failed.push_back(stage.name);
      // What is left of an earlier build no longer matches the inputs: removed, so that no
      // file (the report's figures among them) shows a result this run could not make.
      for (const auto& o : outputs) {
        if (!written.count(dir / o)) {
          std::error_code ec;
          fs::remove(dir / o, ec);
        }
      }
      continue;  // no record: built again next run
    }
    // Files the last build made that this one does not (uncertainty.csv once the analysis is
    // off): removed, so none outlives the inputs it came from. Only plain names of files in
    // the summary folder, whatever the record says.
    const auto old_outputs = old ? old->find("outputs") : nlohmann::ordered_json::const_iterator{};
    if (old && old_outputs != old->end() && old_outputs->is_array()) {
      for (const auto& o : *old_outputs) {
        if (!o.is_string()) continue;
        const std::string name = o.get<std::string>();
        if (name.empty() || name[0] == '.' || name.find('/') != std::string::npos ||
            std::find(outputs.begin(), outputs.end(), name) != outputs.end()) {
          continue;
        }
        std::error_code ec;
        if (fs::is_regular_file(fs::symlink_status(dir / name, ec))) fs::remove(dir / name, ec);
      }
    }
    records[stage.name] = {{"version", stage.version}, {"input_hash", hash}, {"outputs", outputs}};
  }

  if (records != old_records) {
    nlohmann::ordered_json j;
    j["quadwalk_version"] = kQuadwalkVersion;
    j["build_commit"] = kBuildCommit;
    j["stages"] = records;
    try {
      write_file_atomically(record_file, j.dump(2) + "\n");
    } catch (const OutputError& e) {
      // The old record stays: it names the inputs of the files it was written for, so the
      // stages rebuilt now are rebuilt again next run (never trusted unrecorded).
      result.errors.push_back(std::string("provenance: ") + e.what());
    }
  }
  return result;
}

}  // namespace quadwalk
