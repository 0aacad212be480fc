#include "stages/load/csv_table.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <random>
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

// parse_number's fast path must give the very double std::from_chars gives: compared bit for
// bit on 10^6 random plain decimals of every shape lab files use, and on edge cases.
namespace {

bool from_chars_number(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v);
}

void expect_same(const std::string& s) {
  double fast = 0, slow = 0;
  const bool ok_fast = quadwalk::parse_number(s, fast);
  const bool ok_slow = from_chars_number(s, slow);
  ASSERT_EQ(ok_fast, ok_slow) << "'" << s << "'";
  if (ok_fast) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(fast), std::bit_cast<std::uint64_t>(slow))
        << "'" << s << "': " << fast << " vs " << slow;
  }
}

}  // namespace

TEST(ParseNumber, SameDoubleAsFromCharsOnRandomDecimals) {
  std::mt19937_64 rng(20261213);
  std::uniform_int_distribution<int> int_digits(0, 9), frac_digits(0, 10), digit(0, 9), coin(0, 3);
  for (int n = 0; n < 1000000; ++n) {
    std::string s;
    const int c = coin(rng);
    if (c == 0) s += '-';
    if (c == 1 && n % 7 == 0) s += '+';
    const int a = 1 + int_digits(rng) % 8;
    for (int i = 0; i < a; ++i) s += static_cast<char>('0' + digit(rng));
    const int b = frac_digits(rng);
    if (b > 0) {
      s += '.';
      for (int i = 0; i < b; ++i) s += static_cast<char>('0' + digit(rng));
    }
    expect_same(s);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(ParseNumber, EdgeCasesAgreeWithFromChars) {
  for (const char* s : {"0",
                        "-0",
                        "0.0",
                        "-0.000",
                        "+1.5",
                        "1.",
                        ".5",
                        "-.5",
                        "1e3",
                        "1E-3",
                        "-1.5e+2",
                        "123456789012345",
                        "1234567890123456",
                        "0.000000000000001",
                        "0.0000000000000001",
                        "999999999999999",
                        "9007199254740993",
                        "1.7976931348623157e308",
                        "1e400",
                        "inf",
                        "-inf",
                        "nan",
                        "",
                        "-",
                        "+",
                        ".",
                        "1.2.3",
                        "12a",
                        " 1",
                        "1 ",
                        "0x10",
                        "00012.50",
                        "-18.979",
                        "0.1",
                        "0.3",
                        "2.675",
                        "1.005",
                        "4.35",
                        "8.675"}) {
    expect_same(s);
  }
  double v = 0;
  EXPECT_TRUE(quadwalk::parse_number("-18.979", v));
  EXPECT_EQ(v, -18.979);
  EXPECT_FALSE(quadwalk::parse_number("1e400", v));  // not finite
  EXPECT_FALSE(quadwalk::parse_number("12a", v));
}
