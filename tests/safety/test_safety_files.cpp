// Files (issue 14): every output through an exclusively created temporary renamed into place;
// planted links are replaced, never written through; output folders that are links leading
// outside OUT are refused; names with quotes and shell syntax run nothing; a full disk (a small
// tmpfs, or RLIMIT_FSIZE where no tmpfs can be mounted) fails clearly, without a crash, and is
// not remembered: the rerun after freeing space recomputes without --force.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>

#include <string>

#include "pipeline/lib/output_file.hpp"
#include "tests/safety/safety_cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using namespace quadwalk::safety;
using quadwalk::testing::TempDir;

namespace {

// Files outside OUT that a planted link points at, with what they held.
struct Victims {
  fs::path dir;
  std::vector<fs::path> files;
  void add(const std::string& name) {
    files.push_back(dir / name);
    write_text(files.back(), "victim " + name + "\n");
  }
  void expect_unchanged() const {
    for (const auto& f : files) {
      EXPECT_EQ(read_text(f), "victim " + f.filename().string() + "\n") << f;
    }
  }
};

std::vector<std::string> tree(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(SafetyFiles, OutputFileWritesThroughAFreshTemporaryAndReplacesALink) {
  const TempDir tmp = TempDir::for_current_test();
  Victims v{tmp / "outside", {}};
  v.add("target.txt");
  fs::create_directories(tmp / "out");
  fs::create_symlink(v.files[0], tmp / "out/report.html");
  {
    OutputFile a(tmp / "out/report.html"), b(tmp / "out/report.html");
    // In the target's folder, distinct, "<name>.tmp-<host>-<pid>-<16 hex>".
    EXPECT_EQ(a.temporary().parent_path(), tmp / "out");
    EXPECT_NE(a.temporary(), b.temporary());
    const std::string n = a.temporary().filename().string();
    EXPECT_EQ(n.rfind("report.html.tmp-", 0), 0u) << n;
    EXPECT_EQ(n.find_first_not_of("0123456789abcdef", n.size() - 16), std::string::npos) << n;
    EXPECT_EQ(n.substr(n.size() - 17 - std::to_string(::getpid()).size(),
                       std::to_string(::getpid()).size()),
              std::to_string(::getpid()));
    a.write("new contents\n");
    a.commit();
  }  // b never committed: its temporary goes
  v.expect_unchanged();
  EXPECT_FALSE(fs::is_symlink(tmp / "out/report.html"));
  EXPECT_EQ(read_text(tmp / "out/report.html"), "new contents\n");
  EXPECT_EQ(tree(tmp / "out"), std::vector<std::string>{"report.html"});
}

TEST(SafetyFiles, OutputFolderRefusesALinkLeadingOutside) {
  const TempDir tmp = TempDir::for_current_test();
  fs::create_directories(tmp / "out/archive/dogB");
  fs::create_directories(tmp / "elsewhere");
  fs::create_symlink(tmp / "elsewhere", tmp / "out/dogA");
  fs::create_symlink("archive/dogB", tmp / "out/dogB");             // inside OUT: fine
  fs::create_symlink(tmp / "elsewhere/not_yet", tmp / "out/dogC");  // dangling, outside
  try {
    output_folder(tmp / "out", "dogA");
    ADD_FAILURE() << "a link outside OUT was accepted";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (tmp / "out/dogA").string() + " is a symbolic link to " +
                  (tmp / "elsewhere").string() + ", outside the output folder " +
                  (tmp / "out").string() +
                  ": refused (nothing is written through it; remove the link or choose another "
                  "output folder)");
  }
  EXPECT_THROW(output_folder(tmp / "out", "dogC"), OutputError);
  EXPECT_FALSE(fs::exists(tmp / "elsewhere/not_yet"));
  EXPECT_EQ(output_folder(tmp / "out", "dogB"), tmp / "out/dogB");
  EXPECT_EQ(output_folder(tmp / "out", "dogD"), tmp / "out/dogD");
  EXPECT_TRUE(fs::is_directory(tmp / "out/dogD"));
}

// Links planted in OUT at the names quadwalk writes (and at the fixed temporary names earlier
// versions used): after a run with figures, every one is a file of quadwalk's, and what the
// links pointed at, outside OUT, is unchanged.
TEST(SafetyFiles, PlantedLinksAreReplacedAndTheirTargetsOutsideAreUnchanged) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study =
      make_study(tmp.path(), "dogA", {"trial_01", "trial_02"}, {"dogA/trial_01"});
  const fs::path out = tmp / "out";
  Victims v{tmp / "outside", {}};
  fs::create_directories(out / "summary");
  fs::create_directories(out / "dogA");
  const std::vector<std::string> summary_names = {
      "trials.csv",     "table1.csv",     "report.html", "provenance.json",
      "fig4.gp",        "fig4.png",       "fig4.svg",    "fig3_dogA_trial_01.png",
      "trials.csv.tmp", "report.html.tmp"};
  for (const auto& n : summary_names) {
    v.add("s_" + n);
    fs::create_symlink(v.files.back(), out / "summary" / n);
  }
  v.add("t_trial_01.h5");
  fs::create_symlink(v.files.back(), out / "dogA/trial_01.h5");

