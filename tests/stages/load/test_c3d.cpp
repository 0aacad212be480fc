// The C3D reader against the real-data folder's files, when present (the README's
// tables read back) and against files built by the test writer for the cases
// where readers have hurt their users.

#include "stages/load/formats/c3d/c3d.hpp"

#include <gtest/gtest.h>

#include "tests/stages/load/real_files.hpp"

#include <cmath>
#include <filesystem>

#include "stages/common/errors.hpp"
#include "tests/support/c3d_writer.hpp"
#include "tests/support/warnings.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::c3d_org;
using quadwalk::testing::shared_data;
using namespace quadwalk::c3d;

namespace {

std::vector<double> values(const C3dFile& f, const char* g, const char* n) {
  const Parameter* p = f.find(g, n);
  return p ? p->values : std::vector<double>{};
}

// A small synthetic file: 2 points, 3 channels, 2 samples per frame.
C3dWriteSpec small_spec(long frames = 5, bool float_storage = true) {
  C3dWriteSpec s;
  s.float_storage = float_storage;
  s.point_rate_hz = 100.0;
  s.samples_per_frame = 2;
  s.frames = frames;
  for (int p = 0; p < 2; ++p) {
    Eigen::MatrixXd m(frames, 3);
    for (long i = 0; i < frames; ++i) {
      m.row(i) << 10.0 * static_cast<double>(i) + p, -5.0 + 0.5 * static_cast<double>(i), 100.0 + p;
    }
    s.points.push_back(m);
  }
  s.analog.resize(frames * 2, 3);
  for (Eigen::Index r = 0; r < s.analog.rows(); ++r) {
    s.analog.row(r) << static_cast<double>(r), 2.0 * static_cast<double>(r),
        -static_cast<double>(r);
  }
  s.params = standard_parameters(s, {"A", "B"}, {"c1", "c2", "c3"});
  return s;
}

void drop_param(C3dWriteSpec& s, const std::string& g, const std::string& n) {
  std::erase_if(s.params, [&](const WriteParam& p) { return p.group == g && p.name == n; });
}

bool has_warning(const C3dFile& f, const std::string& part) {
  return quadwalk::testing::has_warning(f.warnings, part);
}

}  // namespace

// --- README facts, c3d-org samples (copied into tests/data/c3d-org) ---------

