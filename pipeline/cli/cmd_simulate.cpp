// `quadwalk simulate GENERATOR.yaml -o OUT [--only DOG/TRIAL] [--overwrite]`: writes the
// synthetic trials of a generator file (config/simulate.yaml) as plain-text trial folders
// OUT/<dog>/<trial>/ (grf.csv, markers.csv, trial.yaml with the truth). Deterministic: the same
// bytes on every run (docs/stages/simulate.md).
//
// It never deletes or overwrites what it did not make: OUT must be new or empty, or, with
// --overwrite, every trial folder it writes must be one it made before, which it knows by the
// marker file it leaves in each (kMarker). Everything is checked before the first byte is
// written, so a refusal changes nothing.

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/config.hpp"
#include "pipeline/lib/output_file.hpp"
#include "stages/common/errors.hpp"
#include "stages/model/model_stage.hpp"
#include "stages/simulate/simulate.hpp"
#include "stages/simulate/simulate_yaml.hpp"
#include "stages/simulate/text.hpp"

namespace fs = std::filesystem;

namespace quadwalk::cli {

namespace {

// In each trial folder simulate made: what made it and the files that are its. Hidden, so that
// neither the readers nor the trial's input hash see it.
constexpr const char* kMarker = ".quadwalk-simulated";
const std::vector<std::string> kTrialFiles = {"grf.csv", "markers.csv", "trial.yaml"};

std::string marker_text(const std::string& provenance) {
  std::string files;
  for (const auto& f : kTrialFiles) files += " " + f;
  return "# " + provenance +
         "\n# --overwrite may replace these files of this folder:\nfiles:" + files + "\n";
}

bool is_marked(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(dir / kMarker, ec));
}

// A path simulate may write at: absent, or a real folder (no link leading elsewhere) it made.
// Returns why not, or "".
std::string refuse_reason(const fs::path& dir, bool trial_folder) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return "";
  if (fs::is_symlink(st)) return dir.string() + " is a symbolic link";
  if (!fs::is_directory(st)) return dir.string() + " exists and is not a folder";
  if (trial_folder && !is_marked(dir)) {
    return dir.string() + " was not made by quadwalk simulate (no " + kMarker + " in it)";
  }
  return "";
}

