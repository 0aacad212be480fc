// `quadwalk slurm STUDY.yaml [-o OUT] --tasks N [--partition P] [--time T] [--mem SIZE]
// [--cpus-per-task C] [--account A] [--extra 'SBATCH OPTION']... [--submit]`: a study as a
// Slurm job array. Writes OUT/slurm/array.sbatch (N array tasks, task K running
// `quadwalk run STUDY -o OUT --shard K/N`) and OUT/slurm/summarize.sbatch (`quadwalk summarize
// OUT --study STUDY`, once every task has ended), then prints the two sbatch commands, or with
// --submit runs them and prints the job ids (docs/batch.md, docs/spec/interface.md).

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <regex>
#include <stdexcept>

#include "pipeline/cli/commands.hpp"
#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/output_file.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/version.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace quadwalk::cli {
namespace {

struct SlurmOptions {
  std::string config;
  std::string out_dir = "out";
  int tasks = 0;
  std::string partition, time, mem, account;
  int cpus_per_task = 1;
  std::vector<std::string> extra;
  bool submit = false;
};

// Everything the scripts are made of, checked and absolute.
struct SlurmJob {
  fs::path binary, study, out;
  std::string name;  // job name
  int tasks = 0;
  std::size_t trials = 0;
  std::vector<std::string> array_lines, summary_lines;  // #SBATCH options
};

// A word for bash: as it is when it is plainly safe, else single-quoted.
std::string shell_word(const std::string& s) {
  static const std::regex safe("[A-Za-z0-9_./:=@%+-]+");
  if (!s.empty() && std::regex_match(s, safe)) return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void check(bool ok, const std::string& option, const std::string& expected,
           const std::string& got) {
  if (!ok) throw ConfigError("", option, "expected " + expected + ", got '" + got + "'");
}

// A path written into an #SBATCH line: Slurm splits those at white space and expands '%'
// itself, and does not undo shell quoting.
void check_sbatch_path(const fs::path& p, const std::string& option) {
  static const std::regex plain("[^\\s%'\"\\\\]+");
  check(std::regex_match(p.string(), plain), option,
        "a folder whose absolute path has no white space, quote, backslash or '%' (Slurm's "
        "#SBATCH --output takes it as it is)",
        p.string());
}

// The sbatch options an --extra line may not set: the scripts depend on them.
bool sets_managed_option(const std::string& line) {
  static const std::regex managed("^(--array|-a|--output|-o|--error|-e|--dependency|-d)([= ].*)?$");
  return std::regex_match(line, managed);
}

SlurmJob make_job(const SlurmOptions& o) {
  check(o.tasks >= 1, "--tasks", "a whole number of array tasks >= 1", std::to_string(o.tasks));
  check(o.cpus_per_task >= 1, "--cpus-per-task", "a whole number >= 1",
        std::to_string(o.cpus_per_task));
  // Slurm's time formats: minutes, minutes:seconds, hours:minutes:seconds, days-hours,
  // days-hours:minutes, days-hours:minutes:seconds.
  static const std::regex time_re("\\d+(:\\d+){0,2}|\\d+-\\d+(:\\d+){0,2}");
  if (!o.time.empty()) {
    check(std::regex_match(o.time, time_re), "--time",
          "a Slurm time limit such as HH:MM:SS, MM, MM:SS or D-HH:MM:SS", o.time);
  }
  static const std::regex mem_re("\\d+[KMGT]?");
  if (!o.mem.empty()) {
    check(std::regex_match(o.mem, mem_re), "--mem",
          "a memory size per node: a whole number with an optional unit K, M, G or T (e.g. 4G)",
          o.mem);
  }
  static const std::regex name_re("[A-Za-z0-9_.,-]+");
  if (!o.partition.empty()) {
    check(std::regex_match(o.partition, name_re), "--partition",
          "a partition name (letters, digits, '_', '.', '-'; several separated by ',')",
          o.partition);
  }
  if (!o.account.empty()) {
    check(std::regex_match(o.account, name_re), "--account",
          "an account name (letters, digits, '_', '.', '-')", o.account);
  }
  std::vector<std::string> extra;
  for (std::string line : o.extra) {
    check(line.find_first_of("\n\r") == std::string::npos, "--extra", "one line", line);
    static const std::regex prefix("^\\s*#SBATCH\\s+");
    line = std::regex_replace(line, prefix, "");
    check(!line.empty() && line[0] == '-', "--extra",
          "an sbatch option such as --qos=short (with or without '#SBATCH ')", line);
    check(!sets_managed_option(line), "--extra",
          "an option other than --array, --output, --error and --dependency, which the "
          "scripts set themselves",
          line);
    extra.push_back(line);
  }

  SlurmJob job;
  const StudyConfig study = load_run_config(o.config);  // every file and glob checked here
  job.trials = study_jobs(study).size();
  job.tasks = o.tasks;
  check(static_cast<std::size_t>(o.tasks) <= job.trials, "--tasks",
        "at most the study's number of trials (" + std::to_string(job.trials) +
            "), so that no task is left without a trial",
        std::to_string(o.tasks));
  std::error_code ec;
  job.binary = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot tell where this quadwalk binary is: " + ec.message());
  job.study = fs::absolute(o.config).lexically_normal();
  job.out = fs::absolute(o.out_dir).lexically_normal();
  if (job.out.has_parent_path() && job.out.filename().empty()) job.out = job.out.parent_path();
  check_sbatch_path(job.out, "-o");

  std::string name = "quadwalk-" + study.study;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  }
  job.name = name;

  const fs::path logs = job.out / "slurm" / "logs";
  auto common = [&](std::vector<std::string>& lines) {
    if (!o.time.empty()) lines.push_back("--time=" + o.time);
    if (!o.mem.empty()) lines.push_back("--mem=" + o.mem);
    if (!o.partition.empty()) lines.push_back("--partition=" + o.partition);
    if (!o.account.empty()) lines.push_back("--account=" + o.account);
    lines.insert(lines.end(), extra.begin(), extra.end());
  };
  job.array_lines = {"--job-name=" + job.name, "--array=1-" + std::to_string(o.tasks),
                     "--cpus-per-task=" + std::to_string(o.cpus_per_task),
                     "--output=" + (logs / "run_%A_%a.log").string()};
  common(job.array_lines);
  job.summary_lines = {"--job-name=" + job.name + "-summary", "--cpus-per-task=1",
                       "--output=" + (logs / "summarize_%j.log").string()};
  common(job.summary_lines);
  return job;
}

fs::path array_script(const SlurmJob& j) {
  return j.out / "slurm" / "array.sbatch";
}
fs::path summary_script(const SlurmJob& j) {
  return j.out / "slurm" / "summarize.sbatch";
}

std::string header(const std::vector<std::string>& lines, const std::string& what) {
  std::string s = "#!/bin/bash\n# Written by `quadwalk slurm` (quadwalk " +
                  std::string(kQuadwalkVersion) + ", " + kBuildCommit + ").\n# " + what + "\n";
  for (const auto& l : lines) s += "#SBATCH " + l + "\n";
  return s;
}

std::string dependency(const std::string& array_id) {
  return "--dependency=afterany:" + array_id;
}

std::string array_text(const SlurmJob& j) {
  const std::string n = std::to_string(j.tasks);
  return header(j.array_lines, "The study's " + std::to_string(j.trials) + " trials in " + n +
                                   " array tasks;\n# task K computes shard K/" + n +
                                   " (trial i belongs to shard (i mod " + n +
                                   ") + 1). Then summarize.sbatch.") +
         ": \"${SLURM_ARRAY_TASK_ID:?not an array task: submit this script with sbatch}\"\n"
         "exec " +
         shell_word(j.binary.string()) + " run " + shell_word(j.study.string()) + " -o " +
         shell_word(j.out.string()) + " --shard \"${SLURM_ARRAY_TASK_ID}/" + n +
         "\" -j \"${SLURM_CPUS_PER_TASK:-1}\"\n";
}

std::string summary_text(const SlurmJob& j) {
  const std::string a = shell_word(array_script(j).string());
  const std::string s = shell_word(summary_script(j).string());
  return header(j.summary_lines,
                "The summaries, once every task of array.sbatch has ended\n# (" +
                    dependency("<array id>") +
                    ": a failed or cancelled task too, whose trials\n# are then listed as "
                    "having no result).") +
         shell_word(j.binary.string()) + " summarize " + shell_word(j.out.string()) + " --study " +
         shell_word(j.study.string()) +
         "\n"
         "status=$?\n"
         "if [ \"$status\" = 1 ]; then\n"
         "  echo \"quadwalk slurm: submit the array and the summary again; only the trials "
         "without result are computed:\" >&2\n"
         "  echo \"  id=\\$(sbatch --parsable " +
         a + ") && sbatch " + dependency("\\$id") + " " + s +
         "\" >&2\n"
         "fi\n"
         "exit \"$status\"\n";
}

// Written whole through an OutputFile, then renamed: a submission never reads half a script,
// and a killed writer's temporary is named like every other output's.
void write_script(const fs::path& file, const std::string& text) {
  OutputFile out(file);
  out.write(text);
  fs::permissions(out.temporary(),
                  fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  out.commit();
}

// Runs `sbatch --parsable ARGS...` and returns the job id it prints ("id" or "id;cluster").
// sbatch's own messages go to stderr as they are.
std::string sbatch(const std::vector<std::string>& args, const fs::path& script) {
  std::vector<std::string> words = {"sbatch", "--parsable"};
  words.insert(words.end(), args.begin(), args.end());
  words.push_back(script.string());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot run sbatch: pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "sbatch", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  if (rc != 0) {
    ::close(out[0]);
    throw std::runtime_error(
        "cannot run sbatch for " + script.string() + ": " + std::strerror(rc) +
        (rc == ENOENT ? " (not on PATH: submit from a Slurm login node, or without --submit "
                        "run the printed commands there)"
                      : ""));
  }
  std::string text;
  char buf[512];
  for (;;) {
    const ssize_t k = ::read(out[0], buf, sizeof buf);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    text.append(buf, static_cast<std::size_t>(k));
  }
  ::close(out[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("sbatch " + script.string() + " failed (" +
                             (WIFEXITED(status)
                                  ? "exit status " + std::to_string(WEXITSTATUS(status))
                                  : std::string("killed")) +
                             "; its message is above)");
  }
  static const std::regex id_re("\\s*(\\d+)(;[^\\s]*)?\\s*");
  std::smatch m;
  if (!std::regex_match(text, m, id_re)) {
    throw std::runtime_error("sbatch --parsable " + script.string() + " printed no job id: '" +
                             text + "'");
  }
  return m[1].str();
}

}  // namespace

void add_slurm_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SlurmOptions>();
  CLI::App* sub = app.add_subcommand(
      "slurm",
      "Write (and with --submit, submit) a study as a Slurm job array and its summary job");
  sub->add_option("STUDY", opt->config, "study or dog YAML file")->required();
  sub->add_option("-o,--out", opt->out_dir,
                  "output folder on storage every node sees (scripts in OUT/slurm/)")
      ->capture_default_str();
  sub->add_option("--tasks", opt->tasks, "array tasks: the study's trials in N shards")->required();
  sub->add_option("--partition", opt->partition, "Slurm partition (both jobs)");
  sub->add_option("--time", opt->time, "time limit of each job, e.g. HH:MM:SS");
  sub->add_option("--mem", opt->mem, "memory of each job, e.g. 4G");
  sub->add_option("--cpus-per-task", opt->cpus_per_task,
                  "CPUs of each array task: its trials processed at once (-j)")
      ->capture_default_str();
  sub->add_option("--account", opt->account, "Slurm account to charge (both jobs)");
  sub->add_option("--extra", opt->extra,
                  "one more #SBATCH option for both jobs, e.g. --extra '--qos=short' (repeatable)");
  sub->add_flag("--submit", opt->submit,
                "submit both jobs with sbatch (the summary job after the array) and print their "
                "ids");
  sub->callback([opt, &exit_code] {
    const SlurmJob job = make_job(*opt);
    fs::create_directories(job.out / "slurm" / "logs");
    write_script(array_script(job), array_text(job));
    write_script(summary_script(job), summary_text(job));
    std::cerr << "quadwalk: wrote " << array_script(job).string() << " (" << job.tasks
              << " array tasks for " << job.trials << " trials) and "
              << summary_script(job).string() << "\n";
    if (!opt->submit) {
      std::cout << "sbatch --parsable " << shell_word(array_script(job).string()) << "\n"
                << "sbatch " << dependency("<array id>") << " "
                << shell_word(summary_script(job).string()) << "\n";
      exit_code = 0;
      return;
    }
    const std::string array_id = sbatch({}, array_script(job));
    std::string summary_id;
    try {
      summary_id = sbatch({dependency(array_id)}, summary_script(job));
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string(e.what()) + "; the array job " + array_id +
                               " is queued: submit the summary job with sbatch " +
                               dependency(array_id) + " " +
                               shell_word(summary_script(job).string()));
    }
    std::cout << "array job: " << array_id << "\n"
              << "summary job: " << summary_id << "\n";
    std::cerr << "quadwalk: logs in " << (job.out / "slurm" / "logs").string()
              << "; the summary job lists the trials without result, if any\n";
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
