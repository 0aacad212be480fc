#include "stages/load/trial_folder.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include "tests/support/temp_dir.hpp"

#include <fstream>
#include <thread>

#include "stages/common/errors.hpp"
#include "stages/common/sha256.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;

namespace {

// A folder `name` inside the test's own temporary folder (removed when the test ends).
fs::path make_dir(const quadwalk::testing::TempDir& tmp, const std::string& name) {
  const fs::path d = tmp / name;
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST(TrialFolder, LoadsAndHashes) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "ok");
  const std::string grf = "time,Fx,Fy,Fz\n0,0,0,100\n0.001,0,0,101\n";
  write(d / "grf.csv", grf);
  write(d / "markers.csv", "time,trunk_x,trunk_y,trunk_z\n0,0,0,0.5\n0.004,0.004,0,0.5\n");
  write(d / "trial.yaml", "dog: dog1\n");
  const Raw raw = load_trial_folder(d);
  EXPECT_DOUBLE_EQ(raw.force_rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(raw.marker_rate_hz, 250.0);
  ASSERT_EQ(raw.sources.size(), 3u);
  EXPECT_EQ(raw.sources[0].sha256, sha256_hex(grf));
  EXPECT_EQ(raw.meta.dog, "dog1");
  EXPECT_EQ(raw.marker_index("trunk"), 0u);
  EXPECT_FALSE(raw.marker_index("LH").has_value());
}

// The loader parses exactly the bytes the cache holds (and hashed): a file changed on disk
// after the provenance read it is neither re-read nor re-hashed for this trial.
TEST(TrialFolder, ParsesAndRecordsTheCachedBytes) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "cache");
  const std::string grf = "time,Fx,Fy,Fz\n0,0,0,100\n0.001,0,0,101\n";
  write(d / "grf.csv", grf);
  write(d / "markers.csv", "time,trunk_x,trunk_y,trunk_z\n0,0,0,0.5\n0.004,0.004,0,0.5\n");
  FileCache cache;
  EXPECT_EQ(cache.bytes(d / "grf.csv"), grf);
  EXPECT_EQ(cache.sha256(d / "./grf.csv"), sha256_hex(grf));  // one entry per normalised path
  write(d / "grf.csv", "time,Fx,Fy,Fz\n0,0,0,200\n0.002,0,0,201\n");  // edited afterwards
  const Raw raw = load_trial_folder(d, &cache);
  EXPECT_DOUBLE_EQ(raw.force_rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(raw.force_N(0, 2), 100.0);
  EXPECT_EQ(raw.sources[0].sha256, sha256_hex(grf));
  // Without the cache the edit is seen.
  const Raw fresh = load_trial_folder(d);
  EXPECT_DOUBLE_EQ(fresh.force_rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(fresh.force_N(0, 2), 200.0);
}

TEST(FileCache, ExistsForReadFilesWithoutAskingAgain) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "cache_exists");
  write(d / "grf.csv", "x");
  FileCache cache;
  EXPECT_TRUE(cache.exists(d / "grf.csv"));      // on disk, not read yet
  EXPECT_FALSE(cache.exists(d / "trial.yaml"));  // neither
  (void)cache.bytes(d / "grf.csv");
  fs::remove(d / "grf.csv");
  EXPECT_TRUE(cache.exists(d / "./grf.csv"));  // read: its bytes are what the trial uses
  EXPECT_FALSE(FileCache().exists(d / "grf.csv"));
}

TEST(TrialFolder, MissingFileNamed) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "missing");
  write(d / "grf.csv", "time,Fx,Fy,Fz\n0,0,0,100\n0.001,0,0,101\n");
  try {
    load_trial_folder(d);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (d / "markers.csv").string());
    EXPECT_EQ(e.message(), "file not found");
  }
}

TEST(TrialFolder, MissingFolderNamed) {
  try {
    load_trial_folder("/nonexistent/quadwalk/trial");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/quadwalk/trial");
  }
}

// read_file_bytes: exactly the file's bytes (binary, larger than one read chunk), a clear
// message for a directory or a missing file, and files of unknown size (a pipe) read whole.
TEST(ReadFileBytes, ReturnsExactlyTheBytes) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "bytes");
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 131) % 256));
  write(d / "blob.bin", bytes);
  EXPECT_EQ(read_file_bytes(d / "blob.bin"), bytes);
  write(d / "empty.csv", "");
  EXPECT_EQ(read_file_bytes(d / "empty.csv"), "");
}

TEST(ReadFileBytes, NamesDirectoryAndMissingFile) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "bytes_errors");
  try {
    (void)read_file_bytes(d);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), d.string());
    EXPECT_EQ(e.message(), "is a directory, expected a file");
  }
  try {
    (void)read_file_bytes(d / "nope" / "grf.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "file not found");
  }
}

TEST(ReadFileBytes, ReadsAPipeOfUnknownSizeWhole) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "bytes_fifo");
  const fs::path fifo = d / "grf.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string text(100000, 'x');
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
  const std::string got = read_file_bytes(fifo);
  writer.join();
  EXPECT_EQ(got, text);
}