  const CliResult r =
      run_quadwalk({"run", study.string(), "-o", out.string(), "-j", "2"}, tmp / "log.txt");
  EXPECT_EQ(r.status, 0) << r.output;
  v.expect_unchanged();
  for (const char* n : {"trials.csv", "table1.csv", "report.html", "provenance.json", "fig4.gp",
                        "fig4.png", "fig4.svg", "fig3_dogA_trial_01.png"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "summary" / n))) << n;
  }
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / "dogA/trial_01.h5")));
  EXPECT_EQ(read_text(out / "summary/trials.csv").rfind("dog,trial,status", 0), 0u);
}

TEST(SafetyFiles, OutputFoldersThatLinkOutsideOutAreRefusedBeforeAnyWork) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", {"trial_01"});
  for (const std::string sub : {"dogA", "summary", ".quadwalk"}) {
    const fs::path out = tmp / ("out_" + sub);
    const fs::path elsewhere = tmp / ("elsewhere_" + sub);
    fs::create_directories(out);
    fs::create_directories(elsewhere);
    fs::create_symlink(elsewhere, out / sub);
    const CliResult r =
        run_quadwalk({"run", study.string(), "-o", out.string()}, tmp / ("log_" + sub));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find((out / sub).string() + " is a symbolic link to " + elsewhere.string() +
                            ", outside the output folder"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(fs::is_empty(elsewhere)) << sub;
    EXPECT_FALSE(fs::exists(out / "dogA/trial_01.h5")) << "work done before the refusal";
  }
}

// A trial folder named like a shell or gnuplot injection, in an OUT path with a quote: the
// figures are drawn (the quote no longer breaks them) and no command runs.
TEST(SafetyFiles, QuotesAndShellSyntaxInNamesRunNothingAndFiguresAreDrawn) {
  const TempDir tmp = TempDir::for_current_test();
  const std::string shell = "x';touch FILE;'";
  const std::string gnuplot = "y' . system('touch FILE2') . '";
  const fs::path root = tmp / "lab's data";
  const fs::path study =
      make_study(root, "dogA", {shell, gnuplot, "trial_03"}, {"dogA/" + shell, "dogA/" + gnuplot});
  const fs::path out = tmp / "o'ut; touch FILE3";
  CliOptions in_tmp;
  in_tmp.cwd = tmp.path();
  const CliResult r =
      run_quadwalk({"run", study.string(), "-o", out.string(), "-j", "2"}, tmp / "log.txt", in_tmp);
  EXPECT_EQ(r.status, 0) << r.output;
  for (const std::string& t : {shell, gnuplot}) {
    for (const char* ext : {".png", ".svg", ".gp"}) {
      EXPECT_GT(fs::file_size(out / "summary" / ("fig3_dogA_" + t + ext)), 100u) << t << ext;
    }
    EXPECT_TRUE(fs::exists(out / "dogA" / (t + ".h5")));
  }
  EXPECT_GT(fs::file_size(out / "summary/fig4.svg"), 1000u);
  // Nothing lands in the working folder: the kept scripts' own `set output` (for a user's
  // `gnuplot fig4.gp`) is not run when quadwalk draws (it left empty fig*.png/svg there).
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    EXPECT_NE(e.path().filename().string().rfind("fig", 0), 0u) << e.path();
  }
  for (const char* f : {"FILE", "FILE2", "FILE3"}) {
    EXPECT_TRUE(find_named(tmp.path(), f).empty()) << f << " was created";
    EXPECT_FALSE(fs::exists(fs::current_path() / f)) << f;
  }
}

