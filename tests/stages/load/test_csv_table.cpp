#include "stages/load/formats/plain_text/csv_table.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "stages/common/errors.hpp"

using quadwalk::check_uniform_time;
using quadwalk::InputError;
using quadwalk::parse_csv_table;

namespace {

// Runs `f`, expects an InputError, returns its message.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(CsvTable, ParsesHeaderAndMissingValues) {
  const auto t = parse_csv_table("time, a ,b\n0.0,1.5,\n0.001,NaN,-2e3\r\n", "x.csv");
  ASSERT_EQ(t.columns.size(), 3u);
  EXPECT_EQ(t.columns[1], "a");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.values[1][0], 1.5);
  EXPECT_TRUE(std::isnan(t.values[2][0]));
  EXPECT_TRUE(std::isnan(t.values[1][1]));
  EXPECT_DOUBLE_EQ(t.values[2][1], -2000.0);
  EXPECT_EQ(t.line_of_row[1], 3);
  EXPECT_EQ(t.find("A"), 1);  // case-insensitive fallback
}

TEST(CsvTable, EmptyFileIsAnError) {
  EXPECT_EQ(error_of([] { parse_csv_table("", "grf.csv"); }),
            "grf.csv: file is empty: expected a header line and data rows");
  EXPECT_EQ(error_of([] { parse_csv_table("time,Fx\n", "grf.csv"); }),
            "grf.csv:1: no data rows after the header");
}

TEST(CsvTable, NonNumericFieldNamesFileLineAndColumn) {
  EXPECT_EQ(error_of([] { parse_csv_table("time,Fx\n0,1\n0.001,abc\n", "grf.csv"); }),
            "grf.csv:3:2: field 'Fx': expected a number (or empty/NaN for missing), got 'abc'");
}

TEST(CsvTable, WrongFieldCount) {
  EXPECT_EQ(error_of([] { parse_csv_table("time,Fx\n0,1,2\n", "grf.csv"); }),
            "grf.csv:2: expected 2 comma-separated fields as in the header, found 3");
}

TEST(CsvTable, MissingColumnListsHeader) {
  const auto t = parse_csv_table("time,Fx,Fy\n0,1,2\n", "grf.csv");
  EXPECT_EQ(error_of([&] { t.require("Fz"); }),
            "grf.csv:1: missing required column 'Fz' (header has: time,Fx,Fy)");
}

TEST(CsvTable, HeaderRequired) {
  EXPECT_EQ(error_of([] { parse_csv_table("0,1\n", "grf.csv"); }),
            "grf.csv:1:1: expected a header line of column names, found the number '0'");
}

TEST(UniformTime, RateAndOriginFromRoundedTimes) {
  // 240 Hz printed to 0.1 ms: intervals vary 0.0041/0.0042 s.
  std::string text = "time,v\n";
  for (int i = 0; i < 480; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f,0\n", 0.5 + i / 240.0);
    text += buf;
  }
  const auto t = parse_csv_table(text, "m.csv");
  const auto s = check_uniform_time(t, 0);
  EXPECT_DOUBLE_EQ(s.rate_hz, 240.0);
  EXPECT_NEAR(s.t0_s, 0.5, 1e-9);
}

TEST(UniformTime, NonMonotonicNamesLine) {
  const auto t = parse_csv_table("time,v\n0,0\n0.001,0\n0.001,0\n", "grf.csv");
  EXPECT_EQ(error_of([&] { check_uniform_time(t, 0); }),
            "grf.csv:4:1: field 'time': time is not increasing: 0.001000 s after 0.001000 s");
}

TEST(UniformTime, NonUniformNamesLine) {
  // A dropped sample between lines 3 and 4.
  const auto t = parse_csv_table("time,v\n0,0\n0.001,0\n0.003,0\n0.004,0\n", "grf.csv");
  EXPECT_EQ(error_of([&] { check_uniform_time(t, 0); }),
            "grf.csv:4:1: field 'time': non-uniform sampling: interval 0.002000 s differs from "
            "the file's interval 0.001000 s");
}

// parse_number reads with std::from_chars: the double the compiler makes of the same literal
// (both correctly rounded), for the shapes lab files use; anything not a whole finite number
// is refused.
TEST(ParseNumber, ReadsDecimalsAsTheCompilerDoes) {
  const std::pair<const char*, double> cases[] = {
      {"0", 0.0},
      {"-0.000", -0.0},
      {"+1.5", 1.5},
      {"1.", 1.0},
      {".5", 0.5},
      {"-.5", -0.5},
      {"1e3", 1000.0},
      {"1E-3", 1e-3},
      {"-1.5e+2", -150.0},
      {"0.1", 0.1},
      {"2.675", 2.675},
      {"-18.979", -18.979},
      {"00012.50", 12.5},
      {"9007199254740993", 9007199254740993.0},
      {"1.7976931348623157e308", 1.7976931348623157e308},
      {"0.0000000000000001", 1e-16}};
  for (const auto& [text, expected] : cases) {
    double v = 12345.0;
    ASSERT_TRUE(quadwalk::parse_number(text, v)) << text;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(expected)) << text;
  }
}

TEST(ParseNumber, RefusesWhatIsNotAWholeFiniteNumber) {
  for (const char* s : {"1e400", "inf", "-inf", "nan", "", "-", "+", ".", "1.2.3", "12a", " 1",
                        "1 ", "0x10", "1,5"}) {
    double v = 0;
    EXPECT_FALSE(quadwalk::parse_number(s, v)) << "'" << s << "'";
  }
}
