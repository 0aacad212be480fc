// External programs and interrupts (issue 14): programs started from an argument vector, no
// shell; exit statuses checked; a hanging child stopped after its timeout, with its process
// group; SIGINT and SIGTERM at several points of `quadwalk run` (trials in worker processes,
// trials in-process, figures) stop everything, leave no temporary and no child, exit 130 / 143,
// and the rerun gives exactly what an undisturbed run gives.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "pipeline/lib/subprocess.hpp"
#include "tests/safety/safety_cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using namespace quadwalk::safety;
using quadwalk::testing::TempDir;

namespace {

const char* kSummaryFiles[] = {"trials.csv",    "table1.csv",       "fig4_fits.csv",
                               "fig4_data.csv", "fig4_caption.txt", "report.html"};

void expect_same_summaries(const fs::path& a, const fs::path& b) {
  for (const char* f : kSummaryFiles) {
    EXPECT_EQ(read_text(a / "summary" / f), read_text(b / "summary" / f)) << f;
  }
}

bool any_h5(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".h5") return true;
  }
  return false;
}

// Sends `sig` once the first trial file is in `dog_dir` (a trial done, others under way): to
// the whole process group as a Ctrl-C does, or to quadwalk alone as `kill PID` does.
CliOptions signal_after_first_trial(const fs::path& dog_dir, int sig, bool to_group) {
  CliOptions o;
  o.signal = sig;
  o.to_group = to_group;
  o.signal_when = [dog_dir] { return any_h5(dog_dir); };
  return o;
}

std::vector<std::string> six_trials() {
  return {"trial_01", "trial_02", "trial_03", "trial_04", "trial_05", "trial_06"};
}

}  // namespace

TEST(SafetyProcesses, ArgumentsReachTheProgramVerbatimAndNoShellRunsThem) {
  const TempDir tmp = TempDir::for_current_test();
  const std::string marker = (tmp / "FILE").string();
  const std::vector<std::string> hostile = {"a b", "x';touch " + marker + ";'",
                                            "$(touch " + marker + ")", "`touch " + marker + "`"};
  std::vector<std::string> argv = {"printf", "[%s]"};
  argv.insert(argv.end(), hostile.begin(), hostile.end());
  const ProcessResult r = run_process(argv);
  ASSERT_TRUE(r.ok()) << r.describe({});
  std::string expected;
  for (const auto& h : hostile) expected += "[" + h + "]";
  EXPECT_EQ(r.out, expected);
  EXPECT_FALSE(fs::exists(marker));
}

TEST(SafetyProcesses, ExitStatusAndStandardErrorAreReported) {
  const ProcessResult r = run_process({"sh", "-c", "echo 'it broke' >&2; exit 3"});
  EXPECT_TRUE(r.started);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exit_status, 3);
  EXPECT_EQ(r.describe({}), "exited with status 3: it broke");

  const ProcessResult missing = run_process({"quadwalk-test-no-such-program"});
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(missing.describe({}), "could not be started: No such file or directory");
}

TEST(SafetyProcesses, InputAndOutputLargerThanAPipeDoNotDeadlock) {
  std::string text;
  for (int i = 0; i < 200000; ++i) text += std::to_string(i) + "\n";  // ~1.3 MB
  ProcessOptions o;
  o.input = text;
  o.timeout = std::chrono::seconds(30);
  const ProcessResult r = run_process({"cat"}, o);
  ASSERT_TRUE(r.ok()) << r.describe(o);
  EXPECT_EQ(r.out, text);
}

TEST(SafetyProcesses, AHangingChildAndWhatItStartedAreStoppedAtTheTimeout) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path pids = tmp / "pids";
  ProcessOptions o;
  o.timeout = std::chrono::milliseconds(300);
  const auto t0 = std::chrono::steady_clock::now();
  // A background grandchild in the same process group, and the child itself, both asleep.
  const ProcessResult r = run_process({"sh", "-c",
                                       "sleep 60 & echo $! > '" + pids.string() +
                                           "'; echo $$ >> '" + pids.string() + "'; sleep 60"},
                                      o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.describe(o), "did not finish within 0.3 s and was stopped");
  EXPECT_LT(s, 5.0);
  const auto p = read_pids(pids);
  ASSERT_EQ(p.size(), 2u);
  for (pid_t pid : p) {
    // The child was reaped by run_process; the grandchild, re-parented, may still be a zombie
    // for an instant (answering kill 0): it must not be running.
    for (int i = 0; i < 200 && alive(pid); ++i) ::usleep(10000);
    EXPECT_FALSE(alive(pid)) << pid;
  }
}

