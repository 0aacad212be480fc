#pragma once
// One subcommand per file in pipeline/cli/. Each add_*_command() registers its
// subcommand on the app; the subcommand's callback stores the process exit
// status in `exit_code` (0 ok, 1 some trial failed, 2 bad command line or
// configuration, 3 the output folder in use by another run; see docs/spec/interface.md).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include "pipeline/lib/run_lock.hpp"

namespace quadwalk::cli {

void add_trial_command(CLI::App& app, int& exit_code);
void add_inspect_command(CLI::App& app, int& exit_code);
void add_convert_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);
void add_summarize_command(CLI::App& app, int& exit_code);
void add_plot_trial_command(CLI::App& app, int& exit_code);
void add_model_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_limit_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);
void add_params_command(CLI::App& app, int& exit_code);
void add_slurm_command(CLI::App& app, int& exit_code);

// OUT's lock for a command that writes OUT's summaries (`run` without --shard, `summarize`):
// waits for it with `wait` (saying so once on stderr), else throws LockBusy; says when it took
// over a dead process's lock (unless quiet). Defined in cmd_run.cpp.
RunLock lock_out_dir(const std::filesystem::path& out, const std::string& command, bool wait,
                     bool quiet);

}  // namespace quadwalk::cli
