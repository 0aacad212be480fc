#include "stages/load/file_cache.hpp"

#include <fstream>

#include "stages/common/errors.hpp"
#include "stages/common/sha256.hpp"

namespace quadwalk {

std::string read_file_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(path.string(), "file not found");
  if (std::filesystem::is_directory(status)) {
    throw InputError(path.string(), "is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file for reading");
  // One read into a string of the file's size, then whatever is left (a file that grew, or
  // one whose size is unknown, e.g. a pipe, which cannot seek).
  std::string bytes;
  const auto end = in.rdbuf()->pubseekoff(0, std::ios::end, std::ios::in);
  if (end > 0 && in.rdbuf()->pubseekpos(0, std::ios::in) == 0) {
    bytes.resize(static_cast<std::size_t>(end));
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
  }
  char chunk[65536];
  while (in) {
    in.read(chunk, sizeof chunk);
    bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(path.string(), "read error");
  return bytes;
}

const std::string& FileCache::bytes(const std::filesystem::path& path) {
  const std::string key = path.lexically_normal().string();
  auto it = files_.find(key);
  if (it == files_.end()) it = files_.emplace(key, Entry{read_file_bytes(path), {}}).first;
  return it->second.bytes;
}

const std::string& FileCache::sha256(const std::filesystem::path& path) {
  bytes(path);
  Entry& e = files_.at(path.lexically_normal().string());
  if (e.sha256.empty()) e.sha256 = sha256_hex(e.bytes);
  return e.sha256;
}

bool FileCache::exists(const std::filesystem::path& path) const {
  if (files_.count(path.lexically_normal().string()) != 0) return true;
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

}  // namespace quadwalk
