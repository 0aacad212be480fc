// `quadwalk convert FILE [FILE...] -o TRIAL_DIR`: one lab trial (a C3D, a QTM
// TSV set, or an OpenSim .trc/.mot pair) written in the plain-text trial
// format: grf.csv (total force on the animal, then each plate's) and
// markers.csv (every marker, metres).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/lab_up_option.hpp"
#include "pipeline/lib/output_file.hpp"
#include "stages/common/errors.hpp"
#include "stages/load/lab_files.hpp"

namespace quadwalk::cli {
namespace {

std::string num(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Names that survive the CSV header: no commas, unique.
std::vector<std::string> csv_names(const std::vector<std::string>& names,
                                   std::vector<std::string>& warnings) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& n0 : names) {
    std::string n = n0;
    for (char& c : n) {
      if (c == ',' || c == '\n' || c == '\r') c = '_';
    }
    if (n != n0) warnings.push_back("marker '" + n0 + "' written as '" + n + "'");
    std::string u = n;
    for (int k = 2; seen.count(u); ++k) u = n + "_" + std::to_string(k);
    if (u != n) warnings.push_back("duplicate marker name '" + n + "' written as '" + u + "'");
    seen.insert(u);
    out.push_back(u);
  }
  return out;
}

}  // namespace

void add_convert_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> files;
    std::string out_dir;
    std::string lab_up = "auto";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Write a lab trial (C3D, QTM TSV set, or .trc + .mot) as grf.csv + markers.csv");
  sub->add_option("FILE", opt->files, "the trial's files")->required();
  sub->add_option("-o,--out", opt->out_dir, "the trial folder to write")->required();
  add_lab_up_option(sub, opt->lab_up);
  sub->callback([opt, &exit_code] {
    std::vector<std::filesystem::path> files(opt->files.begin(), opt->files.end());
    LoadOptions options;
    options.plates = lab_up_params(opt->lab_up);
    Raw raw = load_lab_files(files, options);
    std::filesystem::create_directories(opt->out_dir);
    const std::filesystem::path dir(opt->out_dir);

    std::string g = "time,Fx,Fy,Fz";
    for (std::size_t p = 0; p < raw.plate_force_N.size(); ++p) {
      const std::string k = std::to_string(p + 1);
      g += ",Fx_" + k + ",Fy_" + k + ",Fz_" + k;
    }
    g += "\n";
    for (Eigen::Index i = 0; i < raw.force_N.rows(); ++i) {
      g += num(raw.force_t0_s + static_cast<double>(i) / raw.force_rate_hz);
      for (int a = 0; a < 3; ++a) (g += ',') += num(raw.force_N(i, a));
      for (const auto& pf : raw.plate_force_N) {
        for (int a = 0; a < 3; ++a) (g += ',') += num(pf(i, a));
      }
      g += "\n";
    }
    write_file_atomically(dir / "grf.csv", g);

    const std::vector<std::string> names = csv_names(raw.marker_names, raw.warnings);
    std::string m = "time";
    for (const auto& n : names) m += "," + n + "_x," + n + "_y," + n + "_z";
    m += "\n";
    const Eigen::Index nm = raw.markers_m.empty() ? 0 : raw.markers_m.front().rows();
    for (Eigen::Index i = 0; i < nm; ++i) {
      m += num(raw.marker_t0_s + static_cast<double>(i) / raw.marker_rate_hz);
      for (const auto& pos : raw.markers_m) {
        for (int a = 0; a < 3; ++a) (m += ',') += num(pos(i, a));
      }
      m += "\n";
    }
    write_file_atomically(dir / "markers.csv", m);
    for (const auto& w : raw.warnings) std::cerr << "quadwalk: " << w << "\n";
    std::cerr << "quadwalk: wrote " << (dir / "grf.csv").string() << " (" << raw.force_N.rows()
              << " samples at " << raw.force_rate_hz << " Hz, " << raw.plate_force_N.size()
              << " plate(s)) and " << (dir / "markers.csv").string() << " (" << names.size()
              << " markers, " << nm << " frames at " << raw.marker_rate_hz << " Hz)\n";
    exit_code = 0;
  });
}

}  // namespace quadwalk::cli
