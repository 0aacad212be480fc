#pragma once
// The input files of one trial, each read once into memory and hashed once: the one way the
// load stage reads files. The provenance chain (which decides whether stored results are
// fresh) and the readers (which record every source's SHA-256 in /raw) see the same bytes.
// A cache lives for one trial.

#include <filesystem>
#include <map>
#include <string>

namespace quadwalk {

// The whole file as bytes (std::ifstream); InputError naming the path if it cannot be read.
// FileCache::bytes uses it; call it directly only for a file read once outside a trial.
std::string read_file_bytes(const std::filesystem::path& path);

class FileCache {
 public:
  // The file's bytes, read on first use; InputError naming the path if it cannot be read
  // (not cached).
  const std::string& bytes(const std::filesystem::path& path);
  // Lower-case hex SHA-256 of bytes(path), computed on first use.
  const std::string& sha256(const std::filesystem::path& path);
  // True when the file was read (its bytes are what the trial uses); else asks the file system.
  bool exists(const std::filesystem::path& path) const;

 private:
  struct Entry {
    std::string bytes;
    std::string sha256;  // empty until asked for
  };
  std::map<std::string, Entry> files_;
};

}  // namespace quadwalk
