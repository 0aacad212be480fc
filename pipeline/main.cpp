// quadwalk: the single binary. Parses the command line and hands over to one
// subcommand; the only place that turns exceptions into exit statuses.

#include <CLI/CLI.hpp>

#include <csignal>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/interrupt.hpp"
#include "pipeline/lib/run_lock.hpp"
#include "pipeline/lib/config.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/version.hpp"

namespace {

int interrupted(int sig) {
  std::cerr << "quadwalk: interrupted (" << (sig == SIGINT ? "SIGINT" : "SIGTERM")
            << "): stopped; no temporary file is left and nothing half-made is kept\n";
  return quadwalk::interrupted_exit_status(sig);
}

std::vector<const CLI::App*> commands(const CLI::App& app) {
  return app.get_subcommands(std::function<bool(const CLI::App*)>{});
}

// "unknown command 'rn'; did you mean 'run'? (quadwalk help lists the commands)"
std::string unknown_command(const CLI::App& app, const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::App* c : commands(app)) names.push_back(c->get_name());
  return "unknown command '" + quadwalk::printable_name(word) + "'; did you mean '" +
         quadwalk::closest_key(word, names) + "'? (quadwalk help lists the commands)";
}

}  // namespace

int main(int argc, char** argv) {
  quadwalk::install_interrupt_handlers();
  CLI::App app{"quadwalk: forceplate mechanics of quadrupedal walking (Usherwood et al.)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("quadwalk ") + quadwalk::kQuadwalkVersion + " (" +
                                        quadwalk::kBuildCommit + ")");
  int exit_code = 0;
  quadwalk::cli::add_run_command(app, exit_code);
  quadwalk::cli::add_trial_command(app, exit_code);
  quadwalk::cli::add_inspect_command(app, exit_code);
  quadwalk::cli::add_convert_command(app, exit_code);
  quadwalk::cli::add_summarize_command(app, exit_code);
  quadwalk::cli::add_plot_trial_command(app, exit_code);
  quadwalk::cli::add_model_command(app, exit_code);
  quadwalk::cli::add_sweep_command(app, exit_code);
  quadwalk::cli::add_limit_command(app, exit_code);
  quadwalk::cli::add_simulate_command(app, exit_code);
  quadwalk::cli::add_params_command(app, exit_code);
  quadwalk::cli::add_slurm_command(app, exit_code);
  // `quadwalk help [COMMAND]`: the same text as --help.
  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Print this help, or a command's: help COMMAND");
  help->add_option("COMMAND", help_topic, "the command to explain");
  help->callback([&] {
    if (help_topic.empty()) {
      // app.help() would describe the selected subcommand, `help` itself.
      std::cout << app.get_formatter()->make_help(&app, "", CLI::AppFormatMode::Normal);
      return;
    }
    for (const CLI::App* c : commands(app)) {
      if (c->get_name() == help_topic) {
        std::cout << c->help();
        return;
      }
    }
    throw quadwalk::ConfigError("", "help", unknown_command(app, help_topic));
  });
  // An unknown command: say which one was meant (CLI11 alone reports "arguments not expected").
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const CLI::App* c : commands(app)) known = known || c->get_name() == word;
    if (!known) {
      std::cerr << "quadwalk: " << unknown_command(app, word) << "\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const quadwalk::LockBusy& e) {
    // Another run holds the output folder: nothing was done (docs/spec/interface.md).
    std::cerr << "quadwalk: " << e.what() << "\n";
    return 3;
  } catch (const quadwalk::Interrupted& e) {
    return interrupted(e.signal);
  } catch (const quadwalk::ConfigError& e) {
    std::cerr << "quadwalk: configuration error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "quadwalk: " << e.what() << "\n";
    return 1;
  }
  // A signal after the command's last safe point: its work is complete, but it was asked to
  // stop, and says so as a shell expects.
  if (const int sig = quadwalk::interrupt_signal()) return interrupted(sig);
  return exit_code;
}
