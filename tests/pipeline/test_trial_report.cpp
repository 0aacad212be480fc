// The worker's report to the batch's parent (pipeline/lib/trial_report.hpp): every field comes
// back as it went, numbers bit for bit, and a cut or padded report is an error, not a guess.
#include "pipeline/lib/trial_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

using namespace quadwalk;

namespace {

TrialRun example_run() {
  TrialRun r;
  r.summary.dog = "dog 3, \"Rex\"";
  r.summary.trial = "trial_07";
  r.summary.status = "ok";
  r.summary.flags = "drift;short_stride";
  // 0.1 + 0.2 has no short decimal form; the smallest subnormal and -0.0 test the bits.
  r.summary.set_number("V_mps", 0.1 + 0.2);
  r.summary.set_number("ER", 0.6234567890123457);
  r.summary.set_number("dvx_resid_mps", -0.0);
  r.summary.set_number("tiny", std::numeric_limits<double>::denorm_min());
  r.summary.texts["direction"] = "+x";
  r.summary.texts["note"] = std::string("a\nb\0c", 5);  // a line break and a NUL byte
  r.h5_file = "/out/dog 3/trial_07.h5";
  r.up_to_date = false;
  r.recomputed = {"filter", "events", "com"};
  r.reused = {"load"};
  r.log = {"warning: a gap of 3 samples filled", ""};
  r.uncertainty = UncertaintyStamp{"ab12", true};
  return r;
}

}  // namespace

TEST(TrialReport, EveryFieldComesBackAsItWent) {
  const TrialRun in = example_run();
  const TrialRun out = decode_report(encode_report(in));
  EXPECT_EQ(out.summary.dog, in.summary.dog);
  EXPECT_EQ(out.summary.trial, in.summary.trial);
  EXPECT_EQ(out.summary.status, in.summary.status);
  EXPECT_EQ(out.summary.flags, in.summary.flags);
  EXPECT_EQ(out.summary.texts, in.summary.texts);
  ASSERT_EQ(out.summary.numbers.size(), 4u);
  for (const auto& [column, value] : in.summary.numbers) {
    ASSERT_EQ(out.summary.numbers.count(column), 1u) << column;
    const double got = out.summary.numbers.at(column);
    EXPECT_EQ(std::memcmp(&got, &value, sizeof got), 0) << column << ": " << got;
  }
  EXPECT_TRUE(std::signbit(out.summary.numbers.at("dvx_resid_mps")));
  EXPECT_EQ(out.h5_file, in.h5_file);
  EXPECT_EQ(out.up_to_date, in.up_to_date);
  EXPECT_EQ(out.recomputed, in.recomputed);
  EXPECT_EQ(out.reused, in.reused);
  EXPECT_EQ(out.log, in.log);
  ASSERT_TRUE(out.uncertainty.has_value());
  EXPECT_EQ(*out.uncertainty, *in.uncertainty);
}

TEST(TrialReport, AFailedRunWithNothingButItsStatus) {
  TrialRun in;
  in.summary.dog = "dog1";
  in.summary.trial = "t";
  in.summary.status = "failed: worker crashed (signal 9) while processing this trial";
  in.up_to_date = true;
  const TrialRun out = decode_report(encode_report(in));
  EXPECT_EQ(out.summary.status, in.summary.status);
  EXPECT_TRUE(out.summary.numbers.empty());
  EXPECT_TRUE(out.summary.texts.empty());
  EXPECT_TRUE(out.up_to_date);
  EXPECT_TRUE(out.h5_file.empty());
  EXPECT_FALSE(out.uncertainty.has_value());
}

TEST(TrialReport, ACutReportNamesWhereItEnds) {
  const std::string bytes = encode_report(example_run());
  // Every cut short of the whole report fails; none is read as a shorter run.
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(decode_report(std::string_view(bytes).substr(0, n)), std::runtime_error) << n;
  }
  try {
    decode_report(std::string_view(bytes).substr(0, 3));
    FAIL() << "a 3-byte report was read";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "trial report: ends inside the dog");
  }
}

TEST(TrialReport, BytesAfterTheLastFieldAreAnError) {
  try {
    decode_report(encode_report(example_run()) + "xy");
    FAIL() << "a padded report was read";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "trial report: 2 bytes after its last field");
  }
}

TEST(TrialReport, AHugeCountIsAnErrorNotAnAllocation) {
  // The dog's length says 2^62 bytes: the reader must refuse it before allocating.
  std::string bytes(8, '\0');
  const std::uint64_t n = std::uint64_t{1} << 62;
  std::memcpy(bytes.data(), &n, sizeof n);
  EXPECT_THROW(decode_report(bytes), std::runtime_error);
}
