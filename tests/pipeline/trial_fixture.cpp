#include "tests/pipeline/trial_fixture.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace quadwalk::fixture {

fs::path source_dir() {
  return QUADWALK_SOURCE_DIR;
}

fs::path copy_sample_trial(const testing::TempDir& tmp, const std::string& name) {
  const fs::path d = tmp / name;
  fs::create_directories(d);
  fs::copy(source_dir() / "sample_trials/dog3/trial_01", d, fs::copy_options::recursive);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

double truth_value(const fs::path& trial_dir, const std::string& key) {
  return YAML::LoadFile((trial_dir / "trial.yaml").string())["truth"][key].as<double>();
}

}  // namespace quadwalk::fixture