struct PlannedTrial {
  std::string dog;
  simulate::TrialSpec spec;
  fs::path dir;
};

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string generator_file;
    std::string out_dir;
    std::string only;
    bool overwrite = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Write synthetic walking-dog trials (plain-text format, with their truth)");
  sub->add_option("GENERATOR", opt->generator_file,
                  "generator settings (e.g. config/simulate.yaml)")
      ->required();
  sub->add_option("-o,--out", opt->out_dir, "folder for <dog>/<trial>/ (new or empty)")->required();
  sub->add_option("--only", opt->only, "write just this trial, e.g. dog3/trial_01");
  sub->add_flag("--overwrite", opt->overwrite,
                "OUT may hold trial folders an earlier simulate made: replace those (only)");
  sub->callback([opt, &exit_code] {
    using namespace simulate;
    const fs::path gen = opt->generator_file;
    const fs::path out = opt->out_dir;
    const StudySimParams study = load_generator_file(gen);
    const std::string provenance = fmt::format("made by quadwalk simulate from {}, seed {}",
                                               gen.filename().string(), study.seed);

    std::error_code ec;
    // The folder first (no plan needed), then the whole plan and every trial folder's
    // check, before anything is written.
    if (const std::string why = refuse_reason(out, false); !why.empty()) {
      throw ConfigError("", "-o", "cannot write the trials there: " + why);
    }
    const bool empty = !fs::exists(out, ec) || fs::is_empty(out, ec);
    if (!empty && !opt->overwrite) {
      throw ConfigError("", "-o",
                        "'" + out.string() +
                            "' is not empty; simulate writes into a new or empty folder, or, with "
                            "--overwrite, replaces only the trial folders it made there before");
    }
    std::vector<PlannedTrial> planned;
    std::map<std::string, std::set<std::string>> names;  // per dog: every trial of the plan
    std::vector<std::string> dogs;
    for (const DogSimParams& d : study.dogs) {
      const DogConfig dog = load_dog_file(gen.parent_path() / d.dog_file);
      const Morph morph{dog.mass_kg, dog.hindlimb_m, dog.forelimb_m, dog.back_m,
                        dog.params.get<ModelStageParams>("model").mass_bias_p};
      dogs.push_back(dog.id);
      for (TrialSpec& s : plan_dog(dog.id, morph, d, study, study.seed)) {
        names[dog.id].insert(s.name);
        if (!opt->only.empty() && opt->only != dog.id + "/" + s.name) continue;
        const std::string why = unsafe_name_reason(s.name);
        if (!why.empty()) {
          throw ConfigError(
              gen.string(), "trials",
              "trial name '" + printable_name(s.name) + "' of " + dog.id + ": " + why);
        }
        fs::path dir = out / dog.id / s.name;
        planned.push_back({dog.id, std::move(s), std::move(dir)});
      }
    }
    if (planned.empty()) {
      throw ConfigError("", "--only", "no trial " + opt->only + " in " + gen.string());
    }
    for (const auto& t : planned) {
      const std::vector<std::string> reasons = {refuse_reason(out / t.dog, false),
                                                refuse_reason(t.dir, true)};
      for (const std::string& why : reasons) {
        if (!why.empty()) {
          throw ConfigError(
              "", "--overwrite",
              "will not replace " + t.dir.string() + ": " + why + "; nothing was written");
        }
      }
    }

    std::cout << "dog,trial,direction,V_mps,T_s,phase_pct,theta_hind_deg,froude,duty_hind,shape_q,"
                 "kx,ER,CR\n";
    const std::string marker = marker_text(provenance);
    for (const auto& t : planned) {
      const SimulatedTrial sim = synthesize_trial(t.spec);
      fs::create_directories(t.dir);
      // The marker first: a folder left half-written by a crash is still known as ours.
      write_file_atomically(t.dir / kMarker, marker);
      write_file_atomically(t.dir / "grf.csv", format_grf_csv(sim));
      write_file_atomically(t.dir / "markers.csv", format_markers_csv(sim));
      write_file_atomically(t.dir / "trial.yaml", format_trial_yaml(sim, provenance));
      const Truth& r = sim.truth;
      std::cout << fmt::format(
          "{},{},{},{:.4f},{:.4f},{:.2f},{:.2f},{:.4f},{:.3f},{:.4f},{:.3f},{:.4f},{:.4f}\n", t.dog,
          t.spec.name, r.direction > 0 ? "+x" : "-x", r.V_mps, r.T_s, r.phase_pct, r.theta_hind_deg,
          r.froude, r.duty_hind, r.shape_q, r.kx, r.ER, r.CR);
    }
    // A full run with --overwrite removes the trial folders of an earlier plan that this plan
    // no longer has, when it made them: its own files only, the folder if that empties it.
    if (opt->only.empty() && opt->overwrite) {
      for (const auto& dog : dogs) {
        const fs::path dog_dir = out / dog;
        if (!fs::is_directory(fs::symlink_status(dog_dir, ec))) continue;
        for (const auto& e : fs::directory_iterator(dog_dir, ec)) {
          const std::string n = e.path().filename().string();
          if (names[dog].count(n) || !e.is_directory(ec) || e.is_symlink(ec)) continue;
          if (!is_marked(e.path())) {
            std::cerr << "quadwalk: left " << e.path().string()
                      << " alone: no trial of this plan, and not made by quadwalk simulate\n";
            continue;
          }
          for (const auto& f : kTrialFiles) fs::remove(e.path() / f, ec);
          fs::remove(e.path() / kMarker, ec);
          if (!fs::remove(e.path(), ec)) {
            std::cerr << "quadwalk: left " << e.path().string()
                      << ": no trial of this plan, but it holds files simulate did not make\n";
          }
        }
      }
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