namespace {

// A small tmpfs at `dir` when this process may mount one (root in a normal container), else
// nothing: the test then limits the file size instead (RLIMIT_FSIZE, "File too large").
struct SmallDisk {
  fs::path dir;
  bool mounted = false;
  SmallDisk(const fs::path& d, const char* size) : dir(d) {
    fs::create_directories(dir);
    mounted = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, (std::string("size=") + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
  }
  // Fills the disk but `leave_bytes`.
  void fill(const fs::path& filler, std::uintmax_t leave_bytes) const {
    const auto space = fs::space(dir);
    std::ofstream f(filler, std::ios::binary);
    const std::string block(4096, 'x');
    for (std::uintmax_t w = 0; w + leave_bytes + block.size() <= space.available;
         w += block.size()) {
      f << block;
    }
  }
};

}  // namespace

// The disk fills up while trial files are written: each such trial fails with the OS reason,
// no crash, exit 1, no temporary; nothing of it is remembered, so the rerun after freeing the
// space computes those trials without --force and its summaries equal an undisturbed run's.
TEST(SafetyFiles, AFullDiskFailsTheTrialsClearlyAndTheRerunRecomputesThem) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", {"trial_01", "trial_02", "trial_03"});
  const SmallDisk disk(tmp / "disk", "4m");
  const fs::path out = disk.dir / "out", clean = tmp / "clean";
  CliOptions full;
  std::string reason = "No space left on device";
  if (disk.mounted) {
    disk.fill(disk.dir / "filler", 64 * 1024);  // room for the CSVs, not for a trial file
  } else {
    full.fsize_limit_bytes = 64 * 1024;
    reason = "File too large";
  }
  auto with_out = [&](const fs::path& d) {
    return run_args(study, d, {"--no-figures", "-j", "2"});
  };
  const CliResult r = run_quadwalk(with_out(out), tmp / "log1.txt", full);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.status, 1) << r.output;
  for (const char* t : {"trial_01", "trial_02", "trial_03"}) {
    EXPECT_NE(r.output.find("dogA/" + std::string(t) + " failed: cannot write " +
                            (out / "dogA" / t).string() + ".h5: " + reason),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out / "dogA" / (std::string(t) + ".h5")));
  }
  EXPECT_FALSE(has_temporaries(out));

  // `trial` on the same full disk (it crashed in HDF5's clean-up before).
  const CliResult one = run_quadwalk({"trial", (tmp / "trials/dogA/trial_01").string(), "--dog",
                                      (tmp / "dogA.yaml").string(), "-o", (out / "one").string()},
                                     tmp / "log_trial.txt", full);
  EXPECT_EQ(one.signal, 0) << one.output;
  EXPECT_EQ(one.status, 1) << one.output;
  EXPECT_NE(one.output.find(reason), std::string::npos) << one.output;

  if (disk.mounted) fs::remove(disk.dir / "filler");
  const CliResult again = run_quadwalk(with_out(out), tmp / "log2.txt");  // no --force
  EXPECT_EQ(again.status, 0) << again.output;
  const CliResult undisturbed = run_quadwalk(with_out(clean), tmp / "log3.txt");
  ASSERT_EQ(undisturbed.status, 0) << undisturbed.output;
  for (const char* f : {"trials.csv", "table1.csv", "fig4_fits.csv", "report.html"}) {
    EXPECT_EQ(read_text(out / "summary" / f), read_text(clean / "summary" / f)) << f;
  }
}

// The summaries on a full disk: the error names the file and the reason, exit 1, no 0-byte
// report, and the next run (space freed) writes them. Only OUT/summary is the full disk, so that
// the run's lock file (pipeline/lib/run_lock.hpp) is made and the summaries are what fails.
TEST(SafetyFiles, AFullDiskFailsTheSummariesClearly) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", {"trial_01", "trial_02"});
  const fs::path out = tmp / "out";
  const std::vector<std::string> run = {
      "run", study.string(), "--no-figures", "-o", out.string(), "-j", "1"};
  ASSERT_EQ(run_quadwalk(run, tmp / "log1.txt").status, 0);
  fs::remove_all(out / "summary");
  const SmallDisk disk(out / "summary", "4m");
  CliOptions full;
  std::string reason = "No space left on device";
  if (disk.mounted) {
    disk.fill(disk.dir / "filler", 0);
  } else {
    // No tmpfs: a file size limit above the lock file's few hundred bytes, below trials.csv's.
    full.fsize_limit_bytes = 1024;
    reason = "File too large";
  }
  const CliResult r = run_quadwalk(run, tmp / "log2.txt", full);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (out / "summary/trials.csv").string() + ": " + reason),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "summary/report.html") &&
               fs::file_size(out / "summary/report.html") == 0);
  EXPECT_FALSE(has_temporaries(out));
  if (disk.mounted) fs::remove(disk.dir / "filler");
  const CliResult again = run_quadwalk(run, tmp / "log3.txt");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_GT(fs::file_size(out / "summary/report.html"), 1000u);
}
