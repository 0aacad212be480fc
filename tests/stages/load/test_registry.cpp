// The reader registry (stages/load/reader.hpp): the declared readers, which one a trial folder
// goes to, the files each names in Raw (markers_file, force_file, sources), and that every
// file is read once, through the trial's FileCache. Synthetic files of each format, with
// values computed by hand.

#include "stages/load/reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "stages/common/errors.hpp"
#include "stages/common/sha256.hpp"
#include "stages/load/lab_files.hpp"
#include "stages/load/trial_folder.hpp"
#include "tests/support/c3d_writer.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

void write_plain(const fs::path& d) {
  std::string g = "time,Fx,Fy,Fz\n";
  for (int i = 0; i < 8; ++i) g += std::to_string(i * 0.001) + ",1,2,300\n";
  std::string m = "time,trunk_x,trunk_y,trunk_z\n";
  for (int i = 0; i < 2; ++i) m += std::to_string(i * 0.004) + ",0.1,0.2,0.5\n";
  write(d / "grf.csv", g);
  write(d / "markers.csv", m);
}

// A QTM 3D export (one marker, 2 frames at 100 Hz, mm) and one force export of a plate in
// local coordinates: plate x = lab x, plate y = lab -y, z down, centred at the lab origin,
// 600 x 400 mm. The subject pushes the plate down: Force_Z = +100 N in plate axes.
std::string qtm_3d() {
  return "NO_OF_FRAMES\t2\nNO_OF_CAMERAS\t8\nNO_OF_MARKERS\t1\nFREQUENCY\t100\n"
         "NO_OF_ANALOG\t0\nANALOG_FREQUENCY\t0\nDESCRIPTION\t--\n"
         "TIME_STAMP\t2024-01-01, 10:00:00\t0.0\nDATA_INCLUDED\t3D\nMARKER_NAMES\ttrunk\n"
         "Frame\tTime\ttrunk X\ttrunk Y\ttrunk Z\n"
         "1\t0.00000\t100.0\t10.0\t500.0\n2\t0.01000\t101.0\t10.0\t500.0\n";
}

std::string qtm_force() {
  std::string s =
      "NO_OF_SAMPLES\t4\nFREQUENCY\t400\nTIME_STAMP\t2024-01-01, 10:00:00\t0.0\n"
      "FIRST_SAMPLE\t1\nDESCRIPTION\tForce data in local (force plate) coordinates\n"
      "DATA_INCLUDED\tForce\nFORCE_PLATE_TYPE\tKistler\nFORCE_PLATE_MODEL\t9281\n"
      "FORCE_PLATE_NAME\tplate1\n";
  const char* corner[4] = {"POSX_POSY", "NEGX_POSY", "NEGX_NEGY", "POSX_NEGY"};
  // Lab corners of the plate's +x+y, -x+y, -x-y, +x-y quadrants (plate y = lab -y).
  const double xyz[4][3] = {{300, -200, 0}, {-300, -200, 0}, {-300, 200, 0}, {300, 200, 0}};
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 3; ++a) {
      s += std::string("FORCE_PLATE_CORNER_") + corner[k] + "_" + "XYZ"[a] + "\t" +
           std::to_string(xyz[k][a]) + "\n";
    }
  }
  s += "FORCE_PLATE_LENGTH\t600\nFORCE_PLATE_WIDTH\t400\n";
  s += "Sample\tTime\tForce_X\tForce_Y\tForce_Z\tMoment_X\tMoment_Y\tMoment_Z\tCOP_X\tCOP_Y\tCOP_"
       "Z\n";
  for (int i = 0; i < 4; ++i) {
    s += std::to_string(i + 1) + "\t" + std::to_string(i * 0.0025) +
         "\t5\t0\t100\t0\t0\t0\t10\t20\t0\n";
  }
  return s;
}

