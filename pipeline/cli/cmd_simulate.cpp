// `quadwalk simulate GENERATOR.yaml [-o OUT] [--only DOG/TRIAL]`: writes the
// synthetic trials of a generator file (config/simulate.yaml) as plain-text
// trial folders OUT/<dog>/<trial>/ (grf.csv, markers.csv, trial.yaml with the
// truth). Deterministic: the same bytes on every run (docs/stages/simulate.md).

#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <set>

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

void add_simulate_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string generator_file;
    std::string out_dir = "sample_trials";
    std::string only;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Write synthetic walking-dog trials (plain-text format, with their truth)");
  sub->add_option("GENERATOR", opt->generator_file,
                  "generator settings (e.g. config/simulate.yaml)")
      ->required();
  sub->add_option("-o,--out", opt->out_dir, "folder for <dog>/<trial>/")->capture_default_str();
  sub->add_option("--only", opt->only, "write just this trial, e.g. dog3/trial_01");
  sub->callback([opt, &exit_code] {
    using namespace simulate;
    const fs::path gen = opt->generator_file;
    const StudySimParams study = load_generator_file(gen);
    const std::string provenance = fmt::format("made by quadwalk simulate from {}, seed {}",
                                               gen.filename().string(), study.seed);
    bool found = opt->only.empty();
    std::cout << "dog,trial,direction,V_mps,T_s,phase_pct,theta_hind_deg,froude,duty_hind,shape_q,"
                 "kx,ER,CR\n";
    for (const DogSimParams& d : study.dogs) {
      const DogConfig dog = load_dog_file(gen.parent_path() / d.dog_file);
      const Morph morph{dog.mass_kg, dog.hindlimb_m, dog.forelimb_m, dog.back_m,
                        dog.params.get<ModelStageParams>("model").mass_bias_p};
      const std::vector<TrialSpec> plan = plan_dog(dog.id, morph, d, study, study.seed);
      const fs::path dog_dir = fs::path(opt->out_dir) / dog.id;
      std::set<std::string> names;
      for (const TrialSpec& s : plan) {
        names.insert(s.name);
        if (!opt->only.empty() && opt->only != dog.id + "/" + s.name) continue;
        found = true;
        const SimulatedTrial t = synthesize_trial(s);
        const fs::path dir = dog_dir / s.name;
        fs::create_directories(dir);
        write_file_atomically(dir / "grf.csv", format_grf_csv(t));
        write_file_atomically(dir / "markers.csv", format_markers_csv(t));
        write_file_atomically(dir / "trial.yaml", format_trial_yaml(t, provenance));
        const Truth& r = t.truth;
        std::cout << fmt::format(
            "{},{},{},{:.4f},{:.4f},{:.2f},{:.2f},{:.4f},{:.3f},{:.4f},{:.3f},{:.4f},{:.4f}\n",
            dog.id, s.name, r.direction > 0 ? "+x" : "-x", r.V_mps, r.T_s, r.phase_pct,
            r.theta_hind_deg, r.froude, r.duty_hind, r.shape_q, r.kx, r.ER, r.CR);
      }
      // A full run leaves no stale trial folder of an earlier plan behind.
      if (opt->only.empty() && fs::is_directory(dog_dir)) {
        for (const auto& e : fs::directory_iterator(dog_dir)) {
          const std::string n = e.path().filename().string();
          if (e.is_directory() && n.rfind("trial_", 0) == 0 && !names.count(n))
            fs::remove_all(e.path());
        }
      }
    }
    if (!found) throw ConfigError("", "--only", "no trial " + opt->only + " in " + gen.string());
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
