#include "stages/load/file_cache.hpp"

#include "stages/common/sha256.hpp"
#include "stages/load/trial_folder.hpp"

namespace quadwalk {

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
