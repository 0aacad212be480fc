#include "stages/load/formats/plain_text/plain_text.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "stages/common/errors.hpp"
#include "stages/load/formats/plain_text/csv_table.hpp"
#include "stages/load/plausible.hpp"

namespace quadwalk {

ForceRecord parse_grf_csv(std::string_view text, const std::string& file) {
  const CsvTable table = parse_csv_table(text, file);
  const std::size_t it = table.require("time");
  const std::size_t cols[3] = {table.require("Fx"), table.require("Fy"), table.require("Fz")};
  const Sampling s = check_uniform_time(table, it);
  check_sampling_rate(s.rate_hz, RecordKind::force, file, table.line_of_row[1],
                      static_cast<long>(it + 1), "time");
  ForceRecord rec;
  rec.rate_hz = s.rate_hz;
  rec.t0_s = s.t0_s;
  const auto n = static_cast<Eigen::Index>(table.rows());
  rec.force_N.resize(n, 3);
  for (int c = 0; c < 3; ++c) {
    const std::vector<double>& v = table.values[cols[c]];
    for (Eigen::Index i = 0; i < n; ++i) rec.force_N(i, c) = v[static_cast<std::size_t>(i)];
  }
  return rec;
}

MarkerRecord parse_markers_csv(std::string_view text, const std::string& file) {
  const CsvTable table = parse_csv_table(text, file);
  const std::size_t it = table.require("time");
  // Group <name>_x/_y/_z columns by name, in order of first appearance.
  std::vector<std::string> names;
  std::map<std::string, std::array<long, 3>> axes;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const std::string& col = table.columns[c];
    if (c == it || col.size() < 3 || col[col.size() - 2] != '_') continue;
    const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(col.back())));
    const int a = axis == 'x' ? 0 : axis == 'y' ? 1 : axis == 'z' ? 2 : -1;
    if (a < 0) continue;
    const std::string name = col.substr(0, col.size() - 2);
    auto [pos, inserted] = axes.try_emplace(name, std::array<long, 3>{-1, -1, -1});
    if (inserted) names.push_back(name);
    pos->second[static_cast<std::size_t>(a)] = static_cast<long>(c);
  }
  if (names.empty()) {
    throw InputError(file, "no marker columns: expected <name>_x,<name>_y,<name>_z columns", 1);
  }
  for (const auto& name : names) {
    const auto& ax = axes[name];
    for (int a = 0; a < 3; ++a) {
      if (ax[static_cast<std::size_t>(a)] < 0) {
        throw InputError(file,
                         std::string("marker '") + name + "' has no column '" + name + "_" +
                             "xyz"[a] + "': a marker needs all three of _x,_y,_z",
                         1);
      }
    }
  }
  const Sampling s = check_uniform_time(table, it);
  check_sampling_rate(s.rate_hz, RecordKind::markers, file, table.line_of_row[1],
                      static_cast<long>(it + 1), "time");
  // Positions are in metres (docs/stages/load.md); a coordinate of hundreds of metres is a
  // file in millimetres, which would otherwise fail much later, at contact detection.
  for (const auto& name : names) {
    for (int a = 0; a < 3; ++a) {
      const auto c = static_cast<std::size_t>(axes[name][static_cast<std::size_t>(a)]);
      const std::vector<double>& v = table.values[c];
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!(std::abs(v[i]) > kMarkerMaxAbs_m)) continue;  // NaN (missing) passes
        char buf[64];
        std::snprintf(buf, sizeof buf, "%g", v[i]);
        throw InputError(file,
                         std::string("marker position ") + buf +
                             " m is not plausible (positions are in metres; a lab is tens of "
                             "metres at most): is the file in millimetres? divide by 1000",
                         table.line_of_row[i], static_cast<long>(c + 1), table.columns[c]);
      }
    }
  }
  MarkerRecord rec;
  rec.rate_hz = s.rate_hz;
  rec.t0_s = s.t0_s;
  rec.names = names;
  const auto n = static_cast<Eigen::Index>(table.rows());
  for (const auto& name : names) {
    Eigen::MatrixXd p(n, 3);
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& v =
          table.values[static_cast<std::size_t>(axes[name][static_cast<std::size_t>(a)])];
      for (Eigen::Index i = 0; i < n; ++i) p(i, a) = v[static_cast<std::size_t>(i)];
    }
    // A sample is missing unless all three coordinates are present.
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::isnan(p(i, 0)) || std::isnan(p(i, 1)) || std::isnan(p(i, 2))) {
        p.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
    rec.positions_m.push_back(std::move(p));
  }
  return rec;
}

}  // namespace quadwalk