TEST(C3dRealFiles, Eb015ThreeProcessors) {
  struct Case {
    const char* file;
    Processor proc;
    bool float_storage;
    double scale;  // POINT:SCALE as stored
    std::size_t bytes;
  };
  const Case cases[] = {{"Eb015pi.c3d", Processor::intel, false, 0.0833, 156672},
                        {"Eb015vr.c3d", Processor::dec, true, -0.0833, 307712},
                        {"Eb015sr.c3d", Processor::mips, true, -0.0833, 307712}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    EXPECT_EQ(fs::file_size(c3d_org(c.file)), c.bytes);
    const C3dFile f = read_c3d(c3d_org(c.file));
    EXPECT_EQ(f.processor, c.proc);
    EXPECT_EQ(f.float_storage, c.float_storage);
    EXPECT_EQ(f.header.parameter_block, 2);
    ASSERT_EQ(values(f, "POINT", "SCALE").size(), 1u);
    EXPECT_NEAR(values(f, "POINT", "SCALE")[0], c.scale, 1e-4);
    EXPECT_EQ(f.points.size(), 26u);
    EXPECT_EQ(f.point_labels.size(), 26u);
    EXPECT_EQ(f.point_labels[0], "RFT1");
    EXPECT_DOUBLE_EQ(f.point_rate_hz, 50.0);
    EXPECT_EQ(f.analog_labels.size(), 16u);
    EXPECT_DOUBLE_EQ(f.analog_rate_hz, 200.0);
    EXPECT_EQ(f.samples_per_frame, 4);
    EXPECT_EQ(f.first_frame, 1);
    EXPECT_EQ(f.last_frame, 450);
    EXPECT_EQ(values(f, "POINT", "FRAMES"), std::vector<double>{450});
    EXPECT_DOUBLE_EQ(f.analog_gen_scale, 0.5);
    EXPECT_EQ(values(f, "FORCE_PLATFORM", "ZERO"), (std::vector<double>{1, 10}));
    EXPECT_EQ(values(f, "FORCE_PLATFORM", "TYPE"), (std::vector<double>{2, 2}));
    EXPECT_EQ(values(f, "FORCE_PLATFORM", "CHANNEL"),
              (std::vector<double>{1, 2, 3, 4, 5, 6, 9, 10, 11, 12, 13, 14}));
    const auto origin = values(f, "FORCE_PLATFORM", "ORIGIN");
    ASSERT_EQ(origin.size(), 6u);
    EXPECT_NEAR(origin[2], -21.6, 0.05);
    EXPECT_NEAR(origin[5], -20.1, 0.05);
    EXPECT_EQ(f.find("FORCE_PLATFORM", "CAL_MATRIX"), nullptr);
    EXPECT_TRUE(std::any_of(f.groups.begin(), f.groups.end(),
                            [](const Group& g) { return g.name == "FPLOC"; }));
    EXPECT_FALSE(std::any_of(f.groups.begin(), f.groups.end(),
                             [](const Group& g) { return g.name == "MANUFACTURER"; }));
    // Marker 1 at mid-trial (frame 226): (231.58, 820.92, 37.42) mm.
    EXPECT_NEAR(f.points[0](225, 0), 231.58, 0.01);
    EXPECT_NEAR(f.points[0](225, 1), 820.92, 0.01);
    EXPECT_NEAR(f.points[0](225, 2), 37.42, 0.01);
    // FZ of the two plates (channels 3 and 11): min/max -838.5/-18.6 and -836.2/-25.9 N.
    EXPECT_NEAR(f.analog.col(2).minCoeff(), -838.5, 0.05);
    EXPECT_NEAR(f.analog.col(2).maxCoeff(), -18.6, 0.05);
    EXPECT_NEAR(f.analog.col(10).minCoeff(), -836.2, 0.05);
    EXPECT_NEAR(f.analog.col(10).maxCoeff(), -25.9, 0.05);
    EXPECT_EQ(f.analog_labels[6], "CH7");  // channels 7-8 not connected
  }
}