// The figures' gnuplot hangs: stopped after QUADWALK_FIGURE_TIMEOUT_S, the figure is an error
// naming it (exit 1), the report shows a placeholder, no gnuplot is left running.
TEST(SafetyProcesses, AHangingGnuplotIsStoppedAndTheFigureIsAnError) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", {"trial_01", "trial_02"});
  const fs::path pids = tmp / "gnuplot_pids";
  CliOptions o = with_fake_gnuplot(tmp / "bin", pids, "exec sleep 60");
  o.env["QUADWALK_FIGURE_TIMEOUT_S"] = "0.5";
  const CliResult r = run_quadwalk(run_args(study, tmp / "out", {"-j", "1"}), tmp / "log.txt", o);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("quadwalk: error: summary fig4: figure fig4.png not drawn: gnuplot did "
                          "not finish within 0.5 s and was stopped"),
            std::string::npos)
      << r.output;
  EXPECT_LT(r.seconds, 30.0);
  const auto p = read_pids(pids);
  EXPECT_FALSE(p.empty());
  for (pid_t pid : p) EXPECT_FALSE(alive(pid)) << "gnuplot " << pid << " still runs";
  EXPECT_FALSE(fs::exists(tmp / "out/summary/fig4.png"));
  EXPECT_NE(read_text(tmp / "out/summary/report.html").find("Fig. 4 was not drawn"),
            std::string::npos);
  EXPECT_EQ(read_text(tmp / "out/summary/report.html").find("<img"), std::string::npos);
  EXPECT_FALSE(has_temporaries(tmp / "out"));
}

// gnuplot draws each figure from the script kept beside it, named by its absolute path after
// the terminal's settings, and gets nothing on standard input (gnuplot reads a piped script one
// byte per read()); what it writes on standard output is the image, written by quadwalk.
TEST(SafetyProcesses, GnuplotDrawsTheKeptScriptNamedOnItsCommandLine) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", {"trial_01", "trial_02"});
  const fs::path calls = tmp / "calls";
  const CliOptions o =
      with_fake_gnuplot(tmp / "bin", tmp / "pids",
                        "{ printf '%s|' \"$@\"; printf 'stdin %s\\n' \"$(wc -c)\"; } >> '" +
                            calls.string() + "'; printf 'IMAGE'");
  // A relative OUT (run in tmp): the script's path is made absolute.
  const CliResult r = run_quadwalk(run_args(study, "out", {"-j", "1"}), tmp / "log.txt", o);
  EXPECT_EQ(r.status, 0) << r.output;
  const fs::path script = fs::canonical(tmp / "out/summary") / "fig4.gp";
  const std::string text = read_text(calls);
  for (const char* term : {"png", "svg"}) {
    const std::string call = std::string("-e|term = '") + term + "'; quadwalk_stdout = 1|" +
                             script.string() + "|stdin 0\n";
    EXPECT_NE(text.find(call), std::string::npos) << call << "\nnot in\n" << text;
  }
  EXPECT_EQ(read_text(tmp / "out/summary/fig4.png"), "IMAGE");
  EXPECT_EQ(read_text(tmp / "out/summary/fig4.svg"), "IMAGE");
}

TEST(SafetyProcesses, AFailingGnuplotIsAnErrorNamingTheFigure) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", {"trial_01", "trial_02"});
  const CliOptions o =
      with_fake_gnuplot(tmp / "bin", tmp / "pids", "echo 'line 3: undefined variable' >&2; exit 1");
  const CliResult r = run_quadwalk(run_args(study, tmp / "out", {"-j", "1"}), tmp / "log.txt", o);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("figure fig4.png not drawn: gnuplot exited with status 1: line 3: "
                          "undefined variable"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("summaries in " + (tmp / "out/summary").string() + "\n"),
            std::string::npos)
      << "reported as complete";
}

// Ctrl-C (SIGINT to the whole process group) while the worker processes of -j 2 are on the
// trials: exit 130, no worker left, no temporary; the rerun (no --force) gives the summaries of
// an undisturbed run byte for byte.
TEST(SafetyProcesses, SigintDuringParallelTrialsStopsTheWorkersAndTheRerunIsClean) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", six_trials());
  const fs::path out = tmp / "out", clean = tmp / "clean";
  const CliOptions o = signal_after_first_trial(out / "dogA", SIGINT, true);
  auto with_out = [&](const fs::path& d) {
    return run_args(study, d, {"--no-figures", "-j", "2"});
  };
  const CliResult r = run_quadwalk(with_out(out), tmp / "log1.txt", o);
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_NE(r.output.find("quadwalk: interrupted (SIGINT)"), std::string::npos) << r.output;
  EXPECT_FALSE(r.group_left) << "a worker outlived quadwalk";
  EXPECT_FALSE(has_temporaries(out));
  EXPECT_FALSE(fs::exists(out / "summary/trials.csv")) << "summaries of an interrupted run";

  const CliResult again = run_quadwalk(with_out(out), tmp / "log2.txt");
  EXPECT_EQ(again.status, 0) << again.output;
  const CliResult undisturbed = run_quadwalk(with_out(clean), tmp / "log3.txt");
  ASSERT_EQ(undisturbed.status, 0) << undisturbed.output;
  expect_same_summaries(out, clean);
}