// OpenSim: one marker at (100, 500, 20) mm in OpenSim's y-up frame; one force set
// (vx, vy, vz) = (1, 200, 3) N at (0.1, 0, 0.2) m, 4 samples at 1000 Hz.
std::string trc() {
  return "PathFileType\t4\t(X/Y/Z)\twalk.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
         "100\t100\t3\t1\tmm\n"
         "Frame#\tTime\ttrunk\t\t\n"
         "\t\tX1\tY1\tZ1\n"
         "1\t0.00\t100\t500\t20\n2\t0.01\t110\t500\t20\n3\t0.02\t120\t500\t20\n";
}

std::string mot() {
  std::string s =
      "walk\nversion=1\nnRows=4\nnColumns=7\ninDegrees=no\nendheader\n"
      "time\tground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\t"
      "ground_force_py\tground_force_pz\n";
  for (int i = 0; i < 4; ++i) s += std::to_string(i * 0.001) + "\t1\t200\t3\t0.1\t0\t0.2\n";
  return s;
}

Raw plain_raw(const TempDir& tmp) {
  const fs::path d = tmp / "plain_src";
  fs::create_directories(d);
  write_plain(d);
  return load_trial_folder(d);
}

}  // namespace

TEST(Registry, ReadersDeclaredOnceInPrecedenceOrder) {
  std::vector<std::string> names;
  for (const FormatReader* r : format_readers()) names.push_back(r->name);
  EXPECT_EQ(names, (std::vector<std::string>{"plain-text", "c3d", "qtm-tsv", "opensim"}));
}

TEST(Registry, PlainTextNamesItsTwoFiles) {
  const TempDir tmp = TempDir::for_current_test();
  write_plain(tmp.path());
  write(tmp / "trial.yaml", "dog: dog2\n");
  const Raw raw = load_trial_folder(tmp.path());
  EXPECT_EQ(raw.markers_file, (tmp / "markers.csv").string());
  EXPECT_EQ(raw.force_file, (tmp / "grf.csv").string());
  ASSERT_EQ(raw.sources.size(), 3u);
  EXPECT_EQ(fs::path(raw.sources[2].path).filename(), "trial.yaml");
  EXPECT_EQ(raw.meta.dog, "dog2");
}

// A C3D file is read once, through the cache: the bytes the provenance hashed are the bytes
// parsed, even when the file changes on disk afterwards.
TEST(Registry, C3dNamesItsFileTwiceAndIsReadThroughTheCache) {
  const TempDir tmp = TempDir::for_current_test();
  const fs::path d = tmp / "c3d";
  fs::create_directories(d);
  const std::string bytes = c3d::write_raw_as_c3d(plain_raw(tmp));
  write(d / "trial.c3d", bytes);
  FileCache cache;
  EXPECT_EQ(cache.sha256(d / "trial.c3d"), sha256_hex(bytes));
  write(d / "trial.c3d", "overwritten after the provenance read it");
  const Raw raw = load_trial_folder(d, &cache);
  EXPECT_EQ(raw.markers_file, (d / "trial.c3d").string());
  EXPECT_EQ(raw.force_file, (d / "trial.c3d").string());
  ASSERT_EQ(raw.sources.size(), 1u);
  EXPECT_EQ(raw.sources[0].sha256, sha256_hex(bytes));
  EXPECT_DOUBLE_EQ(raw.force_rate_hz, 1000.0);
  EXPECT_NEAR(raw.force_N(0, 2), 300.0, 1e-4);
}

