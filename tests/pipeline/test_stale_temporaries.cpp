// remove_stale_temporaries: a temporary output file is removed only when the process that was
// writing it is gone (exited, or a zombie nobody has reaped yet); a live writer's file stays.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/lib/output_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

// "<name>.tmp-<host>-" as temporary_name() writes it, without the pid and the random part.
std::string prefix(const std::string& name) {
  std::string s = temporary_name(name);
  s.erase(s.rfind('-'));
  return s.substr(0, s.rfind('-') + 1);
}

fs::path touch(const fs::path& dir, const std::string& name) {
  std::ofstream(dir / name) << "partial";
  return dir / name;
}

}  // namespace

TEST(StaleTemporaries, OnlyDeadWritersFilesGo) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path dir = tmp.path();

  const pid_t exited = ::fork();  // exits and is reaped: gone
  if (exited == 0) ::_exit(0);
  ASSERT_GT(exited, 0);
  ASSERT_EQ(::waitpid(exited, nullptr, 0), exited);

  const pid_t zombie = ::fork();  // exits, not reaped until the end: a zombie
  if (zombie == 0) ::_exit(0);
  ASSERT_GT(zombie, 0);
  // Wait until it has exited (the state turns to Z), without reaping it.
  for (int i = 0; i < 2000 && process_alive(zombie); ++i) ::usleep(1000);
  EXPECT_FALSE(process_alive(zombie));
  EXPECT_TRUE(process_alive(::getpid()));

  const std::string random = "-0123456789abcdef";
  const fs::path live = touch(dir, prefix("t1.h5") + std::to_string(::getpid()) + random);
  const fs::path dead = touch(dir, prefix("t2.h5") + std::to_string(exited) + random);
  const fs::path undead = touch(dir, prefix("t3.h5") + std::to_string(zombie) + random);
  const fs::path other_host = touch(dir, "t4.h5.tmp-elsewhere-" + std::to_string(exited));
  const fs::path finished = touch(dir, "t5.h5");
  // A summary's temporary, and one in the form quadwalk 0.1 wrote (no random part).
  const fs::path dead_csv = touch(dir, prefix("trials.csv") + std::to_string(exited) + random);
  const fs::path dead_old = touch(dir, prefix("t6.h5") + std::to_string(exited));
  // Not a temporary of ours: a user's file whose name merely looks like one.
  const fs::path lookalike = touch(dir, prefix("notes.txt") + std::to_string(exited) + "-draft");

  remove_stale_temporaries(dir);
  EXPECT_TRUE(fs::exists(live));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(undead));
  EXPECT_TRUE(fs::exists(other_host));  // another host's run: not ours to judge
  EXPECT_TRUE(fs::exists(finished));
  EXPECT_FALSE(fs::exists(dead_csv));
  EXPECT_FALSE(fs::exists(dead_old));
  EXPECT_TRUE(fs::exists(lookalike));
  ASSERT_EQ(::waitpid(zombie, nullptr, 0), zombie);
}