// SIGTERM to the batch's parent only (as `kill PID` sends it): it passes it on to its workers.
TEST(SafetyProcesses, SigtermToTheParentStopsItsWorkersToo) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", six_trials());
  const fs::path out = tmp / "out";
  const CliOptions o = signal_after_first_trial(out / "dogA", SIGTERM, false);
  const CliResult r = run_quadwalk(
      {"run", study.string(), "--no-figures", "-j", "2", "-o", out.string()}, tmp / "log.txt", o);
  EXPECT_EQ(r.status, 143) << r.output;
  EXPECT_NE(r.output.find("quadwalk: interrupted (SIGTERM)"), std::string::npos) << r.output;
  EXPECT_FALSE(r.group_left) << "a worker outlived quadwalk";
  EXPECT_FALSE(has_temporaries(out));
}

// One worker, in-process (-j 1): stopped at the next stage boundary.
TEST(SafetyProcesses, SigintDuringInProcessTrialsLeavesOnlyWholeTrialFiles) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study = make_study(tmp.path(), "dogA", six_trials());
  const fs::path out = tmp / "out", clean = tmp / "clean";
  const CliOptions o = signal_after_first_trial(out / "dogA", SIGINT, true);
  const CliResult r = run_quadwalk(
      {"run", study.string(), "--no-figures", "-j", "1", "-o", out.string()}, tmp / "log1.txt", o);
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_FALSE(has_temporaries(out));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(out / "dogA")) files += e.is_regular_file();
  EXPECT_LT(files, 6u) << "the signal came after the last trial: the test proves nothing";

  const CliResult again =
      run_quadwalk({"run", study.string(), "--no-figures", "-j", "1", "-o", out.string(), "-v"},
                   tmp / "log2.txt");
  EXPECT_EQ(again.status, 0) << again.output;
  // The trials finished before the signal are reused, not recomputed: they were whole.
  EXPECT_NE(again.output.find("(up to date)"), std::string::npos) << again.output;
  const CliResult undisturbed = run_quadwalk(
      {"run", study.string(), "--no-figures", "-j", "1", "-o", clean.string()}, tmp / "log3.txt");
  ASSERT_EQ(undisturbed.status, 0);
  expect_same_summaries(out, clean);
}

// SIGTERM while gnuplot draws (a fake one that hangs): gnuplot is stopped, quadwalk exits 143
// with no temporary left; the rerun with the real gnuplot draws everything and its summaries
// equal an undisturbed run's.
TEST(SafetyProcesses, SigtermDuringFiguresStopsGnuplotAndTheRerunIsClean) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path study =
      make_study(tmp.path(), "dogA", {"trial_01", "trial_02"}, {"dogA/trial_01"});
  const fs::path out = tmp / "out", clean = tmp / "clean";
  const fs::path pids = tmp / "gnuplot_pids";
  CliOptions o = with_fake_gnuplot(tmp / "bin", pids, "exec sleep 60");
  o.signal = SIGTERM;
  o.signal_when = [&] { return !read_pids(pids).empty(); };
  const CliResult r =
      run_quadwalk({"run", study.string(), "-j", "1", "-o", out.string()}, tmp / "log1.txt", o);
  EXPECT_EQ(r.status, 143) << r.output;
  EXPECT_LT(r.seconds, 30.0);
  for (pid_t pid : read_pids(pids)) EXPECT_FALSE(alive(pid)) << "gnuplot " << pid << " runs";
  EXPECT_FALSE(has_temporaries(out));
  EXPECT_FALSE(fs::exists(out / "summary/fig4.png"));

  const CliResult again =
      run_quadwalk({"run", study.string(), "-j", "1", "-o", out.string()}, tmp / "log2.txt");
  EXPECT_EQ(again.status, 0) << again.output;
  const CliResult undisturbed =
      run_quadwalk({"run", study.string(), "-j", "1", "-o", clean.string()}, tmp / "log3.txt");
  ASSERT_EQ(undisturbed.status, 0) << undisturbed.output;
  expect_same_summaries(out, clean);
  for (const char* f :
       {"fig4.png", "fig4.svg", "fig3_dogA_trial_01.png", "fig3_dogA_trial_01.svg"}) {
    EXPECT_GT(fs::file_size(out / "summary" / f), 1000u) << f;
  }
}
