#pragma once
// The load stage's output: a faithful model of what the trial's files hold,
// before any processing. Samples are uniform: sample i of a record is at
// t0_s + i / rate_hz on the clock shared by the force and marker files.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace quadwalk {

struct SourceFile {
  std::string path;    // as given to the loader
  std::string sha256;  // hex digest of the file's bytes
};

// trial.yaml (optional). The `truth:` block of synthetic trials is parsed with the rest of the
// file and ignored: processing must not see what the generator put in.
struct TrialMeta {
  std::string dog;
  std::string speed_label;
  std::string notes;
};

struct Raw {
  // grf.csv: force on the dog from the ground, lab axes, N. Rows = samples,
  // columns = Fx, Fy, Fz. NaN = missing sample.
  double force_rate_hz = 0.0;
  double force_t0_s = 0.0;
  Eigen::MatrixXd force_N;

  // markers.csv: one M x 3 matrix (x, y, z in m, lab axes) per marker, in the
  // order of the file's header. NaN = missing (occluded).
  double marker_rate_hz = 0.0;
  double marker_t0_s = 0.0;
  std::vector<std::string> marker_names;
  std::vector<Eigen::MatrixXd> markers_m;

  // Lab files with several force plates (C3D, QTM TSV, OpenSim .mot): each
  // plate's force on the dog (samples x 3, lab axes, N; they sum to force_N)
  // and its centre of pressure (samples x 3, lab axes, m; NaN where the
  // plate's vertical force is below the COP threshold). Empty for grf.csv.
  std::vector<Eigen::MatrixXd> plate_force_N;
  std::vector<Eigen::MatrixXd> plate_cop_m;

  // The files the markers and the force came from, as given to the loader: for C3D both are
  // the .c3d; QTM: the 3D export and the first plate's force export; OpenSim: the .trc and the
  // .mot; plain text: markers.csv and grf.csv. Errors about a marker or the force name these.
  std::string markers_file;
  std::string force_file;

  // Every file read for the trial (the above and trial.yaml), with its SHA-256.
  std::vector<SourceFile> sources;
  TrialMeta meta;
  std::vector<std::string> warnings;  // non-fatal findings, for the log

  // Index of the marker called `name`, if present.
  std::optional<std::size_t> marker_index(const std::string& name) const;
  double force_t_end_s() const {
    return force_t0_s + static_cast<double>(force_N.rows() - 1) / force_rate_hz;
  }
};

}  // namespace quadwalk