TEST(Registry, QtmSetNamesTheMarkerExportAndTheForceExport) {
  const TempDir tmp = TempDir::for_current_test();
  write(tmp / "walk.tsv", qtm_3d());
  write(tmp / "walk_f_1.tsv", qtm_force());
  const Raw raw = load_trial_folder(tmp.path());
  EXPECT_EQ(raw.markers_file, (tmp / "walk.tsv").string());
  EXPECT_EQ(raw.force_file, (tmp / "walk_f_1.tsv").string());
  EXPECT_EQ(raw.sources.size(), 2u);
  EXPECT_DOUBLE_EQ(raw.marker_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(raw.force_rate_hz, 400.0);
  EXPECT_NEAR(raw.markers_m[0](0, 0), 0.1, 1e-15);
  // Force on the plate (5, 0, 100) in plate axes is (5, 0, -100) in lab axes; on the animal
  // (-5, 0, 100). COP (10, 20) mm from the centre in plate axes: lab (0.01, -0.02, 0) m.
  EXPECT_NEAR(raw.force_N(2, 0), -5.0, 1e-12);
  EXPECT_NEAR(raw.force_N(2, 1), 0.0, 1e-12);
  EXPECT_NEAR(raw.force_N(2, 2), 100.0, 1e-12);
  ASSERT_EQ(raw.plate_cop_m.size(), 1u);
  EXPECT_NEAR(raw.plate_cop_m[0](2, 0), 0.01, 1e-12);
  EXPECT_NEAR(raw.plate_cop_m[0](2, 1), -0.02, 1e-12);
  EXPECT_NEAR(raw.plate_cop_m[0](2, 2), 0.0, 1e-12);
  EXPECT_TRUE(raw.warnings.empty());
  // The same pair given by hand, in the other order.
  const Raw b = load_lab_files({tmp / "walk_f_1.tsv", tmp / "walk.tsv"});
  EXPECT_EQ(b.markers_file, (tmp / "walk.tsv").string());
  EXPECT_EQ(b.force_file, (tmp / "walk_f_1.tsv").string());
}

TEST(Registry, OpenSimPairNamesTheTrcAndTheMot) {
  const TempDir tmp = TempDir::for_current_test();
  write(tmp / "walk.trc", trc());
  write(tmp / "walk.mot", mot());
  const Raw raw = load_trial_folder(tmp.path());
  EXPECT_EQ(raw.markers_file, (tmp / "walk.trc").string());
  EXPECT_EQ(raw.force_file, (tmp / "walk.mot").string());
  // OpenSim (x, y, z) is quadwalk's (x, -z, y).
  EXPECT_NEAR(raw.markers_m[0](0, 0), 0.1, 1e-15);
  EXPECT_NEAR(raw.markers_m[0](0, 1), -0.02, 1e-15);
  EXPECT_NEAR(raw.markers_m[0](0, 2), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(raw.force_rate_hz, 1000.0);
  EXPECT_EQ(raw.force_N.row(1), Eigen::RowVector3d(1, -3, 200));
  EXPECT_NEAR(raw.plate_cop_m[0](1, 0), 0.1, 1e-15);
  EXPECT_NEAR(raw.plate_cop_m[0](1, 1), -0.2, 1e-15);
}

// The names chose the reader; a file whose content is not that format's is named.
TEST(Registry, ATsvThatIsNoQtmExportIsNamed) {
  const TempDir tmp = TempDir::for_current_test();
  write(tmp / "notes.tsv", "a\tb\n1\t2\n");
  try {
    load_trial_folder(tmp.path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (tmp / "notes.tsv").string());
    EXPECT_NE(e.message().find("qtm-tsv"), std::string::npos) << e.what();
  }
}

TEST(Registry, FilesOfTwoFormatsByHandAreRefused) {
  const TempDir tmp = TempDir::for_current_test();
  write(tmp / "walk.trc", trc());
  write(tmp / "walk.tsv", qtm_3d());
  try {
    load_lab_files({tmp / "walk.trc", tmp / "walk.tsv"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("do not make one trial"), std::string::npos) << e.what();
  }
  write(tmp / "notes.txt", "hello");
  try {
    load_lab_files({tmp / "notes.txt"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (tmp / "notes.txt").string());
    EXPECT_EQ(e.message(), "not a C3D, QTM TSV, TRC or MOT file");
  }
}
