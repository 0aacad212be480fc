// `quadwalk inspect FILE [--json]`: what a reader found in one lab file (C3D,
// QTM TSV, OpenSim .trc/.mot, or a plain-text .csv), as stored.

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/lab_up_option.hpp"
#include "stages/common/errors.hpp"
#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/c3d/c3d_forceplate.hpp"
#include "stages/load/formats/opensim/opensim.hpp"
#include "stages/load/formats/plain_text/csv_table.hpp"
#include "stages/load/formats/qtm_tsv/qtm_tsv.hpp"
#include "stages/load/lab_files.hpp"
#include "stages/load/trial_folder.hpp"

namespace quadwalk::cli {
namespace {

using nlohmann::json;

json inspect_c3d(const std::string& path, const ForcePlateParams& params) {
  const c3d::C3dFile f = c3d::read_c3d(path);
  json j;
  j["format"] = "c3d";
  j["processor"] = c3d::processor_name(f.processor);
  j["storage"] = f.float_storage ? "float" : "int16";
  j["point_rate_hz"] = f.point_rate_hz;
  j["analog_rate_hz"] = f.analog_rate_hz;
  j["samples_per_frame"] = f.samples_per_frame;
  j["first_frame"] = f.first_frame;
  j["last_frame"] = f.last_frame;
  j["point_units"] = f.point_units;
  j["markers"] = f.point_labels;
  j["analog_channels"] = f.analog_labels;
  // The plates as the load stage computes them: what the policies did to each (docs/formats.md).
  const c3d::PlateForces pf = c3d::compute_plate_forces(f, params);
  json plates = json::array();
  for (const auto& p : pf.plates) {
    json e = {{"type", p.desc.type},
              {"channels", p.desc.channels},
              {"usable", p.usable()},
              {"baseline_subtracted", p.baseline_subtracted},
              {"negated", p.negated}};
    if (!p.usable()) e["problem"] = p.problem;
    plates.push_back(std::move(e));
  }
  j["plates"] = plates;
  j["lab_up"] = std::string(to_string(pf.lab_up));
  std::vector<std::string> warnings = f.warnings;
  warnings.insert(warnings.end(), pf.warnings.begin(), pf.warnings.end());
  j["warnings"] = warnings;
  return j;
}

json inspect_qtm(const std::string& path, const std::string& text, bool force) {
  json j;
  j["format"] = "qtm-tsv";
  if (force) {
    const qtm::PlateForce p = qtm::parse_force(text, path);
    j["point_rate_hz"] = nullptr;
    j["analog_rate_hz"] = p.rate_hz;
    j["first_frame"] = p.sample.empty() ? p.first_sample : p.sample.front();
    j["last_frame"] = p.sample.empty() ? p.first_sample - 1 : p.sample.back();
    j["markers"] = json::array();
    j["analog_channels"] = {"Force_X",  "Force_Y", "Force_Z", "Moment_X", "Moment_Y",
                            "Moment_Z", "COP_X",   "COP_Y",   "COP_Z"};
    j["plates"] = json::array({{{"type", p.plate_type},
                                {"name", p.plate_name},
                                {"channels", {1, 2, 3, 4, 5, 6, 7, 8, 9}},
                                {"local_coordinates", p.local_coordinates}}});
  } else {
    const qtm::Markers3d m = qtm::parse_markers_3d(text, path);
    j["point_rate_hz"] = m.rate_hz;
    j["analog_rate_hz"] = nullptr;
    j["first_frame"] = m.frame.empty() ? 1 : m.frame.front();
    j["last_frame"] = m.frame.empty() ? m.frames : m.frame.back();
    j["markers"] = m.names;
    j["analog_channels"] = json::array();
    j["plates"] = json::array();
    j["point_units"] = "mm";
  }
  return j;
}

json inspect_trc(const std::string& path, const std::string& text) {
  const opensim::Trc t = opensim::parse_trc(text, path);
  json j;
  j["format"] = "trc";
  j["point_rate_hz"] = t.rate_hz;
  j["analog_rate_hz"] = nullptr;
  j["first_frame"] = t.frame.empty() ? 0 : t.frame.front();
  j["last_frame"] = t.frame.empty() ? 0 : t.frame.back();
  j["data_rate_hz"] = t.data_rate_hz;
  j["start_time_s"] = t.time_s.empty() ? json(nullptr) : json(t.time_s.front());
  j["end_time_s"] = t.time_s.empty() ? json(nullptr) : json(t.time_s.back());
  j["point_units"] = t.units;
  j["markers"] = t.names;
  j["analog_channels"] = json::array();
  j["plates"] = json::array();
  j["warnings"] = t.warnings;
  return j;
}

json inspect_mot(const std::string& path, const std::string& text) {
  const opensim::Mot m = opensim::parse_mot(text, path);
  json j;
  j["format"] = "mot";
  const long ct = m.column("time");
  double rate = 0.0;
  if (ct >= 0 && m.data.rows() > 1) {
    const double span = m.data(m.data.rows() - 1, ct) - m.data(0, ct);
    if (span > 0.0) rate = static_cast<double>(m.data.rows() - 1) / span;
  }
  j["point_rate_hz"] = nullptr;
  j["analog_rate_hz"] = rate;
  j["first_frame"] = 1;
  j["last_frame"] = m.data.rows();
  j["markers"] = json::array();
  j["analog_channels"] = m.columns;
  json plates = json::array();
  for (std::size_t c = 0; c < m.columns.size(); ++c) {
    const std::string& l = m.columns[c];
    if (!l.ends_with("_vx")) continue;
    const std::string base = l.substr(0, l.size() - 1);
    std::vector<long> ch;
    for (const char* s : {"x", "y", "z"}) ch.push_back(m.column(base + s) + 1);
    std::string pbase = base;
    pbase.back() = 'p';
    for (const char* s : {"x", "y", "z"}) ch.push_back(m.column(pbase + s) + 1);
    plates.push_back(
        {{"type", "opensim"}, {"name", base.substr(0, base.size() - 2)}, {"channels", ch}});
  }
  j["plates"] = plates;
  j["in_degrees"] = m.in_degrees;
  return j;
}

json inspect_csv(const std::string& path, const std::string& text) {
  const CsvTable t = parse_csv_table(text, path);
  json j;
  j["format"] = "csv";
  j["columns"] = t.columns;
  double rate = 0.0;
  const long it = t.find("time");
  if (it >= 0) rate = check_uniform_time(t, static_cast<std::size_t>(it)).rate_hz;
  const bool grf = t.find("Fz") >= 0;
  std::vector<std::string> markers;
  for (const auto& c : t.columns) {
    if (c.size() > 2 && (c.ends_with("_x") || c.ends_with("_X")))
      markers.push_back(c.substr(0, c.size() - 2));
  }
  j["point_rate_hz"] = grf ? json(nullptr) : json(rate);
  j["analog_rate_hz"] = grf ? json(rate) : json(nullptr);
  j["first_frame"] = 1;
  j["last_frame"] = t.rows();
  j["markers"] = grf ? std::vector<std::string>{} : markers;
  j["analog_channels"] = grf ? t.columns : std::vector<std::string>{};
  j["plates"] = json::array();
  return j;
}

void print_text(const json& j) {
  for (const auto& [k, v] : j.items()) {
    if (v.is_array()) {
      std::cout << k << " (" << v.size() << "):";
      for (const auto& e : v) std::cout << " " << (e.is_string() ? e.get<std::string>() : e.dump());
      std::cout << "\n";
    } else {
      std::cout << k << ": " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
    }
  }
}

}  // namespace

void add_inspect_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string file;
    bool json = false;
    std::string lab_up = "auto";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "inspect", "Print what a reader finds in one lab file (C3D, QTM TSV, TRC, MOT, CSV)");
  sub->add_option("FILE", opt->file, "the file")->required();
  sub->add_flag("--json", opt->json, "print one JSON object");
  add_lab_up_option(sub, opt->lab_up);
  sub->callback([opt, &exit_code] {
    const std::string text = read_file_bytes(opt->file);
    json j;
    switch (sniff_lab_format(opt->file, text)) {
      case LabFormat::c3d:
        j = inspect_c3d(opt->file, lab_up_params(opt->lab_up));
        break;
      case LabFormat::qtm_3d:
        j = inspect_qtm(opt->file, text, false);
        break;
      case LabFormat::qtm_force:
        j = inspect_qtm(opt->file, text, true);
        break;
      case LabFormat::trc:
        j = inspect_trc(opt->file, text);
        break;
      case LabFormat::mot:
        j = inspect_mot(opt->file, text);
        break;
      case LabFormat::csv:
        j = inspect_csv(opt->file, text);
        break;
      case LabFormat::unknown:
        throw InputError(opt->file, "not a C3D, QTM TSV, TRC, MOT or CSV file");
    }
    if (!j.contains("warnings")) j["warnings"] = json::array();
    if (opt->json) {
      std::cout << j.dump() << "\n";
    } else {
      print_text(j);
    }
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
