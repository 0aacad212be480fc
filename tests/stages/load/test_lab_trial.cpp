// QTM TSV and OpenSim readers on the real-data folder's files, when present (the
// README's facts read back), the lab files into Raw, the trial folder's rule
// for picking a reader, and the round trip plain text -> C3D -> Raw.

#include "stages/load/lab_files.hpp"

#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"

#include "tests/stages/load/real_files.hpp"

#include <sstream>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "stages/common/errors.hpp"
#include "stages/load/formats/opensim/opensim.hpp"
#include "stages/load/formats/qtm_tsv/qtm_tsv.hpp"
#include "stages/load/trial_folder.hpp"
#include "tests/support/c3d_writer.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::shared_data;

namespace {

fs::path qtm_dir() {
  return shared_data() / "qtm-tsv";
}
fs::path osim_dir() {
  return shared_data() / "opensim-models";
}

// A folder `name` inside the test's own temporary folder (removed when the test ends).
fs::path make_dir(const quadwalk::testing::TempDir& tmp, const std::string& name) {
  const fs::path d = tmp / name;
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

const std::string* hv(const qtm::TsvHeader& h, const char* key) {
  return h.find(key);
}

// A plain-text trial: force at 1000 Hz, two markers at 250 Hz, one gap.
void write_plain_trial(const fs::path& d) {
  std::string g = "time,Fx,Fy,Fz\n";
  for (int i = 0; i < 400; ++i) {
    const double t = i / 1000.0;
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.3f,%.4f,%.4f,%.4f\n", t, 10.0 * std::sin(20 * t), -2.0 + t,
                  200.0 + 50.0 * std::sin(15 * t));
    g += buf;
  }
  std::string m = "time,trunk_x,trunk_y,trunk_z,LH_x,LH_y,LH_z\n";
  for (int i = 0; i < 100; ++i) {
    const double t = i / 250.0;
    char buf[160];
    if (i == 40) {
      std::snprintf(buf, sizeof buf, "%.4f,%.5f,%.5f,%.5f,,,\n", t, 0.1 + 1.2 * t, 0.02, 0.55);
    } else {
      std::snprintf(buf, sizeof buf, "%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n", t, 0.1 + 1.2 * t, 0.02,
                    0.55, -0.3 + t, 0.09, 0.01);
    }
    m += buf;
  }
  write(d / "grf.csv", g);
  write(d / "markers.csv", m);
}

}  // namespace

// --- Qualisys QTM TSV -----------------------------------------------------------

