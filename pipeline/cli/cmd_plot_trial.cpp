// `quadwalk plot-trial OUT/dog3/trial_04.h5 [-o STEM]`: Fig. 3 for one trial.

#include <iostream>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/fig3.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"

namespace quadwalk::cli {

void add_plot_trial_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string h5_file;
    std::string stem;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "plot-trial", "Fig. 3 for one trial file: observed vs model energies, accelerations, power");
  sub->add_option("FILE", opt->h5_file, "a trial's HDF5 file")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--out", opt->stem, "output stem (default: beside FILE, <trial>_fig3)");
  sub->callback([opt, &exit_code] {
    std::filesystem::path stem = opt->stem;
    if (stem.empty()) {
      const std::filesystem::path f = opt->h5_file;
      stem = f.parent_path() / (f.stem().string() + "_fig3");
    }
    std::string note;
    std::vector<std::filesystem::path> made;
    try {
      made = plot_trial(opt->h5_file, stem, note);
    } catch (const h5::Error& e) {
      throw ConfigError(opt->h5_file, "FILE",
                        std::string("not a complete quadwalk trial file: ") + e.what());
    }
    for (const auto& p : made) std::cout << p.string() << "\n";
    if (!note.empty()) std::cerr << "quadwalk: " << note << "\n";
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
