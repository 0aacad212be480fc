// Replays inputs through a fuzz target's LLVMFuzzerTestOneInput without libFuzzer, for the
// regression tests (tests/robustness/CMakeLists.txt): every file under the given folders (or
// the given files). A crash fails the test; so does an uncaught exception (the target lets only
// quadwalk's own errors pass).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else if (fs::exists(p)) {
      files.push_back(p);
    }
  }
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    std::cout << "replayed " << f.string() << " (" << bytes.size() << " bytes)\n";
  }
  std::cout << files.size() << " input(s) replayed, none crashed\n";
  return 0;
}