TEST(QtmTsvReal, MarkerExportFacts) {
  SKIP_WITHOUT_SHARED();
  const fs::path p = qtm_dir() / "trial_0013_G2.tsv";
  const std::string text = read_file_bytes(p);
  EXPECT_EQ(text.find('\r'), std::string::npos);  // LF line ends
  EXPECT_EQ(sniff_lab_format(p, text), LabFormat::qtm_3d);
  const qtm::Markers3d m = qtm::parse_markers_3d(text, p.string());
  EXPECT_EQ(m.header.entries.size(), 10u);  // + the column-header row = 11 header lines
  EXPECT_EQ(*hv(m.header, "NO_OF_FRAMES"), "232");
  EXPECT_EQ(*hv(m.header, "NO_OF_CAMERAS"), "14");
  EXPECT_EQ(*hv(m.header, "NO_OF_MARKERS"), "19");
  EXPECT_EQ(*hv(m.header, "NO_OF_ANALOG"), "0");
  EXPECT_EQ(*hv(m.header, "TIME_STAMP"), "2022-09-29, 11:56:00");
  EXPECT_EQ(*hv(m.header, "DATA_INCLUDED"), "3D");
  EXPECT_DOUBLE_EQ(m.rate_hz, 200.0);
  EXPECT_EQ(m.frames, 232);
  ASSERT_EQ(m.names.size(), 19u);
  EXPECT_EQ(m.names[0], "1 - Head");
  EXPECT_EQ(m.names[18], "19 - R_Toe_II");
  EXPECT_EQ(m.frame.front(), 3162);
  EXPECT_EQ(m.frame.back(), 3393);
  EXPECT_DOUBLE_EQ(m.time_s.front(), 15.805);
  EXPECT_NEAR(m.positions_mm[0](0, 0), -65.231, 1e-9);
  EXPECT_NEAR(m.positions_mm[0](0, 2), 1568.354, 1e-9);
  // The first data row is line 12 (11 header lines): a bad field there is named so.
  std::string bad = text;
  bad.replace(bad.find("-65.231"), 7, "-65.2x1");
  try {
    qtm::parse_markers_3d(bad, "bad.tsv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 12);
    EXPECT_EQ(e.column(), 3);
  }
}

TEST(QtmTsvReal, MissingLastMarkerEndsTheRowInEmptyFields) {
  // An occluded last marker leaves a row ending in tabs: its fields are there
  // (missing), not absent; a row cut short is still an error.
  SKIP_WITHOUT_SHARED();
  const std::string text = read_file_bytes(qtm_dir() / "trial_0013_G2.tsv");
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  const std::size_t row = 11;  // line 12, the first data row
  const std::size_t cut = [&] {
    std::size_t p = lines[row].size();
    for (int k = 0; k < 3; ++k) p = lines[row].rfind('\t', p - 1);
    return p;
  }();
  auto rebuild = [&](const std::string& replaced) {
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) out += (i == row ? replaced : lines[i]) + "\n";
    return out;
  };
  const qtm::Markers3d m =
      qtm::parse_markers_3d(rebuild(lines[row].substr(0, cut) + "\t\t\t"), "gap.tsv");
  EXPECT_TRUE(m.positions_mm[18].row(0).hasNaN());
  EXPECT_FALSE(m.positions_mm[18].row(1).hasNaN());
  EXPECT_NEAR(m.positions_mm[0](0, 0), -65.231, 1e-9);
  try {
    qtm::parse_markers_3d(rebuild(lines[row].substr(0, cut)), "cut.tsv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 12);
  }
}

TEST(QtmTsvReal, ForceExportFacts) {
  SKIP_WITHOUT_SHARED();
  const fs::path p = qtm_dir() / "trial_0013_G2_f_1.tsv";
  const std::string text = read_file_bytes(p);
  EXPECT_EQ(sniff_lab_format(p, text), LabFormat::qtm_force);
  const qtm::PlateForce f = qtm::parse_force(text, p.string());
  EXPECT_EQ(*hv(f.header, "NO_OF_SAMPLES"), "232");
  EXPECT_DOUBLE_EQ(f.rate_hz, 200.0);
  EXPECT_EQ(f.first_sample, 3162);
  EXPECT_EQ(f.plate_type, "Amti");
  EXPECT_EQ(f.plate_name, "Force-plate 1");
  EXPECT_TRUE(f.local_coordinates);
  EXPECT_DOUBLE_EQ(f.length_mm, 508.0);
  EXPECT_DOUBLE_EQ(f.width_mm, 463.55);
  EXPECT_NEAR(f.corners_mm(0, 0), -88.329201, 1e-9);
  EXPECT_NEAR(f.corners_mm(1, 3), 572.864990, 1e-9);
  ASSERT_EQ(f.sample.size(), 232u);
  EXPECT_EQ(f.sample.front(), 3162);
  EXPECT_NEAR(f.force_N.col(2).maxCoeff(), 713.4, 0.05);
  EXPECT_NEAR(f.cop_mm(0, 0), 30.884924, 1e-9);
}

TEST(QtmTsvReal, PairIntoRaw) {
  SKIP_WITHOUT_SHARED();
  const Raw raw =
      load_lab_files({qtm_dir() / "trial_0013_G2_f_1.tsv", qtm_dir() / "trial_0013_G2.tsv"});
  EXPECT_DOUBLE_EQ(raw.marker_rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(raw.force_rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(raw.marker_t0_s, 15.805);
  EXPECT_DOUBLE_EQ(raw.force_t0_s, 15.805);
  EXPECT_EQ(raw.marker_names[0], "1 - Head");
  EXPECT_NEAR(raw.markers_m[0](0, 2), 1.568354, 1e-12);  // mm -> m
  ASSERT_EQ(raw.plate_force_N.size(), 1u);
  // The plate's z axis points down (corners): the force on the plate, +713.4
  // N in local z, is the animal pushed up by 713.4 N in lab z.
  EXPECT_NEAR(raw.force_N(0, 2), 713.382039, 1e-9);
  EXPECT_NEAR(raw.force_N.col(2).maxCoeff(), 713.4, 0.05);
  EXPECT_TRUE(raw.warnings.empty());
  // COP in lab axes: on the plate (x -594..-88 mm, y 114..574 mm).
  EXPECT_GT(raw.plate_cop_m[0](0, 0), -0.594);
  EXPECT_LT(raw.plate_cop_m[0](0, 0), -0.088);
  EXPECT_GT(raw.plate_cop_m[0](0, 1), 0.114);
  EXPECT_LT(raw.plate_cop_m[0](0, 1), 0.574);
  ASSERT_EQ(raw.sources.size(), 2u);
  EXPECT_EQ(raw.sources[1].sha256.substr(0, 16), "607b5b49952abdea");
  EXPECT_EQ(raw.sources[0].sha256.substr(0, 16), "f4d5159ca237cd65");
}

// --- OpenSim --------------------------------------------------------------------

TEST(OpenSimReal, TrcFacts) {
  SKIP_WITHOUT_SHARED();
  const fs::path p = osim_dir() / "subject01_walk1.trc";
  const std::string text = read_file_bytes(p);
  EXPECT_EQ(sniff_lab_format(p, text), LabFormat::trc);
  const opensim::Trc t = opensim::parse_trc(text, p.string());
  EXPECT_EQ(t.path_file_type, "4");
  EXPECT_DOUBLE_EQ(t.rate_hz, 60.0);
  EXPECT_EQ(*t.find("NumFrames"), "151");
  EXPECT_EQ(*t.find("NumMarkers"), "41");
  EXPECT_EQ(t.units, "mm");
  EXPECT_EQ(t.names.size(), 41u);
  EXPECT_EQ(t.names[0], "R.ASIS");
  EXPECT_EQ(t.time_s.size(), 151u);
  EXPECT_DOUBLE_EQ(t.time_s.front(), 0.0);
  EXPECT_NEAR(t.time_s.back(), 2.5, 1e-9);
  EXPECT_NEAR(t.positions[0](0, 1), 1055.27502, 1e-9);
}

TEST(OpenSimReal, MotFacts) {
  SKIP_WITHOUT_SHARED();
  const fs::path p = osim_dir() / "subject01_walk1_grf.mot";
  const std::string text = read_file_bytes(p);
  EXPECT_EQ(sniff_lab_format(p, text), LabFormat::mot);
  const opensim::Mot m = opensim::parse_mot(text, p.string());
  EXPECT_EQ(m.name, "subject01_walk1_grf.mot");
  EXPECT_EQ(m.data.rows(), 1501);
  EXPECT_EQ(m.data.cols(), 19);
  EXPECT_TRUE(m.in_degrees);
  EXPECT_EQ(m.columns[1], "ground_force_vx");
  EXPECT_EQ(m.columns[7], "1_ground_force_vx");
  EXPECT_EQ(m.columns[13], "ground_torque_x");
  EXPECT_DOUBLE_EQ(m.data(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(m.data(1500, 0), 2.5);
  EXPECT_DOUBLE_EQ(m.data(1, 0), 0.0017);  // rounded to 4 decimals
  EXPECT_NEAR(m.data.col(2).maxCoeff(), 805.0, 3.0);
  EXPECT_NEAR(m.data.col(8).maxCoeff(), 811.0, 3.0);
  // COP in metres: within a couple of metres of the origin.
  EXPECT_LT(m.data.col(4).cwiseAbs().maxCoeff(), 3.0);
}

TEST(OpenSimReal, PairIntoRawWithZUp) {
  SKIP_WITHOUT_SHARED();
  const Raw raw =
      load_lab_files({osim_dir() / "subject01_walk1.trc", osim_dir() / "subject01_walk1_grf.mot"});
  EXPECT_DOUBLE_EQ(raw.marker_rate_hz, 60.0);
  EXPECT_NEAR(raw.force_rate_hz, 600.0, 1e-9);  // 1500 intervals over 2.5 s
  ASSERT_EQ(raw.plate_force_N.size(), 2u);
  // OpenSim's y (up) is quadwalk's z; its z is quadwalk's -y.
  EXPECT_NEAR(raw.plate_force_N[0].col(2).maxCoeff(), 805.0, 3.0);
  EXPECT_NEAR(raw.plate_force_N[1].col(2).maxCoeff(), 811.0, 3.0);
  EXPECT_NEAR(raw.plate_force_N[0](0, 1), 47.44870554, 1e-9);
  EXPECT_NEAR(raw.markers_m[0](0, 2), 1.05527502, 1e-12);
  EXPECT_NEAR(raw.markers_m[0](0, 1), -0.17078198, 1e-12);
  EXPECT_LT((raw.force_N - raw.plate_force_N[0] - raw.plate_force_N[1]).cwiseAbs().maxCoeff(),
            1e-9);
  EXPECT_TRUE(raw.warnings.empty());
}

// --- The trial folder's reader choice, and the round trip --------------------

TEST(LabTrial, RoundTripPlainTextThroughC3d) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path plain = make_dir(tmp, "plain");
  write_plain_trial(plain);
  const Raw a = load_trial_folder(plain);
  for (c3d::Processor proc : {c3d::Processor::intel, c3d::Processor::dec, c3d::Processor::mips}) {
    SCOPED_TRACE(c3d::processor_name(proc));
    const fs::path d = make_dir(tmp, std::string("c3d_") + c3d::processor_name(proc));
    write(d / "trial.c3d", c3d::write_raw_as_c3d(a, proc));
    const Raw b = load_trial_folder(d);
    EXPECT_DOUBLE_EQ(b.force_rate_hz, a.force_rate_hz);
    EXPECT_DOUBLE_EQ(b.marker_rate_hz, a.marker_rate_hz);
    EXPECT_DOUBLE_EQ(b.force_t0_s, a.force_t0_s);
    EXPECT_DOUBLE_EQ(b.marker_t0_s, a.marker_t0_s);
    EXPECT_EQ(b.marker_names, a.marker_names);
    ASSERT_EQ(b.force_N.rows(), a.force_N.rows());
    EXPECT_LT((b.force_N - a.force_N).cwiseAbs().maxCoeff(), 1e-4);  // float32 storage
    ASSERT_EQ(b.plate_force_N.size(), 1u);
    ASSERT_EQ(b.markers_m.size(), a.markers_m.size());
    for (std::size_t k = 0; k < a.markers_m.size(); ++k) {
      ASSERT_EQ(b.markers_m[k].rows(), a.markers_m[k].rows());
      for (Eigen::Index i = 0; i < a.markers_m[k].rows(); ++i) {
        for (int c = 0; c < 3; ++c) {
          const double x = a.markers_m[k](i, c), y = b.markers_m[k](i, c);
          ASSERT_EQ(std::isnan(x), std::isnan(y)) << k << " " << i;
          if (!std::isnan(x)) {
            EXPECT_NEAR(x, y, 1e-7);
          }
        }
      }
    }
    EXPECT_TRUE(std::isnan(b.markers_m[1](40, 0)));  // the gap survives
    EXPECT_TRUE(b.warnings.empty()) << b.warnings.front();
    ASSERT_EQ(b.sources.size(), 1u);
    EXPECT_EQ(fs::path(b.sources[0].path).filename(), "trial.c3d");
  }
}

TEST(LabTrial, WriterRefusesNonIntegerRateRatio) {
  // The sample trials' 1000 Hz force and 240 Hz markers cannot share a C3D file.
  Raw raw;
  raw.force_rate_hz = 1000.0;
  raw.marker_rate_hz = 240.0;
  EXPECT_THROW(c3d::write_raw_as_c3d(raw), std::invalid_argument);
}

TEST(LabTrial, PlainTextPairComesFirst) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "both");
  write_plain_trial(d);
  const Raw a = load_trial_folder(d);
  write(d / "other.c3d", "not read");
  const Raw b = load_trial_folder(d);
  EXPECT_EQ(b.sources.size(), a.sources.size());
  EXPECT_EQ(fs::path(b.sources[0].path).filename(), "grf.csv");
}

TEST(LabTrial, TwoC3dFilesAreAnError) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path plain = make_dir(tmp, "plain2");
  write_plain_trial(plain);
  const std::string bytes = c3d::write_raw_as_c3d(load_trial_folder(plain));
  const fs::path d = make_dir(tmp, "two");
  write(d / "a.c3d", bytes);
  write(d / "b.c3d", bytes);
  EXPECT_THROW(load_trial_folder(d), InputError);
}

TEST(LabTrial, EmptyFolderStillNamesTheMissingPlainFile) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  const fs::path d = make_dir(tmp, "empty");
  try {
    load_trial_folder(d);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (d / "grf.csv").string());
  }
}