TEST(C3dRealFiles, Eb015DecodeIdentically) {
  const C3dFile pi = read_c3d(c3d_org("Eb015pi.c3d"));
  for (const char* other : {"Eb015vr.c3d", "Eb015sr.c3d"}) {
    SCOPED_TRACE(other);
    const C3dFile o = read_c3d(c3d_org(other));
    ASSERT_EQ(o.points.size(), pi.points.size());
    // The float files hold float32 values: above 2048 mm half an ulp is
    // 1.2e-4 mm, so the bound is 1e-4 mm or the float's own resolution.
    double worst_excess_mm = 0.0;
    for (std::size_t p = 0; p < pi.points.size(); ++p) {
      ASSERT_EQ(o.points[p].rows(), pi.points[p].rows());
      for (Eigen::Index i = 0; i < pi.points[p].rows(); ++i) {
        for (int a = 0; a < 3; ++a) {
          const double x = pi.points[p](i, a), y = o.points[p](i, a);
          ASSERT_EQ(std::isnan(x), std::isnan(y)) << "point " << p << " frame " << i;
          if (std::isnan(x)) continue;
          const auto yf = static_cast<float>(y);
          const double half_ulp =
              0.5 * (static_cast<double>(std::nextafter(yf, 2.0f * yf)) - static_cast<double>(yf));
          worst_excess_mm =
              std::max(worst_excess_mm, std::fabs(x - y) - std::max(1e-4, std::fabs(half_ulp)));
        }
      }
    }
    EXPECT_LE(worst_excess_mm, 0.0);
    ASSERT_EQ(o.analog.rows(), pi.analog.rows());
    EXPECT_LT((o.analog - pi.analog).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_EQ(o.point_labels, pi.point_labels);
    EXPECT_EQ(o.analog_labels, pi.analog_labels);
  }
}

TEST(C3dRealFiles, Type2AndType4) {
  const C3dFile t2 = read_c3d(c3d_org("TYPE-2.C3D"));
  const C3dFile t4 = read_c3d(c3d_org("TYPE-4.C3D"));
  for (const C3dFile* f : {&t2, &t4}) {
    SCOPED_TRACE(f->file);
    EXPECT_EQ(f->processor, Processor::dec);
    EXPECT_FALSE(f->float_storage);
    EXPECT_EQ(f->points.size(), 13u);
    EXPECT_DOUBLE_EQ(f->point_rate_hz, 60.0);
    EXPECT_EQ(f->analog_labels.size(), 6u);
    EXPECT_DOUBLE_EQ(f->analog_rate_hz, 1200.0);
    EXPECT_EQ(f->samples_per_frame, 20);
    EXPECT_EQ(f->first_frame, 1);
    EXPECT_EQ(f->last_frame, 199);
    EXPECT_EQ(f->analog_offset, std::vector<double>(6, 2047.0));
    const Parameter* cal = f->find("FORCE_PLATFORM", "CAL_MATRIX");
    ASSERT_NE(cal, nullptr);
    EXPECT_EQ(cal->dims, (std::vector<int>{6, 6, 1}));
    EXPECT_EQ(values(*f, "FORCE_PLATFORM", "CHANNEL"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
    EXPECT_NEAR(values(*f, "FORCE_PLATFORM", "ORIGIN")[2], 37.5, 1e-4);  // positive z
    EXPECT_EQ(f->find("MANUFACTURER", "SOFTWARE"), nullptr);
  }
  EXPECT_EQ(values(t2, "FORCE_PLATFORM", "TYPE"), std::vector<double>{2});
  EXPECT_EQ(values(t4, "FORCE_PLATFORM", "TYPE"), std::vector<double>{4});
  EXPECT_EQ(values(t2, "FORCE_PLATFORM", "CAL_MATRIX"), values(t4, "FORCE_PLATFORM", "CAL_MATRIX"));
  for (double s : t4.analog_scale) EXPECT_NEAR(s, -0.0611, 1e-4);
  // Same raw analog: stored = value / (SCALE x GEN_SCALE) + OFFSET.
  double worst = 0.0;
  for (Eigen::Index c = 0; c < 6; ++c) {
    const auto ci = static_cast<std::size_t>(c);
    const Eigen::ArrayXd r2 =
        t2.analog.col(c).array() / (t2.analog_scale[ci] * t2.analog_gen_scale);
    const Eigen::ArrayXd r4 =
        t4.analog.col(c).array() / (t4.analog_scale[ci] * t4.analog_gen_scale);
    worst = std::max(worst, (r2 - r4).abs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(C3dRealFiles, Type3) {
  const C3dFile f = read_c3d(c3d_org("TYPE-3.c3d"));
  EXPECT_EQ(f.processor, Processor::dec);
  EXPECT_FALSE(f.float_storage);
  EXPECT_EQ(f.points.size(), 21u);
  EXPECT_DOUBLE_EQ(f.point_rate_hz, 60.0);
  EXPECT_EQ(f.analog_labels.size(), 28u);
  EXPECT_DOUBLE_EQ(f.analog_rate_hz, 60.0);
  EXPECT_EQ(f.samples_per_frame, 1);
  EXPECT_EQ(f.first_frame, 1);
  EXPECT_EQ(f.last_frame, 515);
  EXPECT_NEAR(f.analog_gen_scale, 0.000488, 1e-9);
  EXPECT_EQ(values(f, "FORCE_PLATFORM", "ZERO"), (std::vector<double>{1, 20}));
  EXPECT_EQ(values(f, "FORCE_PLATFORM", "TYPE"), (std::vector<double>{3, 3, 2, 2}));
  const Parameter* ch = f.find("FORCE_PLATFORM", "CHANNEL");
  ASSERT_NE(ch, nullptr);
  EXPECT_EQ(ch->dims, (std::vector<int>{8, 4}));
  EXPECT_EQ(ch->values,
            (std::vector<double>{1,  2,  3,  4,  5,  6,  7, 8, 9,  10, 11, 12, 13, 14, 15, 16,
                                 23, 24, 25, 26, 27, 28, 0, 0, 17, 18, 19, 20, 21, 22, 0,  0}));
  // Duplicate labels are kept as stored.
  EXPECT_EQ(std::count(f.analog_labels.begin(), f.analog_labels.end(), "FX12"), 2);
  EXPECT_EQ(std::count(f.analog_labels.begin(), f.analog_labels.end(), "FY14"), 3);
  EXPECT_EQ(f.analog_labels[11], "FY14");  // the second plate's FY23 channel, mislabelled
  EXPECT_EQ(f.point_labels[0], "RASI");
  const auto o = values(f, "FORCE_PLATFORM", "ORIGIN");
  EXPECT_EQ(std::vector<double>(o.begin(), o.begin() + 6),
            (std::vector<double>{120, 200, -101, 120, 200, -101}));
}

TEST(C3dRealFiles, Qualisys) {
  SKIP_WITHOUT_SHARED();
  const fs::path path = shared_data() / "ezc3d-testFiles" / "Qualisys.c3d";
  FileCache files;
  const C3dFile f = read_c3d(path, &files);
  EXPECT_EQ(files.sha256(path).substr(0, 16), "f0b18ab990203b57");
  EXPECT_EQ(f.processor, Processor::intel);
  EXPECT_TRUE(f.float_storage);
  EXPECT_EQ(f.header.parameter_block, 2);
  EXPECT_EQ(f.points.size(), 55u);
  EXPECT_DOUBLE_EQ(f.point_rate_hz, 200.0);
  EXPECT_EQ(f.analog_labels.size(), 69u);
  EXPECT_DOUBLE_EQ(f.analog_rate_hz, 2000.0);
  EXPECT_EQ(f.samples_per_frame, 10);
  EXPECT_EQ(f.first_frame, 705);
  EXPECT_EQ(f.last_frame, 1044);
  EXPECT_EQ(f.frames(), 340);
  EXPECT_EQ(values(f, "POINT", "FRAMES"), std::vector<double>{340});
  EXPECT_EQ(values(f, "FORCE_PLATFORM", "TYPE"), (std::vector<double>{2, 2}));
  std::vector<double> ch;
  for (int c = 58; c <= 69; ++c) ch.push_back(c);
  EXPECT_EQ(values(f, "FORCE_PLATFORM", "CHANNEL"), ch);
  const Parameter* cal = f.find("FORCE_PLATFORM", "CAL_MATRIX");
  ASSERT_NE(cal, nullptr);
  EXPECT_EQ(cal->dims, (std::vector<int>{6, 6, 2}));
  EXPECT_TRUE(std::all_of(cal->values.begin(), cal->values.end(), [](double v) { return v == 0; }));
  EXPECT_NE(f.find("FORCE_PLATFORM", "MATRIX_STORE"), nullptr);
  EXPECT_EQ(values(f, "FORCE_PLATFORM", "ZERO"), (std::vector<double>{0, 0}));
  const auto o = values(f, "FORCE_PLATFORM", "ORIGIN");
  EXPECT_NEAR(o[2], 34.0, 0.05);
  EXPECT_NEAR(o[5], 36.3, 0.05);
  for (int c = 58; c <= 69; ++c)
    EXPECT_DOUBLE_EQ(f.analog_scale[static_cast<std::size_t>(c - 1)], -1.0);
  EXPECT_EQ(f.find("MANUFACTURER", "SOFTWARE")->strings()[0], "Qualisys Track Manager");
  EXPECT_EQ(values(f, "MANUFACTURER", "VERSION"), (std::vector<double>{2, 17, 3720}));
  EXPECT_EQ(f.analog_units[57], "N");
  EXPECT_EQ(f.analog_units[60], "Nmm");
}

// --- Synthetic files: the writer and the reader agree -----------------------

TEST(C3dSynthetic, RoundTripEveryProcessorAndStorage) {
  for (Processor proc : {Processor::intel, Processor::dec, Processor::mips}) {
    for (bool fl : {true, false}) {
      SCOPED_TRACE(std::string(processor_name(proc)) + (fl ? " float" : " int"));
      C3dWriteSpec s = small_spec();
      s.processor = proc;
      s.float_storage = fl;
      s.points[1](2, 0) = std::numeric_limits<double>::quiet_NaN();  // invalid point
      s.params = standard_parameters(s, {"A", "B"}, {"c1", "c2", "c3"});
      const C3dFile f = parse_c3d(write_c3d(s), "synthetic.c3d");
      EXPECT_EQ(f.processor, proc);
      EXPECT_EQ(f.float_storage, fl);
      EXPECT_EQ(f.point_labels, (std::vector<std::string>{"A", "B"}));
      EXPECT_EQ(f.analog_labels, (std::vector<std::string>{"c1", "c2", "c3"}));
      EXPECT_EQ(f.frames(), 5);
      EXPECT_DOUBLE_EQ(f.analog_rate_hz, 200.0);
      for (std::size_t p = 0; p < 2; ++p) {
        for (Eigen::Index i = 0; i < 5; ++i) {
          for (int a = 0; a < 3; ++a) {
            if (p == 1 && i == 2) {
              EXPECT_TRUE(std::isnan(f.points[p](i, a)));
            } else {
              EXPECT_NEAR(f.points[p](i, a), s.points[p](i, a), fl ? 1e-5 : 0.05);
            }
          }
        }
      }
      EXPECT_DOUBLE_EQ(f.residuals(2, 1), -1.0);
      EXPECT_DOUBLE_EQ(f.residuals(2, 0), 0.0);  // residual 0: interpolated, kept
      EXPECT_LT((f.analog - s.analog).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
    }
  }
}

TEST(C3dSynthetic, OffsetAppliedToFloatDataToo) {
  for (bool fl : {true, false}) {
    C3dWriteSpec s = small_spec(5, fl);
    set_param(s, int_param("ANALOG", "OFFSET", {10, 20, 30}));
    set_param(s, float_param("ANALOG", "SCALE", {2.0, 0.5, -1.0}));
    set_param(s, float_param("ANALOG", "GEN_SCALE", {0.25}));
    const C3dFile f = parse_c3d(write_c3d(s), "offset.c3d");
    for (Eigen::Index r = 0; r < s.analog.rows(); ++r) {
      EXPECT_DOUBLE_EQ(f.analog(r, 0), (s.analog(r, 0) - 10) * 2.0 * 0.25);
      EXPECT_DOUBLE_EQ(f.analog(r, 1), (s.analog(r, 1) - 20) * 0.5 * 0.25);
      EXPECT_DOUBLE_EQ(f.analog(r, 2), (s.analog(r, 2) - 30) * -1.0 * 0.25);
    }
  }
}

TEST(C3dSynthetic, GenScaleZeroTakenAsOneWithWarning) {
  C3dWriteSpec s = small_spec();
  set_param(s, float_param("ANALOG", "GEN_SCALE", {0.0}));
  const C3dFile f = parse_c3d(write_c3d(s), "gen0.c3d");
  EXPECT_DOUBLE_EQ(f.analog_gen_scale, 1.0);
  EXPECT_TRUE(has_warning(f, "GEN_SCALE is 0; taken as 1"));
  EXPECT_DOUBLE_EQ(f.analog(7, 1), s.analog(7, 1));
}

TEST(C3dSynthetic, UnsignedFormat) {
  C3dWriteSpec s = small_spec(5, false);
  s.analog(3, 0) = 40000.0;  // above 32767: only meaningful as unsigned
  s.analog(4, 0) = 65535.0;
  set_param(s, string_param("ANALOG", "FORMAT", "UNSIGNED"));
  set_param(s, int_param("ANALOG", "OFFSET", {32768 - 65536.0, 0, 0}));  // stored as int16
  const C3dFile f = parse_c3d(write_c3d(s), "unsigned.c3d");
  EXPECT_TRUE(f.analog_unsigned);
  EXPECT_DOUBLE_EQ(f.analog_offset[0], 32768.0);
  EXPECT_DOUBLE_EQ(f.analog(3, 0), 40000.0 - 32768.0);
  EXPECT_DOUBLE_EQ(f.analog(4, 0), 65535.0 - 32768.0);
  EXPECT_DOUBLE_EQ(f.analog(0, 0), -32768.0);
  // Signed reading of the same bytes gives the two's complement.
  drop_param(s, "ANALOG", "FORMAT");
  const C3dFile g = parse_c3d(write_c3d(s), "signed.c3d");
  EXPECT_DOUBLE_EQ(g.analog(3, 0), (40000.0 - 65536.0) - (32768.0 - 65536.0));
}

TEST(C3dSynthetic, MoreThan255PointsAndChannels) {
  C3dWriteSpec s;
  s.point_rate_hz = 50;
  s.samples_per_frame = 1;
  s.frames = 2;
  std::vector<std::string> pl, al;
  for (int i = 0; i < 300; ++i) {
    s.points.push_back(Eigen::MatrixXd::Constant(2, 3, i));
    pl.push_back(std::string("P").append(std::to_string(i + 1)));
  }
  s.analog = Eigen::MatrixXd::Constant(2, 270, 100.0);
  for (int i = 0; i < 270; ++i) al.push_back(std::string("A").append(std::to_string(i + 1)));
  s.params = standard_parameters(s, {}, {});
  auto split = [](const std::vector<std::string>& v, std::size_t from, std::size_t to) {
    return std::vector<std::string>(v.begin() + static_cast<long>(from),
                                    v.begin() + static_cast<long>(to));
  };
  set_param(s, strings_param("POINT", "LABELS", split(pl, 0, 255)));
  set_param(s, strings_param("POINT", "LABELS2", split(pl, 255, 300)));
  set_param(s, strings_param("ANALOG", "LABELS", split(al, 0, 255)));
  set_param(s, strings_param("ANALOG", "LABELS2", split(al, 255, 270)));
  std::vector<double> sc(255, 1.0), sc2(15, 0.5), of(255, 0.0), of2(15, 40.0);
  set_param(s, float_param("ANALOG", "SCALE", sc));
  set_param(s, float_param("ANALOG", "SCALE2", sc2));
  set_param(s, int_param("ANALOG", "OFFSET", of));
  set_param(s, int_param("ANALOG", "OFFSET2", of2));
  set_param(s, strings_param("ANALOG", "UNITS", std::vector<std::string>(255, "V")));
  set_param(s, strings_param("ANALOG", "UNITS2", std::vector<std::string>(15, "N")));
  const C3dFile f = parse_c3d(write_c3d(s), "many.c3d");
  ASSERT_EQ(f.point_labels.size(), 300u);
  EXPECT_EQ(f.point_labels[299], "P300");
  EXPECT_EQ(f.point_labels[255], "P256");
  EXPECT_DOUBLE_EQ(f.points[299](1, 2), 299.0);
  ASSERT_EQ(f.analog_labels.size(), 270u);
  EXPECT_EQ(f.analog_labels[269], "A270");
  EXPECT_EQ(f.analog_units[269], "N");
  EXPECT_DOUBLE_EQ(f.analog(0, 0), 100.0);
  EXPECT_DOUBLE_EQ(f.analog(0, 260), (100.0 - 40.0) * 0.5);
}

TEST(C3dSynthetic, MoreThan65535Frames) {
  C3dWriteSpec s;
  s.point_rate_hz = 1000;
  s.samples_per_frame = 1;
  s.frames = 70000;
  Eigen::MatrixXd m(s.frames, 3);
  for (long i = 0; i < s.frames; ++i) m.row(i) << static_cast<double>(i), 0.0, 1.0;
  s.points.push_back(m);
  s.analog.resize(s.frames, 0);
  s.params = standard_parameters(s, {"M"}, {});
  set_param(s, int_param("POINT", "FRAMES", {70000.0 - 65536.0}, true));  // int16 wraps
  set_param(s, int_param("TRIAL", "ACTUAL_START_FIELD", {1, 0}));
  set_param(s, int_param("TRIAL", "ACTUAL_END_FIELD", {70000 - 65536, 1}));
  const C3dFile f = parse_c3d(write_c3d(s), "long.c3d");
  EXPECT_EQ(f.header.last_frame, 65535);  // the header word saturates
  EXPECT_EQ(f.first_frame, 1);
  EXPECT_EQ(f.last_frame, 70000);
  ASSERT_EQ(f.points[0].rows(), 70000);
  EXPECT_DOUBLE_EQ(f.points[0](69999, 0), 69999.0);
}

TEST(C3dSynthetic, MissingRateAndScaleDerivedFromHeader) {
  C3dWriteSpec s = small_spec();
  drop_param(s, "ANALOG", "RATE");
  drop_param(s, "POINT", "SCALE");
  drop_param(s, "POINT", "RATE");
  const C3dFile f = parse_c3d(write_c3d(s), "norate.c3d");
  EXPECT_DOUBLE_EQ(f.point_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(f.analog_rate_hz, 200.0);
  EXPECT_TRUE(f.float_storage);  // from the header's negative scale
  EXPECT_TRUE(has_warning(f, "ANALOG:RATE missing; derived from the header"));
  EXPECT_TRUE(has_warning(f, "POINT:SCALE missing"));
  EXPECT_TRUE(has_warning(f, "POINT:RATE missing"));
}

TEST(C3dSynthetic, NulAndSpacePaddedLabels) {
  C3dWriteSpec s = small_spec();
  WriteParam labels = strings_param("POINT", "LABELS", {"A", "B"}, 6);
  labels.chars = std::string("A\0\0\0\0\0", 6) + "  B   ";
  set_param(s, labels);
  WriteParam units = string_param("POINT", "UNITS", std::string("mm\0\0", 4));
  set_param(s, units);
  set_param(s, strings_param("ANALOG", "UNITS", {"N ", "N", "Nmm"}, 4));
  const C3dFile f = parse_c3d(write_c3d(s), "padded.c3d");
  EXPECT_EQ(f.point_labels, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(f.point_units, "mm");
  EXPECT_EQ(f.analog_units, (std::vector<std::string>{"N", "N", "Nmm"}));
}

TEST(C3dSynthetic, NonIntegerRateRatioRefused) {
  C3dWriteSpec s = small_spec();
  set_param(s, float_param("POINT", "RATE", {240.0}));
  set_param(s, float_param("ANALOG", "RATE", {1000.0}));
  try {
    parse_c3d(write_c3d(s), "ratio.c3d");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "ratio.c3d");
    EXPECT_NE(e.message().find("not an integer multiple"), std::string::npos) << e.what();
  }
}

TEST(C3dSynthetic, NotAC3d) {
  std::string bytes = write_c3d(small_spec());
  EXPECT_TRUE(looks_like_c3d({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}));
  bytes[1] = 'X';
  EXPECT_FALSE(looks_like_c3d({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}));
  EXPECT_THROW(parse_c3d(bytes, "x.c3d"), InputError);
}

TEST(C3dSynthetic, TruncatedDataNamesSectionAndOffset) {
  const std::string bytes = write_c3d(small_spec(40));
  const std::string cut = bytes.substr(0, 512 * 4 + 100);
  try {
    parse_c3d(cut, "cut.c3d");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("data section at byte offset"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("truncated"), std::string::npos) << e.what();
  }
}

TEST(C3dSynthetic, EveryTruncationIsAnErrorNeverACrash) {
  // Every prefix of a file either parses or throws InputError naming a
  // section: no read past the end (run under ASan/valgrind to see it).
  const std::string bytes = write_c3d(small_spec(3));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      parse_c3d(std::string_view(bytes).substr(0, n), "prefix.c3d");
    } catch (const InputError& e) {
      const std::string m = e.message();
      EXPECT_TRUE(m.find("header") != std::string::npos ||
                  m.find("parameter section") != std::string::npos ||
                  m.find("data section") != std::string::npos)
          << n << ": " << m;
    }
  }
}

TEST(C3dSynthetic, CorruptParameterBytesNeverCrash) {
  // Flip each parameter-section byte to a few hostile values.
  const std::string bytes = write_c3d(small_spec(3));
  for (std::size_t i = 512; i < 1024; ++i) {
    for (int v : {0x00, 0x7F, 0x80, 0xFF}) {
      std::string b = bytes;
      b[i] = static_cast<char>(v);
      try {
        parse_c3d(b, "flip.c3d");
      } catch (const InputError&) {
      }
    }
  }
  SUCCEED();
}

TEST(C3dSynthetic, UnitsToMetres) {
  EXPECT_DOUBLE_EQ(metres_per_unit("mm"), 1e-3);
  EXPECT_DOUBLE_EQ(metres_per_unit("m "), 1.0);
  EXPECT_DOUBLE_EQ(metres_per_unit("cm"), 1e-2);
  EXPECT_DOUBLE_EQ(metres_per_unit("furlong"), 0.0);
}
