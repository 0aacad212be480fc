// `quadwalk run CONFIG.yaml [-o OUT] [-j N] [--force] [--shard K/N] [--uncertainty DRAWS]
// [--wait] [-q|-v]`:
// every trial of a study (or of one dog file) through every stage, then the
// study stages (pipeline/lib/study_stages.hpp): the summaries under OUT/summary/, each
// rebuilt only when what it reads changed.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/output_file.hpp"
#include "pipeline/lib/study_record.hpp"
#include "pipeline/lib/study_stages.hpp"
#include "stages/common/errors.hpp"
#include "stages/uncertainty/params.hpp"

namespace quadwalk::cli {
namespace {

std::string clock_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%d:%04.1f", static_cast<int>(s) / 60,
                s - 60 * (static_cast<int>(s) / 60));
  return buf;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out.empty() ? "-" : out;
}

}  // namespace

RunLock lock_out_dir(const std::filesystem::path& out, const std::string& command, bool wait,
                     bool quiet) {
  RunLock::Options lo;
  lo.wait = wait;
  lo.on_wait = [&](const LockHolder& h) {
    std::cerr << "quadwalk: waiting for " << (out / kRunLockFile).string() << ", held by "
              << describe(h) << "\n";
  };
  RunLock lock = RunLock::acquire(out, command, lo);
  // A process killed while it took the lock (or wrote the study record) leaves its temporary in
  // OUT itself, where no trial or summary folder's clean-up looks: removed here, under the lock.
  remove_stale_temporaries(out);
  if (lock.taken_over() && !quiet) {
    std::cerr << "quadwalk: took over " << lock.file().string() << " from "
              << describe(*lock.taken_over()) << " (that process is gone)\n";
  }
  return lock;
}

