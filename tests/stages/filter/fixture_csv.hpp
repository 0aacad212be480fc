#pragma once
// Reads the CSV fixtures written by scripts/make_filter_fixtures.py (header line, comma separated,
// lines starting with '#' are comments).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadwalk::test {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t index(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error("fixture has no column '" + name + "'");
  }
  Eigen::VectorXd column(const std::string& name) const {
    const std::size_t k = index(name);
    Eigen::VectorXd v(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      v[static_cast<Eigen::Index>(r)] = std::stod(rows[r].at(k));
    }
    return v;
  }
};

inline std::string filter_fixture_path(const std::string& file) {
  return std::string(QUADWALK_SOURCE_DIR) + "/tests/fixtures/filter/" + file;
}

inline Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open fixture " + path);
  Csv csv;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    if (csv.header.empty()) {
      csv.header = fields;
    } else {
      csv.rows.push_back(fields);
    }
  }
  return csv;
}

}  // namespace quadwalk::test
