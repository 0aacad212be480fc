// `quadwalk model --hind-m L --fore-m L --back-m B --mass-kg M [--p 0.6] --speed-mps V
//  --period-s T --phase-pct PHI [--strategy immediate|after_fore|after_hind] [--steps 125]
//  [--integrator increments|cvode] [--phase-input geometric|timing] [--json] [-o FILE.h5]`:
// one run of the stiff-limbed 4-bar model (docs/stages/model.md).

#include <fmt/core.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/model_commands.hpp"
#include "pipeline/lib/output_file.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/model/model.hpp"
#include "stages/model/model_stage.hpp"

namespace quadwalk::cli {

namespace {

// The series and scalars under /model (units on every dataset).
void write_h5(const std::string& path, const model::ModelOutput& o) {
  try {
    h5::File file = h5::create_in_memory(path);
    std::string image;
    {
      h5::Group g = file.create_group("model");
      // The same layout as a trial file's /model (the compression ratios stay NaN).
      model_stage().write(g, std::any(matched_model(o, o.series)));
    }
    image = h5::close_to_image(file);
    write_file_atomically(path, image);
  } catch (const h5::Error& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
}

}  // namespace

void add_model_command(CLI::App& app, int& exit_code) {
  struct Options {
    ModelRequest r;  // pipeline/lib/model_commands.hpp: checked and run there
    bool json = false;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("model", "One run of the stiff-limbed 4-bar linkage model");
  auto& mo = opt->r.in.morph;
  sub->add_option("--hind-m", mo.hindlimb_m, "hindlimb length L_hind (m)")->required();
  sub->add_option("--fore-m", mo.forelimb_m, "forelimb length L_fore (m)")->required();
  sub->add_option("--back-m", mo.back_m, "back length hip to shoulder B (m)")->required();
  sub->add_option("--mass-kg", mo.mass_kg, "body mass (kg)")->required();
  sub->add_option("--p", mo.p, "COM fraction from hip towards shoulder")->capture_default_str();
  sub->add_option("--speed-mps", opt->r.in.V_mps, "mean horizontal speed V (m/s)")->required();
  sub->add_option("--period-s", opt->r.in.T_s, "stride period T (s)")->required();
  sub->add_option("--phase-pct", opt->r.in.phase_pct, "limb phase (%)")->required();
  sub->add_option("--strategy", opt->r.strategy, "immediate | after_fore | after_hind")
      ->capture_default_str();
  sub->add_option("--steps", opt->r.steps, "increments per theta_hind")->capture_default_str();
  sub->add_option("--integrator", opt->r.integrator, "increments | cvode")->capture_default_str();
  sub->add_option("--phase-input", opt->r.phase_input,
                  "geometric (Eq. 3, the paper) | timing (Eq. 1, solved)")
      ->capture_default_str();
  sub->add_flag("--json", opt->json, "print one JSON object");
  sub->add_option("-o,--out", opt->out, "write the series to this HDF5 file (/model)");
  sub->callback([opt, &exit_code] {
    const model::ModelOutput o = run_model_request(opt->r, cli_flag);
    if (!opt->out.empty()) write_h5(opt->out, o);
    const nlohmann::json j = model_json(o);
    if (opt->json) {
      std::cout << j.dump() << "\n";
    } else {
      for (const auto& [k, v] : j.items()) {
        if (k != "contacts") std::cout << k << " " << v.dump() << "\n";
      }
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