void add_run_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string config;
    std::string out_dir = "out";
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool force = false;
    std::string shard;
    bool quiet = false;
    bool verbose = false;
    bool no_figures = false;
    bool wait = false;
    long uncertainty = -1;  // -1: as the configuration says
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "run", "Run every trial of a study file (or a dog file) through every stage; summaries");
  sub->add_option("CONFIG", opt->config, "study or dog YAML file")->required();
  sub->add_option("-o,--out", opt->out_dir, "output folder (OUT/<dog>/<trial>.h5, OUT/summary/)")
      ->capture_default_str();
  sub->add_option("-j,--jobs", opt->jobs, "trials processed in parallel (default: cores)")
      ->check(CLI::Validator(
          [](const std::string& v) {
            char* end = nullptr;
            const long n = std::strtol(v.c_str(), &end, 10);
            return end != v.c_str() && *end == 0 && n >= 1
                       ? std::string()
                       : "expected a whole number of trials at once, at least 1, got '" + v + "'";
          },
          "N>=1"));
  sub->add_flag("--force", opt->force,
                "recompute every stage, even fresh ones, and rebuild every summary");
  sub->add_option("--shard", opt->shard,
                  "K/N: process only the K-th of N deterministic slices of the trials "
                  "(then `quadwalk summarize OUT`)");
  CLI::Option* quiet = sub->add_flag("-q,--quiet", opt->quiet, "print only failures and errors");
  sub->add_flag("-v,--verbose", opt->verbose, "print the stages recomputed and reused per trial")
      ->excludes(quiet);
  sub->add_flag("--no-figures", opt->no_figures,
                "write the summary tables and figure data but draw no figure (no gnuplot)");
  sub->add_flag("--wait", opt->wait,
                "when another run holds OUT's lock, wait for it (default: exit with status 3)");
  sub->add_option("--uncertainty", opt->uncertainty,
                  "Monte Carlo draws per trial for every dog (0: off), in place of the "
                  "configuration's uncertainty.draws (docs/stages/uncertainty.md)")
      ->check(CLI::Range(0L, 100000L));
  sub->callback([opt, &exit_code] {
    int shard_k = 1, shard_n = 1;
    if (!opt->shard.empty()) {
      char slash = 0;
      std::istringstream in(opt->shard);
      if (!(in >> shard_k >> slash >> shard_n) || slash != '/' || !in.eof() || shard_n < 1 ||
          shard_k < 1 || shard_k > shard_n) {
        throw ConfigError("", "--shard", "expected K/N with 1 <= K <= N, got '" + opt->shard + "'");
      }
    }
    StudyConfig study = load_run_config(opt->config);
    if (opt->uncertainty >= 0) {
      for (auto& dog : study.dogs) {
        auto& u = dog.params.get<UncertaintyParams>("uncertainty");
        u.requested = opt->uncertainty > 0;
        u.draws = opt->uncertainty;
      }
    }
    std::vector<BatchJob> jobs = study_jobs(study);  // validates every glob before any work
    check_fig3_trials(study, jobs);
    const std::filesystem::path out = opt->out_dir;
    // Shards run side by side by design (no two write the same file, none the summaries);
    // whole runs, which write the summaries, one at a time on an OUT.
    std::optional<RunLock> lock;
    if (shard_n == 1) {
      std::filesystem::create_directories(out);
      lock.emplace(lock_out_dir(out, "quadwalk run " + opt->config + " -o " + out.string(),
                                opt->wait, opt->quiet));
    }
    // Before any trial (a killed run or shard still leaves it): what `summarize OUT` needs.
    write_study_record(out, make_study_record(study, jobs));
    if (shard_n > 1) jobs = shard_of(jobs, shard_k, shard_n);
    // Every folder written into, checked before any work: none may lead outside OUT.
    for (const auto& d : study.dogs) remove_stale_temporaries(output_folder(out, d.id));
    if (shard_n == 1) output_folder(out, "summary");

    const bool tty = ::isatty(STDERR_FILENO) != 0 && !opt->quiet;
    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](std::size_t i, std::size_t done, const TrialRun& r) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string name = r.summary.dog + "/" + r.summary.trial;
      const std::string count =
          "[" + std::to_string(done) + "/" + std::to_string(jobs.size()) + "]";
      if (!r.summary.ok()) {
        std::cerr << (tty ? "\r\033[K" : "") << "quadwalk: " << name << " " << r.summary.status
                  << "\n";
      } else if (opt->verbose) {
        std::cerr << (tty ? "\r\033[K" : "") << "quadwalk: " << count << " " << name << " ok"
                  << (r.up_to_date ? " (up to date)" : "") << "; recomputed " << join(r.recomputed)
                  << "; reused " << join(r.reused) << "\n";
      } else if (!tty && !opt->quiet) {
        std::cerr << "quadwalk: " << count << " " << name << " ok"
                  << (r.up_to_date ? " (up to date)" : "") << "\n";
      }
      // The readers' and stages' warnings, by default (a trial that passed may still need a
      // look); -q keeps only failures.
      if (!opt->quiet) {
        for (const auto& l : r.log) {
          std::cerr << (tty ? "\r\033[K" : "") << "quadwalk:   " << name << ": " << l << "\n";
        }
      }
      if (tty) {
        const double eta =
            elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
        std::cerr << "\r\033[K" << count << " " << name << "  " << clock_text(elapsed)
                  << " elapsed, ETA " << clock_text(eta) << std::flush;
      }
      (void)i;
    };
    BatchOptions bo;
    bo.out_dir = out;
    // More workers than trials would only idle.
    bo.jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(opt->jobs),
                                                     std::max<std::size_t>(1, jobs.size())));
    bo.force = opt->force;
    const BatchResult result = run_batch(jobs, bo, progress);
    bool summaries_failed = false;
    if (tty) std::cerr << "\n";
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!opt->quiet) {
      std::cerr << "quadwalk: " << jobs.size() - static_cast<std::size_t>(result.failed) << " of "
                << jobs.size() << " trials ok, " << result.failed << " failed, in "
                << clock_text(elapsed) << "\n";
    }
    if (shard_n > 1) {
      if (!opt->quiet) {
        std::cerr << "quadwalk: shard " << shard_k << "/" << shard_n
                  << " done; when every shard has finished, run: quadwalk summarize "
                  << out.string() << " --config " << opt->config << "\n";
      }
    } else {
      StudySummary s;
      s.study = study.study;
      for (const auto& d : study.dogs) s.dogs.push_back(dog_info(d));
      for (const auto& r : result.runs) {
        s.trials.push_back(r.summary);
        s.trial_files.push_back(r.h5_file);
        s.uncertainty_stamps.push_back(r.uncertainty);
      }
      s.fig3_trials = study.fig3_trials;
      StudyStageOptions so;
      so.figures = !opt->no_figures;
      so.force = opt->force;
      const StudyStagesResult built = run_study_stages(s, out, so);
      for (const auto& n : built.notes) std::cerr << "quadwalk: " << n << "\n";
      for (const auto& e : built.errors) std::cerr << "quadwalk: error: summary " << e << "\n";
      if (opt->verbose) std::cerr << "quadwalk: " << study_stages_line(built) << "\n";
      if (!opt->quiet || !built.errors.empty()) {
        std::cerr << "quadwalk: summaries in " << (out / "summary").string()
                  << (built.errors.empty() ? "" : " (incomplete: see the errors above)") << "\n";
      }
      if (!built.errors.empty()) summaries_failed = true;
    }
    exit_code = result.failed > 0 || summaries_failed ? 1 : 0;
  });
}

}  // namespace quadwalk::cli
