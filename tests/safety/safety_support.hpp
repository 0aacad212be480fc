#pragma once
// What the safety tests (issue 14, names, commands and set-up) share: the quadwalk binary run
// without a shell (the arguments are hostile names on purpose), a snapshot of a folder tree to
// show that nothing changed, and small study files over the bundled sample trials.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/safety/safety_cli.hpp"  // read_text, write_text
#include "tests/support/temp_dir.hpp"

extern char** environ;

namespace quadwalk::safety {

namespace fs = std::filesystem;

struct Result {
  int status = -1;  // the exit status; 128 + signal when killed
  std::string out, err;
};

// Runs QUADWALK_BINARY with `args` in `cwd`, its standard output and error apart (kept in files
// in `logs`); safety_cli.hpp's run_quadwalk gives them together, with signals and limits.
inline Result run_quadwalk_split(const std::vector<std::string>& args, const fs::path& logs,
                                 const fs::path& cwd = fs::current_path()) {
  std::vector<std::string> argv_s = {QUADWALK_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  fs::create_directories(logs);
  const fs::path out = logs / "stdout.txt", err = logs / "stderr.txt";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const fs::path here = fs::current_path();
  fs::current_path(cwd);  // the child starts here (posix_spawn has no chdir action in glibc 2.36)
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  fs::current_path(here);
  posix_spawn_file_actions_destroy(&fa);
  Result r;
  if (rc != 0) return r;
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
  }
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// Every entry under `root` (not following links): relative path -> its bytes, "<dir>", or
// "-> target" for a link. Two equal snapshots: nothing was created, changed or removed.
inline std::map<std::string, std::string> snapshot(const fs::path& root,
                                                   const std::vector<std::string>& skip = {}) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = fs::relative(it->path(), root).string();
    bool skipped = false;
    for (const auto& k : skip) skipped = skipped || rel.rfind(k, 0) == 0;
    if (skipped) continue;
    if (it->is_symlink()) {
      s[rel] = "-> " + fs::read_symlink(it->path()).string();
    } else if (it->is_directory()) {
      s[rel] = "<dir>";
    } else {
      s[rel] = read_text(it->path());
    }
  }
  return s;
}

inline fs::path source_dir() {
  return QUADWALK_SOURCE_DIR;
}

// A dog file for the bundled dog3, its trials given by `trials` (a glob) and its id by `id`
// (written as a YAML double-quoted string, so control characters can be given as escapes).
inline std::string dog3_yaml(const std::string& id, const std::string& trials) {
  return "id: \"" + id +
         "\"\nbreed: Australian shepherd\nsex: female\nmass_kg: 21.7\nhindlimb_m: 0.46\n"
         "back_m: 0.52\nforelimb_m: 0.47\ntrials: " +
         trials + "\n";
}

// Dog files for two dogs of the bundled study, three sample trials each (dog1, dog3:
// trial_01-03, read in place), and a study file of them, in `dir`; the study file's path.
inline fs::path write_small_study(const fs::path& dir,
                                  const std::string& fig3 = "[dog3/trial_01]") {
  const struct {
    const char* id;
    const char* morph;
  } dogs[] = {{"dog1",
               "breed: Labrador\nsex: male\nmass_kg: 33.8\nhindlimb_m: 0.46\n"
               "back_m: 0.59\nforelimb_m: 0.48\n"},
              {"dog3",
               "breed: Australian shepherd\nsex: female\nmass_kg: 21.7\n"
               "hindlimb_m: 0.46\nback_m: 0.52\nforelimb_m: 0.47\n"}};
  for (const auto& d : dogs) {
    write_text(dir / (std::string(d.id) + ".yaml"),
               std::string("id: ") + d.id + "\n" + d.morph + "trials: " +
                   (source_dir() / "sample_trials" / d.id).string() + "/trial_0[1-3]\n");
  }
  write_text(dir / "study.yaml",
             "study: small-study\ndogs: [dog1.yaml, dog3.yaml]\nfig3_trials: " + fig3 + "\n");
  return dir / "study.yaml";
}

}  // namespace quadwalk::safety
