#pragma once
// The input files of one trial, each read once and hashed once. The provenance chain (which
// decides whether stored results are fresh) and the loader (which records every source's
// SHA-256 in /raw) both need the digest of the same bytes; reading and hashing every file
// twice cost ~0.4 ms of a ~4 ms trial (docs/performance.md). A cache lives for one trial.

#include <filesystem>
#include <map>
#include <string>

namespace quadwalk {

class FileCache {
 public:
  // The file's bytes; InputError naming the path if it cannot be read (not cached).
  const std::string& bytes(const std::filesystem::path& path);
  // Lower-case hex SHA-256 of bytes(path).
  const std::string& sha256(const std::filesystem::path& path);
  // True when the file was read (so it exists as a readable file); else asks the file system.
  // Saves a system call per input (~5 us each on the benchmark VMs).
  bool exists(const std::filesystem::path& path) const;

 private:
  struct Entry {
    std::string bytes;
    std::string sha256;  // empty until asked for
  };
  std::map<std::string, Entry> files_;
};

}  // namespace quadwalk