TEST(LabTrial, C3dWithoutPlatesRefused) {
  const quadwalk::testing::TempDir tmp = quadwalk::testing::TempDir::for_current_test();
  c3d::C3dWriteSpec s;
  s.frames = 3;
  s.points.push_back(Eigen::MatrixXd::Ones(3, 3));
  s.analog.resize(3, 0);
  s.params = c3d::standard_parameters(s, {"trunk"}, {});
  const fs::path d = make_dir(tmp, "noplates");
  write(d / "t.c3d", c3d::write_c3d(s));
  try {
    load_trial_folder(d);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("no force plates"), std::string::npos) << e.what();
  }
}

// A header fault is named by its line and the value's column (2: after the key), like a data
// fault; the plausibility of FREQUENCY is checked there too (stages/load/plausible.hpp).
std::string qtm_header_with_frequency(const std::string& freq) {
  return "NO_OF_FRAMES\t2\nNO_OF_CAMERAS\t8\nNO_OF_MARKERS\t1\nFREQUENCY\t" + freq +
         "\nNO_OF_ANALOG\t0\nANALOG_FREQUENCY\t0\nDESCRIPTION\t--\n"
         "TIME_STAMP\t2024-01-01, 10:00:00\t0.0\nDATA_INCLUDED\t3D\nMARKER_NAMES\ttrunk\n"
         "Frame\tTime\ttrunk X\ttrunk Y\ttrunk Z\n"
         "1\t0.00000\t100.0\t10.0\t500.0\n2\t0.01000\t101.0\t10.0\t500.0\n";
}

TEST(QtmTsvHeader, FaultsNameTheirLine) {
  EXPECT_DOUBLE_EQ(qtm::parse_markers_3d(qtm_header_with_frequency("100"), "ok.tsv").rate_hz,
                   100.0);
  for (const char* freq : {"fast", "0.5"}) {
    SCOPED_TRACE(freq);
    try {
      qtm::parse_markers_3d(qtm_header_with_frequency(freq), "walk.tsv");
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "walk.tsv");
      EXPECT_EQ(e.line(), 4);
      EXPECT_EQ(e.column(), 2);
      EXPECT_EQ(e.field(), "FREQUENCY");
    }
  }
}
