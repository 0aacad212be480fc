#include "stages/load/plain_text.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "stages/common/errors.hpp"
#include "stages/load/csv_table.hpp"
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

std::string without_truth_block(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool in_truth = false;
  bool found = false;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool last = end == std::string_view::npos;
    if (last) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    const bool top_level = !line.empty() && line.front() != ' ' && line.front() != '\t' &&
                           line.front() != '#' && line.front() != '\r';
    if (in_truth && top_level) in_truth = false;
    if (!in_truth && !found && line.substr(0, 6) == "truth:") {
      // Only a block mapping (nothing but a comment after the colon) is blanked: a flow
      // value, an anchor or a tag could be needed elsewhere.
      std::string_view rest = line.substr(6);
      while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
      if (rest.empty() || rest.front() == '#' || rest.front() == '\r') {
        out += "truth:";
        in_truth = true;
        found = true;
      } else {
        out += line;
      }
    } else if (!in_truth) {
      out += line;
    }
    if (!last) out += '\n';
    pos = end + 1;
  }
  return out;
}

TrialMeta parse_trial_yaml(std::string_view text, const std::string& file,
                           std::vector<std::string>& warnings) {
  YAML::Node root;
  try {
    // The truth block (synthetic trials; processing never reads it) is most of the file and
    // most of yaml-cpp's time: it is parsed as empty, every line kept so that line numbers
    // stay those of the file. Should the rest then not parse, the whole text is parsed, so a
    // fault is reported exactly as before.
    try {
      root = YAML::Load(without_truth_block(text));
    } catch (const YAML::Exception&) {
      root = YAML::Load(std::string(text));
    }
  } catch (const YAML::Exception& e) {
    throw InputError(file, "not valid YAML: " + e.msg, e.mark.line + 1, e.mark.column + 1);
  }
  TrialMeta meta;
  if (!root || root.IsNull()) return meta;
  if (!root.IsMap()) {
    throw InputError(file, "expected a mapping of keys (dog, speed_label, notes, truth)",
                     root.Mark().line + 1);
  }
  for (const auto& kv : root) {
    const long line = kv.first.Mark().line + 1;
    // A complex or empty key (`? [a, b]`, `: x`) is no key of ours; as<std::string>() would
    // throw yaml-cpp's BadConversion, which names neither the file nor the line (fuzz finding).
    if (!kv.first.IsScalar()) {
      throw InputError(file, "expected a plain text key (dog, speed_label, notes, truth)", line,
                       kv.first.Mark().column + 1);
    }
    const std::string key = kv.first.Scalar();
    auto scalar = [&](std::string& out) {
      if (!kv.second.IsScalar()) {
        throw InputError(file, "expected a text value", line, kv.first.Mark().column + 1, key);
      }
      out = kv.second.as<std::string>();
    };
    if (key == "dog") {
      scalar(meta.dog);
    } else if (key == "speed_label") {
      scalar(meta.speed_label);
    } else if (key == "notes") {
      scalar(meta.notes);
    } else if (key == "truth") {
      // Written by synthetic generators for tests; processing never reads it.
    } else {
      warnings.push_back(file + ":" + std::to_string(line) + ": unknown key '" + key +
                         "' ignored (known: dog, speed_label, notes, truth)");
    }
  }
  return meta;
}

}  // namespace quadwalk
